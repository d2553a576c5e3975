#pragma once
// Shared by the multi-agent tests: hand-built worlds of agents that do what the test says.
// "stand.yaml" is an agent without a selection: its action memory is external, so it does
// what the test writes there (0 Stop unless told), and the interaction rules can be
// checked step by step on situations built by hand.
#include <filesystem>
#include <fstream>
#include <string>

#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/multi_agent.hpp"

namespace mindgraph::testing {

inline std::filesystem::path ma_scratch(const std::string& name) {
  const auto dir = std::filesystem::path(MINDGRAPH_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

/// The hand-driven agent (different world: B at x 13..14, y 4..5, recharge 4).
inline void write_stand_agent(const std::filesystem::path& dir) {
  write_file(dir / "stand.yaml", R"(name: STAND
world: {type: grid, preset: different, metabolism: regular}
memories:
  world: {type: grid_state, external: true}
  action: {type: int, external: true}
  battery: double
  drive: double
  reward: double
  weights: {type: matrix, external: true}
codelets:
  motor: {type: motor.grid, inputs: {action: action}, outputs: {world: world}}
  battery_sensor: {type: sensing.battery, inputs: {world: world}, outputs: {level: battery}}
  survival_drive: {type: drive.homeostatic, inputs: {level: battery}, outputs: {drive: drive}}
  reward: {type: reward.drive, inputs: {drive: drive}, outputs: {reward: reward}}
run: {protocol: grid_episodic}
)");
}

/// An experiment of hand-driven agents: `agents` is the YAML list's entries, `extra` more
/// top-level keys (interaction: ...).
inline std::string write_experiment(const std::filesystem::path& dir, const std::string& agents,
                                    const std::string& extra = {},
                                    const std::string& run =
                                        "{protocol: multi_agent, "
                                        "episodes: 0, test_episodes: 1, "
                                        "test_max_steps: 20}") {
  write_stand_agent(dir);
  const auto file = dir / "experiment.yaml";
  write_file(file, "name: HAND\nagents:\n" + agents + extra + "run: " + run + "\n");
  return file.string();
}

inline experiment::MultiAgentProtocol& agents_of(experiment::Experiment& e) {
  return dynamic_cast<experiment::MultiAgentProtocol&>(e.protocol());
}

inline void set_action(experiment::MultiAgentProtocol& p, std::size_t agent, std::int64_t a) {
  static_cast<MemoryOf<std::int64_t>&>(p.agents()[agent].mind->memory("action")).value = a;
}

inline const grid::GridState& state_of(const experiment::MultiAgentProtocol& p, std::size_t agent) {
  return p.agents()[agent].b.world->value;
}

}  // namespace mindgraph::testing
