// The arena's dynamics and sensors (world.hpp): one step of the robot, its needs and the
// patches, then what its sensors read.
#include "mindgraph/arena/world.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

namespace mindgraph::arena {

namespace {
constexpr double kPi = std::numbers::pi;
// How far short of a contact a stopped move ends (metres): the robot stays outside.
constexpr double kContactGap = 1e-9;
constexpr double kDegrees = kPi / 180.0;
}  // namespace

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

ArenaWorld::ArenaWorld(ArenaConfig config) : config_(std::move(config)) {
  for (const Need& n : config_.needs) needs_.push_back({n.name, 0.0, n.max, n.homeostasis});
  for (const Patch& p : config_.patches) places_.push_back(p.name);
  trace_fields_ = {{"x", 1, false},
                   {"y", 1, false},
                   {"heading", 1, false},
                   {"rays", static_cast<std::size_t>(config_.rays.count), true},
                   {"fill", config_.patches.size(), true}};
  levels_.assign(config_.needs.size(), 0.0);
  amount_.resize(config_.patches.size());
  for (std::size_t i = 0; i < amount_.size(); ++i) amount_[i] = config_.patches[i].capacity;
  const auto n = static_cast<std::size_t>(config_.rays.count);
  ray_distance_.assign(n, config_.rays.range);
  ray_cos_.resize(n);
  ray_sin_.resize(n);
  const double fov = config_.rays.fov * kDegrees;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = n == 1 ? 0.0
                     // A full circle does not repeat its first ray at its end.
                     : fov >= 2.0 * kPi - 1e-12
                         ? -kPi + 2.0 * kPi * static_cast<double>(i) / static_cast<double>(n)
                         : -fov / 2.0 + fov * static_cast<double>(i) / static_cast<double>(n - 1);
    ray_cos_[i] = std::cos(a);
    ray_sin_[i] = std::sin(a);
  }
  kinds_.assign(config_.kinds.size(), KindPercept{});
  observation_ = Vector::Zero(static_cast<Eigen::Index>(config_.observation_size()));
  cos_half_fov_ = std::cos(0.5 * config_.sensor.fov * kDegrees);
  noisy_ = config_.actuator_noise > 0.0 || config_.sensor_noise > 0.0;
  position_ = config_.free_point;
  // The fixed test starts: drawn as training draws them, from a stream of their own with a
  // fixed seed, so that every model and seed is tested from the same starts.
  const auto tests = static_cast<std::size_t>(config_.test_starts);
  test_position_.resize(tests);
  test_heading_.resize(tests);
  test_levels_.resize(tests * config_.needs.size());
  Rng starts(0xa4e7a);
  for (std::size_t i = 0; i < tests; ++i)
    draw_start(starts, test_position_[i], test_heading_[i],
               test_levels_.data() + i * config_.needs.size());
}

void ArenaWorld::draw_start(Rng& rng, Vec2& position, double& heading, double* levels) const {
  // The order of the draws fixes what a seed means: position, heading, levels.
  const Robot& r = config_.robot;
  if (r.start) {
    position = *r.start;
  } else {
    position = config_.free_point;
    for (int tries = 0; tries < 1000; ++tries) {
      const Vec2 p{rng.uniform(r.radius, config_.width - r.radius),
                   rng.uniform(r.radius, config_.height - r.radius)};
      bool free = true;
      for (const Shape& s : config_.obstacles) free = free && !overlaps(p, s, r.radius);
      if (free) {
        position = p;
        break;
      }
    }
  }
  heading = r.start_heading ? *r.start_heading : rng.uniform(-kPi, kPi);
  for (std::size_t i = 0; i < config_.needs.size(); ++i) {
    const Need& n = config_.needs[i];
    levels[i] = rng.uniform(n.initial_lo, n.initial_hi);
  }
}

void ArenaWorld::reset(Rng& rng) {
  double heading = 0;
  draw_start(rng, position_, heading, levels_.data());
  set_heading(heading);
  if (noisy_) noise_.reseed(rng());  // the noise stream's seed: drawn last
  start();
}

void ArenaWorld::reset_to_test_start(std::size_t index) {
  const std::size_t i = index % test_position_.size();
  position_ = test_position_[i];
  set_heading(test_heading_[i]);
  const std::size_t n = levels_.size();
  for (std::size_t k = 0; k < n; ++k) levels_[k] = test_levels_[i * n + k];
  // The noise of a test episode: its own stream, fixed by the start's index.
  if (noisy_) noise_.reseed(0x7e57 + i);
  start();
}

void ArenaWorld::place_robot(Vec2 p, double heading) {
  position_ = p;
  set_heading(wrap_angle(heading));
  sense();
  observe();
}

void ArenaWorld::start() {
  for (std::size_t i = 0; i < amount_.size(); ++i) amount_[i] = config_.patches[i].capacity;
  dead_ = false;
  bumped_ = false;
  steps_ = 0;
  consumed_patch_ = -1;
  consumed_amount_ = 0;
  place_ = -1;
  for (std::size_t i = 0; i < config_.patches.size(); ++i) {
    const Patch& p = config_.patches[i];
    const Vec2 m = position_ - p.at;
    if (dot(m, m) <= p.radius * p.radius) {
      place_ = static_cast<int>(i);
      break;
    }
  }
  sense();
  observe();
}

void ArenaWorld::set_heading(double h) {
  heading_ = h;
  cos_heading_ = std::cos(h);
  sin_heading_ = std::sin(h);
}

double ArenaWorld::gaussian() {
  // Box-Muller, one of the pair (the stream's order stays simple to state).
  const double u1 = 1.0 - noise_.uniform();  // (0, 1]
  const double u2 = noise_.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

void ArenaWorld::step(std::int64_t action) {
  if (action < 0 || action >= kActionCount)
    throw std::out_of_range("arena: action " + std::to_string(action) +
                            " is not 0 (forward), 1 (left), 2 (right) or 3 (stay)");
  const Robot& r = config_.robot;
  double left = 0, right = 0;
  if (action == kForward) left = right = r.speed;
  if (action == kLeft) left = -r.turn_speed, right = r.turn_speed;
  if (action == kRight) left = r.turn_speed, right = -r.turn_speed;
  if (config_.actuator_noise > 0.0 && action != kStay) {
    left *= 1.0 + config_.actuator_noise * gaussian();
    right *= 1.0 + config_.actuator_noise * gaussian();
  }
  const double v = 0.5 * (left + right);
  const double w = (right - left) / r.wheel_base;
  bumped_ = false;
  if (v != 0.0) {
    // Along the heading at mid-step (the heading itself when the wheels turn alike).
    double cm = cos_heading_, sm = sin_heading_;
    if (w != 0.0) {
      const double mid = heading_ + 0.5 * w * r.dt;
      cm = std::cos(mid);
      sm = std::sin(mid);
    }
    const Vec2 move{v * r.dt * cm, v * r.dt * sm};
    double t = sweep_walls(position_, move, config_.width, config_.height, r.radius);
    for (const Shape& s : config_.obstacles) t = std::min(t, sweep(position_, move, s, r.radius));
    if (t < 1.0) {
      bumped_ = true;
      t = std::max(0.0, t - kContactGap / length(move));
    }
    position_ = position_ + t * move;
  }
  if (w != 0.0) set_heading(wrap_angle(heading_ + w * r.dt));

  // Needs and patches.
  for (std::size_t i = 0; i < levels_.size(); ++i) levels_[i] -= config_.needs[i].metabolism;
  place_ = -1;
  consumed_patch_ = -1;
  consumed_amount_ = 0;
  for (std::size_t i = 0; i < config_.patches.size(); ++i) {
    const Patch& p = config_.patches[i];
    const Vec2 m = position_ - p.at;
    if (dot(m, m) > p.radius * p.radius) continue;
    place_ = static_cast<int>(i);
    for (std::size_t k = 0; k < levels_.size(); ++k) {
      const Need& n = config_.needs[k];
      if (n.kind_index != p.kind_index) continue;
      const double gain = std::max(0.0, std::min({p.rate, amount_[i], n.max - levels_[k]}));
      levels_[k] += gain;
      amount_[i] -= gain;
      consumed_patch_ = place_;
      consumed_amount_ += gain;
    }
    break;  // one patch at a time: the first the robot is on
  }
  for (std::size_t i = 0; i < amount_.size(); ++i) {
    const Patch& p = config_.patches[i];
    if (p.regrowth > 0.0) amount_[i] = std::min(p.capacity, amount_[i] + p.regrowth);
  }
  dead_ = false;
  for (double& level : levels_)
    if (level <= 0.0) {
      level = 0.0;
      dead_ = true;
    }
  ++steps_;
  sense();
  observe();
}

void ArenaWorld::trace_state(std::span<double> out) const {
  std::size_t j = 0;
  const auto put = [&](double v) {
    if (j < out.size()) out[j] = v;
    ++j;
  };
  put(position_.x);
  put(position_.y);
  put(heading_);
  for (const double d : ray_distance_) put(d);
  for (std::size_t i = 0; i < amount_.size(); ++i) {
    const double cap = config_.patches[i].capacity;
    put(std::isfinite(cap) && cap > 0.0 ? amount_[i] / cap : 1.0);
  }
}

std::string ArenaWorld::picture_json() const {
  nlohmann::ordered_json p;
  p["kind"] = "arena";
  p["width"] = config_.width;
  p["height"] = config_.height;
  nlohmann::ordered_json obstacles = nlohmann::ordered_json::array();
  for (const Shape& o : config_.obstacles) {
    if (o.kind == Shape::Kind::Circle)
      obstacles.push_back({{"shape", "circle"}, {"center", {o.lo.x, o.lo.y}}, {"radius", o.r}});
    else
      obstacles.push_back(
          {{"shape", "rect"}, {"min", {o.lo.x, o.lo.y}}, {"max", {o.hi.x, o.hi.y}}});
  }
  p["obstacles"] = std::move(obstacles);
  nlohmann::ordered_json patches = nlohmann::ordered_json::array();
  for (const Patch& r : config_.patches)
    patches.push_back({{"name", r.name},
                       {"kind", r.kind},
                       {"at", {r.at.x, r.at.y}},
                       {"radius", r.radius},
                       {"rate", r.rate},
                       {"capacity", std::isfinite(r.capacity) ? nlohmann::ordered_json(r.capacity)
                                                              : nlohmann::ordered_json(nullptr)},
                       {"regrowth", r.regrowth},
                       {"pleasure", r.pleasure}});
  p["patches"] = std::move(patches);
  p["kinds"] = config_.kinds;
  p["robot"] = {{"radius", config_.robot.radius}};
  nlohmann::ordered_json angles = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < ray_cos_.size(); ++i)
    angles.push_back(std::atan2(ray_sin_[i], ray_cos_[i]));
  p["rays"] = {{"count", config_.rays.count}, {"range", config_.rays.range}, {"angles", angles}};
  return p.dump();
}

void ArenaWorld::sense() {
  // The rays' directions: the heading's rotation of their fixed offsets (one sincos a step).
  const double ch = cos_heading_, sh = sin_heading_;
  const double range = config_.rays.range;
  for (std::size_t i = 0; i < ray_distance_.size(); ++i) {
    const Vec2 d{range * (ch * ray_cos_[i] - sh * ray_sin_[i]),
                 range * (sh * ray_cos_[i] + ch * ray_sin_[i])};
    double t = sweep_walls(position_, d, config_.width, config_.height, 0.0);
    for (const Shape& s : config_.obstacles) t = std::min(t, sweep(position_, d, s, 0.0));
    double dist = t * range;
    if (config_.sensor_noise > 0.0)
      dist = std::clamp(dist + config_.sensor_noise * range * gaussian(), 0.0, range);
    ray_distance_[i] = dist;
  }
  const ResourceSensor& s = config_.sensor;
  const double cos_half_fov = cos_half_fov_;
  const bool all_round = s.fov >= 360.0;
  for (KindPercept& k : kinds_) k = KindPercept{};
  for (std::size_t i = 0; i < config_.patches.size(); ++i) {
    if (!(amount_[i] > 0.0)) continue;  // an empty patch shows nothing
    const Patch& p = config_.patches[i];
    const Vec2 to = p.at - position_;
    const double centre = length(to);
    const double dist = std::max(0.0, centre - p.radius);
    if (dist > s.range) continue;
    KindPercept& k = kinds_[static_cast<std::size_t>(p.kind_index)];
    if (k.seen && k.distance <= dist) continue;
    // Within the field of view: the angle between the heading and the patch's center.
    if (!all_round && dist > 0.0 && ch * to.x + sh * to.y < centre * cos_half_fov) continue;
    if (s.occlusion && dist > 0.0) {
      bool hidden = false;
      for (const Shape& o : config_.obstacles)
        hidden = hidden || sweep(position_, to, o, 0.0) < 1.0;
      if (hidden) continue;
    }
    k = KindPercept{true, 0.0, dist, static_cast<int>(i)};
  }
  for (KindPercept& k : kinds_) {
    if (!k.seen) continue;
    const Vec2 to = config_.patches[static_cast<std::size_t>(k.patch)].at - position_;
    // The bearing in the robot's frame (positive to the left).
    k.bearing =
        to.x == 0.0 && to.y == 0.0 ? 0.0 : std::atan2(ch * to.y - sh * to.x, ch * to.x + sh * to.y);
    if (config_.sensor_noise > 0.0)
      k.distance =
          std::clamp(k.distance + config_.sensor_noise * s.range * gaussian(), 0.0, s.range);
  }
}

void ArenaWorld::observe() {
  Eigen::Index j = 0;
  const double range = config_.rays.range;
  for (const double d : ray_distance_) observation_[j++] = 1.0 - d / range;
  const double half_fov = 0.5 * config_.sensor.fov * kDegrees;
  for (const KindPercept& k : kinds_) {
    observation_[j++] = k.seen ? 1.0 : 0.0;
    observation_[j++] = k.seen ? std::clamp(0.5 + 0.5 * k.bearing / half_fov, 0.0, 1.0) : 0.5;
    observation_[j++] = k.seen ? 1.0 - k.distance / config_.sensor.range : 0.0;
  }
  for (std::size_t i = 0; i < levels_.size(); ++i)
    observation_[j++] = levels_[i] / config_.needs[i].max;
}

}  // namespace mindgraph::arena
