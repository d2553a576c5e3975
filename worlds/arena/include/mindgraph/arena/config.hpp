#pragma once
// What an `arena` world is made of, as plain data: its walls, obstacles, resource patches,
// needs, the robot's body and sensors, and its noise. Built from the checked `world:`
// section (manifest.cpp) and fixed for the run; the World (world.hpp) keeps the state.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mindgraph/arena/geometry.hpp"

namespace mindgraph::arena {

/// A resource patch: a disc of a kind (food, water, or any name) that feeds the need whose
/// `fed_by` names that kind, `rate` per step while the robot's center is on it.
struct Patch {
  std::string name;  // a place of the world (the visit columns), unique
  std::string kind;
  Vec2 at;
  double radius = 0.05;
  double rate = 0.02;  // level gained per step on it (at most what the need lacks)
  double capacity = std::numeric_limits<double>::infinity();  // what it holds at a reset
  double regrowth = 0;                                        // per step, up to capacity
  double pleasure = 0;                                        // its hedonic value (M2)
  int kind_index = 0;                                         // into ArenaConfig::kinds
};

struct Need {
  std::string name;
  std::string fed_by;  // the kind of patch that feeds it
  double max = 1;
  double homeostasis = 0.7;
  double metabolism = 0.002;  // lost per step
  double initial_lo = 0.3, initial_hi = 1;
  int kind_index = -1;
};

struct Robot {
  double radius = 0.02;
  double wheel_base = 0.05;
  double speed = 0.1;                   // wheel speed of `forward`, m/s
  double turn_speed = 0.05;             // wheel speed of `left` and `right` (opposite wheels), m/s
  double dt = 0.1;                      // seconds per step
  std::optional<Vec2> start;            // a fixed start (training and test); none: drawn free
  std::optional<double> start_heading;  // radians; none: drawn
};

struct Rays {
  int count = 8;
  double range = 0.2;
  double fov = 270;  // degrees, centred on the heading
};

struct ResourceSensor {
  double range = 0.6;
  double fov = 360;       // degrees
  bool occlusion = true;  // obstacles hide patches
};

struct ArenaConfig {
  double width = 1, height = 1;
  std::vector<Shape> obstacles;
  std::vector<Patch> patches;
  std::vector<Need> needs;
  std::vector<std::string> kinds;  // the patches' kinds, in order of first appearance
  Robot robot;
  Rays rays;
  ResourceSensor sensor;
  double actuator_noise = 0;  // relative standard deviation of each wheel's speed
  double sensor_noise = 0;    // standard deviation of each distance reading, in ranges
  int test_starts = 20;       // fixed test starts (0: tests draw their starts as training)
  Vec2 free_point;            // a point where the robot fits (found at load)

  /// The observation's layout: rays, then per kind (seen, bearing, closeness), then needs.
  std::size_t observation_size() const {
    return static_cast<std::size_t>(rays.count) + 3 * kinds.size() + needs.size();
  }
};

/// The four actions: wheel speeds (left, right).
enum Action : std::int64_t { kForward = 0, kLeft = 1, kRight = 2, kStay = 3, kActionCount = 4 };

}  // namespace mindgraph::arena
