#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "mindgraph/experiment/standard_library.hpp"
#include "plugins/test_protocol.inc"
#include "plugins/test_types.inc"

namespace {
// The test program's registry: the standard library's types, as the CLI registers them,
// and the loader tests' fixture types (test.*, test_world, test_episodic), in use for the
// whole run. A test case can install a registry of its own for its duration
// (tests/loader/test_registry.cpp).
struct TestProgramRegistry {
  mindgraph::experiment::StandardRegistry standard;
  TestProgramRegistry() { mindgraph::test_types::register_test_types(standard.registry()); }
} test_program_registry;
}  // namespace
