#pragma once
// The grid world through the World interface (mindgraph/world.hpp): what lets the generic
// `episodic` protocol and the domain-general codelets (motor.world, sensing.observation,
// sensing.need, drive.world_need) run on the grid, beside the grid's own protocol
// (`grid_episodic`) and codelets, which the paper's M1/M2 files use.
//
// Observation: (x / (width - 1), y / (height - 1)), the agent's cell scaled to [0, 1].
// Actions: the grid's five (0 Stop, 1 Up, 2 Down, 3 Left, 4 Right: docs/model.md section 3).
// Places: the stations, in the world's order. Test starts: the model's 50 fixed cells, every
// need at its homeostasis, when the grid holds them (at least 20 x 20); else none.
// A step is grid::apply_action: the same arithmetic, the same order of draws. Slips draw from
// the stream the last reset() was given (the run's, as in the grid protocol).
#include "mindgraph/grid/world.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::grid {

class GridAsWorld final : public World {
 public:
  explicit GridAsWorld(const GridWorldConfig& cfg);

  std::int64_t action_count() const override { return kActionCount; }
  std::size_t observation_size() const override { return 2; }
  const std::vector<WorldNeed>& needs() const override { return needs_; }
  const std::vector<std::string>& places() const override { return places_; }
  std::size_t test_start_count() const override;

  void reset(Rng& rng) override;
  void reset_to_test_start(std::size_t index) override;
  void step(std::int64_t action) override;

  const Vector& observation() const override { return observation_; }
  std::span<const double> need_levels() const override {
    return {state_.level.data(), static_cast<std::size_t>(state_.need_count)};
  }
  bool terminated() const override { return state_.dead; }
  bool died() const override { return state_.dead; }
  int place() const override { return state_.station; }
  std::int64_t steps() const override { return state_.step; }

  const GridState& state() const { return state_; }

 private:
  void observe();
  const GridWorldConfig& cfg_;
  std::vector<WorldNeed> needs_;
  std::vector<std::string> places_;
  GridState state_;
  Vector observation_;
  Rng* slip_rng_ = nullptr;  // the stream of the last reset(): slips draw from it
};

}  // namespace mindgraph::grid
