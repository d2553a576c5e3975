// The loader tests' fixture types as a plugin, for the built `mindgraph` program
// (`mindgraph validate --plugin libmindgraph_test_types.so ...`).
#include "mindgraph/plugin.hpp"

#include "test_protocol.inc"
#include "test_types.inc"

MINDGRAPH_PLUGIN(registry) { mindgraph::test_types::register_test_types(registry); }
