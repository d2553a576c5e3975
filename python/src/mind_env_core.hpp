#pragma once
// Any architecture with a world as a reinforcement-learning environment (mg.GridEnv /
// mg.GridVectorEnv on architectures that are not M1/M2, or with the reward and observation
// named): the architecture's own mind, built from its file, with its action selection
// switched off and its learning off. A step writes the agent's action into the memory the
// world's motor codelet reads and runs one cognitive cycle (the motor steps the world, the
// sensors, percepts, drives, emotions, reward and features follow, as in a run); the
// observation and the reward are memories read after the cycle. A reset starts an episode as
// the run protocols do (grid_episodic's grid::reset, episodic's World::reset) and settles
// the mind.
//
// Worlds: the grid (a `grid_state` memory, the world: {type: grid} section) and any world
// that provides the World interface (framework/include/mindgraph/world.hpp: a registered
// world type, a plugin's, or an mg.GymWorld).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mindgraph/architecture.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::python {

/// The memories an env reads, by name: the reward (default: the file's run.bindings.reward)
/// and the observation (default: the features the learner reads, else the memory called
/// `features`).
struct EnvChoice {
  std::string reward;
  std::string observation;
};

/// The names an env of `mind` reads, `asked` ones (non-empty) checked: std::invalid_argument
/// naming the memory and listing the ones of the right type when there is none of that name
/// or it has another type.
EnvChoice env_choice(const Architecture& arch, const Mind& mind, const EnvChoice& asked);

class MindEnv {
 public:
  /// Builds the mind (seed: the mind's and the episodes' stream), over `world` when given (an
  /// mg.GymWorld), else the file's world. std::invalid_argument for an architecture without
  /// a world the env can drive, or bad memory names.
  MindEnv(std::shared_ptr<const Architecture> arch, std::uint64_t seed,
          std::shared_ptr<World> world, const EnvChoice& asked, std::int64_t max_steps);

  bool grid() const { return grid_ != nullptr; }
  const grid::GridWorldConfig* grid_config() const { return grid_cfg_; }
  const World* world() const { return world_; }
  std::int64_t action_count() const { return actions_; }
  int observation_size() const { return obs_size_; }
  const EnvChoice& choice() const { return choice_; }
  std::int64_t max_steps() const { return max_steps_; }
  /// Bounds of the observation's entries: the grid features' (feature_bounds) when the
  /// observation is learning.grid_features' output over the grid, [0, 1] for
  /// learning.rbf_features, else -inf..inf (unknown).
  const std::vector<double>& low() const { return low_; }
  const std::vector<double>& high() const { return high_; }
  std::vector<std::string> observation_names() const;
  /// "grid" or the world's kind for messages.
  std::vector<std::string> need_names() const;
  std::vector<std::string> place_names() const;

  /// A new episode: the stream reseeded when `seed`; on the grid, `cell` (and `levels`)
  /// place the agent as GridEnv's options do.
  void reset(std::optional<std::uint64_t> seed, const std::optional<std::pair<int, int>>& cell,
             const std::vector<double>& levels, double* obs);
  /// One cycle with `action` (checked: std::invalid_argument naming it).
  double step(std::int64_t action, double* obs, bool& terminated, bool& truncated);
  bool done() const { return done_; }
  bool started() const { return started_; }
  std::int64_t t() const { return t_; }
  /// The observation memory's current value into obs.
  void observe(double* obs) const;
  // The state for info.
  std::vector<double> levels() const;
  int place() const;
  std::pair<int, int> position() const;  // grid only

 private:
  std::shared_ptr<const Architecture> arch_;
  std::unique_ptr<Mind> mind_;
  World* world_ = nullptr;
  MemoryOf<grid::GridState>* grid_ = nullptr;
  const grid::GridWorldConfig* grid_cfg_ = nullptr;
  MemoryOf<std::int64_t>* world_steps_ = nullptr;  // the World path's step counter memory
  MemoryOf<std::int64_t>* action_ = nullptr;
  const Memory* reward_ = nullptr;
  const Memory* obs_ = nullptr;
  const CodeletNode* features_ = nullptr;  // the observation's writer
  EnvChoice choice_;
  std::int64_t actions_ = 0;
  int obs_size_ = 0;
  std::int64_t max_steps_ = 0;
  std::vector<double> low_, high_;
  std::int64_t t_ = 0;
  bool done_ = true;
  bool started_ = false;
  bool in_episode_ = false;
  void bounds();
  double read_reward() const;
};

}  // namespace mindgraph::python
