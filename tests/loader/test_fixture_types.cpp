// The loader tests' codelet types (test.*), world type (test_world) and protocol
// (test_episodic), registered in the test program's registry (tests/catch_main.cpp). The
// same source is built into the plugin tests/plugins/mindgraph_test_types for the CLI tests.
#include <catch2/catch.hpp>

#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/program_registry.hpp"

TEST_CASE("loader fixtures: the test types are registered", "[loader]") {
  for (const char* name : {"test.source", "test.sink", "test.add", "test.needs_rate",
                           "test.vector_sink", "test.logger", "test.world_probe"})
    CHECK(mindgraph::CodeletRegistry::current().find(name) != nullptr);
  CHECK(mindgraph::WorldRegistry::current().find("test_world") != nullptr);
  CHECK(mindgraph::experiment::ProtocolRegistry::current().find("test_episodic") != nullptr);
}
