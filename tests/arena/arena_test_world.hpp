#pragma once
// Shared by the arena tests: a small arena built directly (no YAML), for the physics and
// the sensors.
#include "mindgraph/arena/world.hpp"

namespace mindgraph::testing {

/// A 1 x 1 arena, a robot of radius 0.02, one need `energy` fed by one food patch at
/// (0.8, 0.5); no obstacle unless the test adds one.
inline arena::ArenaConfig small_arena() {
  arena::ArenaConfig c;
  c.kinds = {"food"};
  arena::Patch food;
  food.name = "food1";
  food.kind = "food";
  food.at = {0.8, 0.5};
  food.radius = 0.05;
  food.rate = 0.05;
  food.kind_index = 0;
  c.patches.push_back(food);
  arena::Need energy;
  energy.name = "energy";
  energy.fed_by = "food";
  energy.kind_index = 0;
  energy.metabolism = 0.01;
  energy.initial_lo = energy.initial_hi = 0.5;
  c.needs.push_back(energy);
  c.free_point = {0.5, 0.5};
  return c;
}

}  // namespace mindgraph::testing
