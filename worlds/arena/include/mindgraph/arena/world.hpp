#pragma once
// The arena world (docs/arena.md): a differential-drive robot in a walled 2D arena with
// obstacles and resource patches, keeping several needs. It implements mindgraph::World, so
// the generic `episodic` protocol drives it and motor.world / sensing.observation /
// sensing.need work on it; the arena's own codelets (sensing.arena_rays,
// sensing.arena_resources, liking.arena_pleasure) read the same object as the service
// ArenaWorld. Each step:
//
//   1. the action sets the wheel speeds (forward: both `speed`; left/right: opposite wheels
//      at `turn_speed`; stay: none), each multiplied by (1 + actuator_noise * N(0, 1));
//   2. v = (l + r) / 2, w = (r - l) / wheel_base; the robot moves v dt along the heading at
//      mid-step and turns w dt; the move is swept against the walls and the obstacles and
//      stops at the first contact (no tunnelling at any speed);
//   3. each need loses its metabolism; on a patch (its center within the patch's radius),
//      the need its kind feeds gains min(rate, what the patch holds, max - level), which
//      the patch loses; every patch regrows by `regrowth` up to its capacity;
//   4. a need at or below 0 is death (the episode ends);
//   5. the sensors read: rays (proximity 1 - d / range, 0 when clear), and for each kind
//      the nearest patch in the sensor's field of view and range (not empty, not hidden
//      behind an obstacle when `occlusion`): seen, bearing, closeness 1 - d / range.
//
// No allocation after construction.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mindgraph/arena/config.hpp"
#include "mindgraph/random.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::arena {

/// What the resource sensor reports of one kind.
struct KindPercept {
  bool seen = false;
  double bearing = 0;   // radians, relative to the heading, positive to the left
  double distance = 0;  // to the patch's edge (0 on it)
  int patch = -1;       // the patch seen
};

class ArenaWorld final : public World {
 public:
  explicit ArenaWorld(ArenaConfig config);

  // --- World ------------------------------------------------------------------------------
  std::int64_t action_count() const override { return kActionCount; }
  std::size_t observation_size() const override { return config_.observation_size(); }
  const std::vector<WorldNeed>& needs() const override { return needs_; }
  const std::vector<std::string>& places() const override { return places_; }
  void reset(Rng& rng) override;
  /// The fixed test starts (`test_starts`, drawn once from a stream of fixed seed).
  std::size_t test_start_count() const override { return test_position_.size(); }
  void reset_to_test_start(std::size_t index) override;
  void step(std::int64_t action) override;
  const Vector& observation() const override { return observation_; }
  std::span<const double> need_levels() const override { return levels_; }
  bool terminated() const override { return dead_; }
  bool died() const override { return dead_; }
  int place() const override { return place_; }
  std::int64_t steps() const override { return steps_; }
  /// x, y, heading, the rays' free distances, and each patch's fill (what it holds over its
  /// capacity; 1 for an unlimited patch): the live page's frames and test_world.csv.
  const std::vector<WorldTraceField>& trace_fields() const override { return trace_fields_; }
  void trace_state(std::span<double> out) const override;
  /// The walls' size, obstacles, patches, the robot's radius and the rays' angles and range.
  std::string picture_json() const override;

  // --- the arena's own -------------------------------------------------------------------
  const ArenaConfig& config() const { return config_; }
  Vec2 position() const { return position_; }
  double heading() const { return heading_; }
  /// Ray i's free distance (range when clear), rays from -fov/2 (right) to +fov/2 (left).
  std::span<const double> ray_distances() const { return ray_distance_; }
  std::span<const KindPercept> kind_percepts() const { return kinds_; }
  /// What each patch holds now.
  std::span<const double> patch_amounts() const { return amount_; }
  /// The patch consumed from in the last step (-1 none) and the amount.
  int consumed_patch() const { return consumed_patch_; }
  double consumed_amount() const { return consumed_amount_; }
  /// The last move was stopped by a wall or an obstacle.
  bool bumped() const { return bumped_; }
  /// Places the robot (tests); the next observation is made at once.
  void place_robot(Vec2 p, double heading);

 private:
  void start();
  void sense();
  void observe();
  double gaussian();
  void set_heading(double h);  // and its cosine and sine
  void draw_start(Rng& rng, Vec2& position, double& heading, double* levels) const;

  ArenaConfig config_;
  std::vector<WorldNeed> needs_;
  std::vector<std::string> places_;
  std::vector<WorldTraceField> trace_fields_;
  Vec2 position_;
  double heading_ = 0, cos_heading_ = 1, sin_heading_ = 0;
  double cos_half_fov_ = -1;  // the resource sensor's
  std::vector<double> levels_;
  std::vector<double> amount_;
  std::vector<double> ray_distance_;
  std::vector<double> ray_cos_, ray_sin_;  // the rays' directions relative to the heading
  std::vector<KindPercept> kinds_;
  Vector observation_;
  std::vector<Vec2> test_position_;
  std::vector<double> test_heading_, test_levels_;  // levels: test_starts x needs
  Rng noise_;
  bool noisy_ = false;
  bool dead_ = false;
  bool bumped_ = false;
  int place_ = -1;
  int consumed_patch_ = -1;
  double consumed_amount_ = 0;
  std::int64_t steps_ = 0;
};

/// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace mindgraph::arena
