// A codelet's manifest declares the world or service it needs (Manifest::needs), so an
// architecture without it fails to load with the service named in words, and the
// catalogue (`mindgraph codelets`) shows it.
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/registry.hpp"

using namespace mindgraph;
using namespace loader_test;

TEST_CASE("needs: the grid codelets declare the grid world", "[loader][needs]") {
  for (const char* type :
       {"motor.grid", "sensing.station_detector", "perception.stations", "drive.homeostatic",
        "drive.need", "learning.grid_features", "liking.station_pleasure"}) {
    INFO(type);
    const CodeletType* t = CodeletRegistry::current().find(type);
    REQUIRE(t != nullptr);
    REQUIRE(t->manifest.services().size() == 1);
    CHECK(t->manifest.services()[0].name == "grid world");
    CHECK(t->manifest.service(typeid(grid::GridWorldConfig)) != nullptr);
  }
}

TEST_CASE("needs: a missing world is a load error that names it in words", "[loader][needs]") {
  const std::string dir = scratch_dir("needs_no_world");
  const std::string text =
      "name: no_world\n"
      "memories:\n"
      "  action: int\n"
      "  world: {type: grid_state, external: true}\n"
      "codelets:\n"
      "  motor:\n"
      "    type: motor.grid\n"
      "    inputs: {action: action}\n"
      "    outputs: {world: world}\n";
  const std::string file = write_file(dir, "no_world.yaml", text);
  const auto problems = validate_architecture(file);
  INFO(all_text(problems));
  const Diagnostic* d =
      find_problem(problems, file, line_of(text, "  motor:"), {"motor", "needs a grid world"});
  REQUIRE(d != nullptr);
  CHECK(all_text(problems).find("GridWorldConfig") == std::string::npos);  // no C++ name

  // A program that adds the codelet to a mind without the world hears the same.
  Mind mind;
  mind.create_memory<std::int64_t>("action");
  mind.create_memory<grid::GridState>("world");
  try {
    mind.add_codelet("motor", "motor.grid", Wiring{}.in("action", "action").out("world", "world"));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("needs a grid world"));
  }
}
