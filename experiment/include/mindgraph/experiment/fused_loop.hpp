#pragma once
#include <vector>
// The motivational model's training loop written by hand as one fused loop, with no
// framework in it: the floor that the composed codelet graph is measured against
// (`mindgraph bench`). It calls the same mathematics (mindgraph::grid) in the same order
// and draws the same random numbers, so after the same episodes its weights equal the
// composed graph's bit for bit — which the test suite checks, keeping the comparison honest.
#include <cstdint>

#include "mindgraph/grid/features.hpp"
#include "mindgraph/grid/linear_q.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::experiment {

struct FusedConfig {
  grid::GridWorldConfig world;
  grid::FeatureLayout layout;
  bool liking = false;  // M2: reward = R1 + L_j
  double homeostasis = 30;
  double alpha = 0.0001;
  double gamma = 0.9;
  grid::WeightInit init = grid::WeightInit::Paper;
  grid::Terminal terminal = grid::Terminal::Bootstrap;
  double epsilon_start = 1.0;
  double epsilon_floor = 0.01;
};

/// Reads the configuration off a mind built from an M1/M2 architecture (its world and
/// the parameters of its features, learner, selection and reward codelets). Throws
/// std::invalid_argument when the mind is not an M1/M2-shaped graph.
FusedConfig fused_config_from(const Mind& mind);

/// What the run protocol records too (so that both sides of the bench do the same
/// bookkeeping per step, not only the same mathematics).
struct FusedResult {
  std::int64_t steps = 0;
  double reward = 0;                         // sum over episodes of each episode's reward sum
  double discounted_reward = 0;              // the same for the discounted sums (gamma^t r_t)
  std::vector<std::int64_t> cell_visits;     // x * height + y
  std::vector<std::int64_t> station_visits;  // episode * stations + station: steps in it
  grid::Weights weights;
};

/// Trains for `episodes` episodes of at most `max_steps` steps, epsilon decaying over
/// `planned_episodes`, from a fresh stream seeded with `seed`.
FusedResult run_fused(const FusedConfig& cfg, std::uint64_t seed, std::int64_t episodes,
                      std::int64_t max_steps, std::int64_t planned_episodes);

}  // namespace mindgraph::experiment
