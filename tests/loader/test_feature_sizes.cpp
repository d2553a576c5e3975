// Wrong-size wiring is an input error when the file is loaded (exit 2 from validate and run,
// at the wiring's file:line:col, with the sizes expected and found), never a failure in the
// first cycle (before: exit 1, "internal error: ... the feature support (7 entries) does not
// fit a vector of 3 features"). Three shapes: a vector memory with `initial: [1, 2, 3]` fed
// to learning.linear_q's `features` beside the grid features' `support`; the same without
// the support (the selection, declared first, reads the learner's weights with 50
// features); and the selection declared after the learner (the selection sees weights of 3
// columns for its 50 features).
#include <catch2/catch.hpp>

#include "../robustness/robustness_helpers.hpp"

namespace rb = mindgraph::robustness;
namespace fs = std::filesystem;

namespace {
bool has_text(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// validate and run of `file`: each exit 2 with `message`; the run writes nothing.
void check_validate_and_run(const fs::path& dir, const fs::path& file, const std::string& message) {
  const auto v = rb::run_mindgraph({"validate", file.string()}, dir / "validate.txt");
  INFO("validate: " << v.output);
  CHECK(v.code == 2);
  CHECK(has_text(v.output, message));
  const auto r =
      rb::run_mindgraph({"run", file.string(), "--episodes", "2", "--max-steps", "10",
                         "--test-episodes", "1", "--out", (dir / "out").string(), "--quiet"},
                        dir / "run.txt");
  INFO("run: " << r.output);
  CHECK(r.code == 2);
  CHECK(has_text(r.output, message));
  CHECK_FALSE(has_text(r.output, "internal error"));
  CHECK_FALSE(fs::exists(dir / "out" / "run.json"));
}

std::string m1() { return rb::source_path("architectures/m1.yaml").string(); }
}  // namespace

TEST_CASE("feature sizes: a 3-entry vector fed to linear_q beside the grid features' support",
          "[loader][wiring][fault]") {
  const auto dir = rb::scratch_dir("feature_sizes_support");
  const auto file = dir / "fixed.yaml";
  rb::write_text(file, "extends: " + m1() +
                           "\nname: FIXED\nmemories:\n  fixed: {type: vector, initial: [1, 2, "
                           "3]}\ncodelets:\n  learner:\n    inputs: {features: fixed}\n");
  check_validate_and_run(
      dir, file,
      file.string() +
          ":7:24: error: at 'codelets.learner.inputs.features': codelet 'learner' "
          "(learning.linear_q): input `features` is memory 'fixed' of 3 entries, but codelet "
          "'features' (learning.grid_features), which writes its `support` ('support'), has "
          "features 'features' of 50 entries; expected a features vector of 50 entries");
}

TEST_CASE("feature sizes: a 3-entry vector fed to linear_q whose weights the selection reads",
          "[loader][wiring][fault]") {
  const auto dir = rb::scratch_dir("feature_sizes_weights");
  const auto file = dir / "fixed.yaml";
  rb::write_text(file, "extends: " + m1() +
                           "\nname: FIXED\nmemories:\n  fixed: {type: vector, initial: [1, 2, "
                           "3]}\ncodelets:\n  learner:\n    inputs: {features: fixed, support: "
                           "null, q_values: null}\n");
  check_validate_and_run(dir, file,
                         file.string() +
                             ":7:24: error: at 'codelets.learner.inputs.features': codelet "
                             "'learner' (learning.linear_q): input `features` is memory 'fixed' "
                             "of 3 entries, but codelet 'select' (action.epsilon_greedy), which "
                             "reads its weights ('weights'), has features 'features' of 50 "
                             "entries");
}

TEST_CASE("feature sizes: the selection declared after a learner of 3 features",
          "[loader][wiring][fault]") {
  const auto dir = rb::scratch_dir("feature_sizes_selection");
  const auto file = dir / "late.yaml";
  // The learner alone (no selection before it), then the selection reading its weights.
  rb::write_text(file, R"(name: LATE
world: {type: grid, preset: same, metabolism: regular}
memories:
  world: {type: grid_state, external: true}
  battery: double
  position: grid_position
  distances: station_distances
  percept: station_percept
  drive: double
  reward: double
  features: vector
  fixed: {type: vector, initial: [1, 2, 3]}
  weights: matrix
  action: int
codelets:
  motor: {type: motor.grid, inputs: {action: action}, outputs: {world: world}}
  battery_sensor: {type: sensing.battery, inputs: {world: world}, outputs: {level: battery}}
  position_sensor: {type: sensing.position, inputs: {world: world}, outputs: {position: position}}
  station_detector: {type: sensing.station_detector, inputs: {position: position}, outputs: {distances: distances}}
  station_percepts: {type: perception.stations, inputs: {position: position, distances: distances}, outputs: {percept: percept}}
  survival_drive: {type: drive.homeostatic, inputs: {level: battery}, outputs: {drive: drive}}
  reward: {type: reward.drive, inputs: {drive: drive}, outputs: {reward: reward}}
  features:
    type: learning.grid_features
    inputs: {drive: drive, percept: percept, position: position}
    outputs: {features: features}
  learner:
    type: learning.linear_q
    inputs: {features: fixed, reward: reward, action: {memory: action, previous: true}}
    outputs: {weights: weights}
  select:
    type: action.epsilon_greedy
    inputs:
      features: {memory: features, previous: true}
      weights: {memory: weights, previous: true}
    outputs: {action: action}
run: {protocol: grid_episodic, bindings: {world: world, reward: reward, drive: drive, weights: weights, action: action}}
)");
  check_validate_and_run(dir, file,
                         file.string() +
                             ":34:26: error: at 'codelets.select.inputs.features.memory': "
                             "codelet 'select' (action.epsilon_greedy): input `features` is "
                             "memory 'features' of 50 entries, but its `weights` ('weights') "
                             "are 5 x 3 (the learner's features have 3 entries)");
}

TEST_CASE("feature sizes: the paper's architectures load (no false alarm)", "[loader][wiring]") {
  const auto dir = rb::scratch_dir("feature_sizes_paper");
  for (const char* file : {"architectures/m1.yaml", "architectures/m2.yaml"}) {
    const auto v = rb::run_mindgraph({"validate", rb::source_path(file).string()}, dir / "v.txt");
    INFO(file << ": " << v.output);
    CHECK(v.code == 0);
  }
}
