#include "mindgraph/grid/grid_as_world.hpp"

#include <stdexcept>
#include <string>

#include "mindgraph/grid/test_starts.hpp"

namespace mindgraph::grid {

GridAsWorld::GridAsWorld(const GridWorldConfig& cfg) : cfg_(cfg), observation_(Vector::Zero(2)) {
  for (const Need& n : cfg.needs) needs_.push_back({n.name, n.min, n.max, n.homeostasis});
  for (const Station& s : cfg.stations) places_.push_back(s.name);
}

std::size_t GridAsWorld::test_start_count() const {
  return cfg_.width >= 20 && cfg_.height >= 20 ? kTestStarts.size() : 0;
}

void GridAsWorld::reset(Rng& rng) {
  grid::reset(cfg_, state_, rng);
  slip_rng_ = &rng;
  observe();
}

void GridAsWorld::reset_to_test_start(std::size_t index) {
  if (index >= test_start_count())
    throw std::out_of_range("grid: test start " + std::to_string(index) + " of " +
                            std::to_string(test_start_count()));
  const auto [x, y] = kTestStarts[index];
  place_at_homeostasis(cfg_, state_, x, y);
  observe();
}

void GridAsWorld::step(std::int64_t action) {
  if (action < 0 || action >= kActionCount)
    throw std::out_of_range("grid: action " + std::to_string(action) +
                            " is not one of 0 (Stop), 1 (Up), 2 (Down), 3 (Left), 4 (Right)");
  const bool slips = cfg_.slip_probability > 0;
  if (slips && slip_rng_ == nullptr)
    throw std::logic_error("grid: a slippery world stepped before any reset(rng)");
  apply_action(cfg_, state_, static_cast<int>(action), slips ? slip_rng_ : nullptr);
  observe();
}

void GridAsWorld::observe() {
  observation_[0] = cfg_.width > 1 ? state_.x / static_cast<double>(cfg_.width - 1) : 0.0;
  observation_[1] = cfg_.height > 1 ? state_.y / static_cast<double>(cfg_.height - 1) : 0.0;
}

}  // namespace mindgraph::grid
