// What `run` would reject, `validate` rejects (issue 15, point 3), at the file:line:col
// of the value: more learner actions than the motor executes (a failure in the middle of a
// run before), and an architecture whose codelets: was emptied.
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"

using namespace loader_test;

namespace {
std::string m1_path() { return std::string(MINDGRAPH_SOURCE_DIR) + "/architectures/m1.yaml"; }
}  // namespace

TEST_CASE("validate: a learner with more actions than the motor executes is rejected",
          "[loader][validate]") {
  const std::string dir = scratch_dir("validate_actions");
  const std::string arch = write_file(dir, "six.yaml",
                                      "extends: " + m1_path() +
                                          "\ncodelets:\n  learner:\n    params:\n"
                                          "      actions: 6\n");
  const auto problems = mindgraph::validate_architecture(arch);
  INFO(all_text(problems));
  REQUIRE_FALSE(problems.empty());
  const std::string text = all_text(problems);
  CHECK(contains_all(
      text, {"learns 6 actions (params.actions)", "executes 5 actions", "memory 'action'"}));

  // The same through --set, located at --set.
  const auto by_set =
      mindgraph::validate_architecture(m1_path(), {"codelets.learner.params.actions=7"});
  INFO(all_text(by_set));
  CHECK(contains_all(all_text(by_set), {"learns 7 actions", "executes 5 actions"}));

  // Five, or fewer (a learner that never picks Right), is fine.
  CHECK(mindgraph::validate_architecture(m1_path(), {"codelets.learner.params.actions=5"}).empty());
  CHECK(mindgraph::validate_architecture(m1_path(), {"codelets.learner.params.actions=4"}).empty());
}

TEST_CASE("validate: an emptied codelets: is rejected at its line", "[loader][validate]") {
  const std::string dir = scratch_dir("validate_empty_codelets");
  // (`codelets: {}` in a child changes nothing: mappings merge.)
  std::string every_one_removed = "extends: " + m1_path() + "\ncodelets:\n";
  for (const char* c : {"select", "motor", "battery_sensor", "position_sensor", "station_detector",
                        "station_percepts", "survival_drive", "reward", "features", "learner"})
    every_one_removed += std::string("  ") + c + ": ~\n";
  for (const std::string& text : {"extends: " + m1_path() + "\ncodelets: ~\n",
                                  "extends: " + m1_path() + "\ncodelets:\n", every_one_removed}) {
    INFO(text);
    const std::string arch = write_file(dir, "empty.yaml", text);
    const auto problems = mindgraph::validate_architecture(arch);
    INFO(all_text(problems));
    CHECK(
        find_problem(problems, arch, 2,
                     {"the architecture has no codelets, and protocol 'grid_episodic' runs it"}) !=
        nullptr);
  }
  // A part (no run:) may have no codelets: it is checked as a part.
  const std::string part = write_file(dir, "part.yaml", "memories:\n  x: double\n");
  CHECK(mindgraph::validate_architecture(part).empty());
}
