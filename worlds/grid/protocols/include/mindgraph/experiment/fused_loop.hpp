#pragma once
// The motivational model's training loop written by hand as one fused loop, with no
// framework in it: the floor that the composed codelet graph is measured against
// (`mindgraph bench`). It calls the functions the codelets call — the features
// (learning/features.hpp), the learner's mathematics (learning/linear_q.hpp), the selection
// and its schedule (learning/exploration.hpp), the drive, reward and liking
// (drive/drive.hpp, reward/reward.hpp, liking/liking.hpp) — in the same order with the same
// random draws, so after the same episodes its weights equal the composed graph's bit for
// bit, which the test suite checks, keeping the comparison honest.
#include <cstdint>
#include <vector>

#include "mindgraph/codelets/learning/features.hpp"
#include "mindgraph/codelets/learning/linear_q.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::experiment {

struct FusedConfig {
  grid::GridWorldConfig world;
  learning::FeatureLayout layout;
  int need = 0;         // the need whose drive the reward and the features read
  bool liking = false;  // M2: reward = R1 + L_j
  double liking_scale = 1.0;
  double want_weight = 1.0;  // M2's reward weights (reward.drive_plus_liking)
  double like_weight = 1.0;
  double alpha = 0.0001;
  double gamma = 0.9;
  learning::WeightInit init = learning::WeightInit::Paper;
  learning::Terminal terminal = learning::Terminal::Bootstrap;
  double epsilon_start = 1.0;
  double epsilon_floor = 0.01;
  double epsilon_scale = 1.0;  // a step explores with min(1, epsilon_scale * epsilon)
  long decay_episodes = 0;     // 0: the episodes the run plans
};

/// Reads the configuration off a mind built from an M1/M2 architecture: the world, and
/// the parameters each codelet was built with (CodeletNode::params), the codelets found
/// through the memories they exchange: the learner is the writer of `weights`, the
/// features the writer of its features, the selection the writer of its action, the
/// reward the writer of its reward, the drive the writer of the features' drive. Throws
/// std::invalid_argument naming what is missing when the graph is not the M1/M2 graph that
/// the fused loop replicates.
FusedConfig fused_config_from(const Mind& mind, const Memory& weights);
/// The same, `weights` being the one matrix memory a codelet writes.
FusedConfig fused_config_from(const Mind& mind);

/// What the run protocol records too (so that both sides of the bench do the same
/// bookkeeping per step, not only the same mathematics).
struct FusedResult {
  std::int64_t steps = 0;
  double reward = 0;                         // sum over episodes of each episode's reward sum
  double discounted_reward = 0;              // the same for the discounted sums (gamma^t r_t)
  std::vector<std::int64_t> cell_visits;     // x * height + y
  std::vector<std::int64_t> station_visits;  // episode * stations + station: steps in it
  learning::Weights weights;
};

/// Trains for `episodes` episodes of at most `max_steps` steps, epsilon decaying over
/// `planned_episodes` (or the selection's decay_episodes), from a fresh stream seeded with
/// `seed`.
FusedResult run_fused(const FusedConfig& cfg, std::uint64_t seed, std::int64_t episodes,
                      std::int64_t max_steps, std::int64_t planned_episodes);

}  // namespace mindgraph::experiment
