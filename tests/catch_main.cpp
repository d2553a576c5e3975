#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#if __has_include("mindgraph/codelets/percepts.hpp")
#include "mindgraph/codelets/percepts.hpp"
// Loads the built-in codelet library (its types register when it loads), as the CLI does.
static const int builtin_codelets_loaded = mindgraph::codelets::builtin_codelet_count();
#endif
