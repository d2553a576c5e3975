#pragma once
// The grid world as a reinforcement-learning environment, without a Mind: the world, the
// features and the reward of an M1/M2 architecture, read off its built mind by the same
// function the fused benchmark loop uses (fused_config_from), and computed by the same
// functions the codelets call (grid::reset/apply_action, learning::fill, motivation::drive,
// r1/r2 and liking: docs/model.md sections 5-7).
// One slot is one environment: plain data, stepped without allocation or virtual call, so
// a vector of them is a tight loop over arrays (GridVectorEnv).
#include <cstdint>
#include <vector>

#include "mindgraph/codelets/learning/features.hpp"
#include "mindgraph/grid/perception.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::python {

struct EnvModel {
  grid::GridWorldConfig world;
  learning::FeatureLayout layout;
  bool liking = false;  // M2: reward = R1 + L_j
  double liking_scale = 1.0;
  double want_weight = 1.0;  // M2's reward weights (reward.drive_plus_liking)
  double like_weight = 1.0;
  double homeostasis = 30;        // the world's need's (the drive reads it: one source)
  std::int64_t max_steps = 5000;  // the protocol's training step limit: truncation
  int features = 0;
  // The bounds of every feature over every state an episode can reach (feature_bounds):
  // the env's observation space.
  std::vector<double> low;
  std::vector<double> high;
};

/// The least and greatest value of each feature over the states an episode can reach:
/// every cell (reset draws the start anywhere), and need levels from the lowest a step can
/// end at (the lower of the need's min and initial_min, minus one decay, plus the most
/// negative recharge of the stations serving it, if any) to the highest a state can hold
/// (the greatest of max, initial_max and homeostasis). The drive bounds are computed with
/// the operations a step uses (level - decay, + recharge, drive()), which round
/// monotonically, so every observation lies within them bit for bit. MinDist, the direction
/// and See bits are taken over every cell by the features function itself; a one-hot
/// column is [0, 1] ([1, 1] in a world one cell wide or high).
void feature_bounds(EnvModel& m);

/// The model of an M1/M2 mind (world, features, reward) with the protocol's step limit.
/// std::invalid_argument when the mind is not M1/M2-shaped (its reward is not R1 or R2).
EnvModel env_model_from(const Mind& mind, std::int64_t max_steps);

/// Places the agent at (x, y) with need `levels` (n of them, each within its need's [min,
/// max]), or at homeostasis when n is 0; std::invalid_argument naming a bad cell or level.
void place_checked(const grid::GridWorldConfig& w, grid::GridState& s, int x, int y,
                   const double* levels, int n);

struct EnvSlot {
  grid::GridState state;
  Rng rng;
  std::int64_t t = 0;
  bool done = true;  // terminated or truncated: the next step resets (vector env)
};

class EnvStepper {
 public:
  explicit EnvStepper(EnvModel model);
  const EnvModel& model() const { return model_; }

  /// A new episode from the slot's stream (grid::reset: needs, then x, then y).
  /// `nonzero` (here and below): fill()'s index scratch of `features` ints, one per thread
  /// that steps at the same time (null: the stepper's own, for one thread).
  void reset(EnvSlot& slot, double* obs, int* nonzero = nullptr) const;
  /// A new episode at a given cell and need levels (no randomness). The levels must lie in
  /// [min, max] of their need (std::invalid_argument), so that the observation lies within
  /// the bounds.
  void place(EnvSlot& slot, int x, int y, const double* levels, int n_levels, double* obs) const;
  /// One step: the world moves, the features and the reward of the new state. Returns the
  /// reward; sets terminated (a need at its min) and truncated (the step limit).
  double step(EnvSlot& slot, int action, double* obs, bool& terminated, bool& truncated,
              int* nonzero = nullptr) const;

  /// N slots per call, next-step auto-reset (Gymnasium's default, AutoresetMode.NEXT_STEP):
  /// a slot that finished on the previous call is reset and its action ignored (reward 0,
  /// not terminated, not truncated). Actions are checked first (std::invalid_argument).
  /// T is double (the features' own bits) or float (each rounded to nearest; `scratch` holds
  /// one row of doubles, unused for double).
  template <class T>
  void step_all(EnvSlot* slots, int n, const std::int64_t* actions, T* obs, double* reward,
                bool* terminated, bool* truncated, double* scratch) const;
  /// step_all's check alone: every action in 0..4, else std::invalid_argument naming the
  /// first bad one and its row.
  static void check_actions(const std::int64_t* actions, int n);
  /// step_all's stepping alone, rows [begin, end) of the arrays (unchecked actions): rows
  /// are independent (each slot has its own stream), so blocks of rows stepped on several
  /// threads give the bytes of one step_all.
  template <class T>
  void step_rows(EnvSlot* slots, int begin, int end, const std::int64_t* actions, T* obs,
                 double* reward, bool* terminated, bool* truncated, double* scratch,
                 int* nonzero) const;

  /// The observation of the slot's current state (the features of the state).
  void features(const grid::GridState& s, double* obs, int* nonzero = nullptr) const;

 private:
  EnvModel model_;
  grid::DistanceTable table_;
  grid::StationMap stations_;
  std::vector<int> nonzero_;  // fill()'s index output, unused here
};

}  // namespace mindgraph::python
