// The loader tests' codelet types (test.*) and world type (test_world), registered in the
// test program. The same source is built into the plugin tests/plugins/mindgraph_test_types
// for the CLI tests.
#include <catch2/catch.hpp>

#include "../plugins/test_protocol.inc"
#include "../plugins/test_types.inc"

namespace {
// The program registers the fixture types at start-up, as a program's libraries do (the
// same function is the plugin build's MINDGRAPH_PLUGIN function).
const bool fixture_types_registered = [] {
  mindgraph::register_types(mindgraph::test_types::register_test_types);
  return true;
}();
}  // namespace

TEST_CASE("loader fixtures: the test types are registered", "[loader]") {
  for (const char* name : {"test.source", "test.sink", "test.add", "test.needs_rate",
                           "test.vector_sink", "test.logger", "test.world_probe"})
    CHECK(mindgraph::CodeletRegistry::global().find(name) != nullptr);
  CHECK(mindgraph::WorldRegistry::global().find("test_world") != nullptr);
  CHECK(mindgraph::experiment::ProtocolRegistry::global().find("test_episodic") != nullptr);
}
