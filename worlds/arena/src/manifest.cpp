// The `world: {type: arena}` section: its manifest (every key with its type, default and
// range, which the framework checks at file:line:col) and the rules between keys, which
// only the world can see: a patch or the start inside an obstacle or outside the walls,
// obstacles that leave the robot no room, a need that no patch feeds.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

#include "mindgraph/arena/builtins.hpp"
#include "mindgraph/arena/world.hpp"

namespace mindgraph::arena {

namespace {

WorldKey point(std::string name, std::string doc) {
  return std::move(WorldKey::numbers(std::move(name), std::move(doc))
                       .count(2)
                       .shape("[x, y]")
                       .expect("[x, y], metres from the lower-left corner"));
}

}  // namespace

WorldManifest arena_manifest() {
  WorldManifest m;
  m.name = "arena";
  m.doc =
      "A continuous 2D arena with walls and optional rectangular or circular obstacles; a "
      "differential-drive robot (actions 0 forward, 1 turn left, 2 turn right, 3 stay) with "
      "proximity rays and a resource sensor; resource patches of named kinds (food, water, ...) "
      "that feed needs, with consumption rates, optional depletion and regrowth and a hedonic "
      "value; several needs with metabolism, homeostasis, maximum and death at 0; optional "
      "actuator and sensor noise from the run's seeded stream (docs/arena.md).";
  m.keys = {
      WorldKey::numbers("size", "the arena's width and height, metres")
          .count(2)
          .shape("[width, height]")
          .expect("[width, height], two positive numbers")
          .range(1e-3, 1e4)
          .def(std::vector<double>{1.0, 1.0}),
      WorldKey::records(
          "obstacles", "obstacle",
          "rectangles `{min, max}` or circles `{shape: circle, center, radius}`",
          {WorldKey::choice("shape", {"rect", "circle"}, "the obstacle's shape")
               .def(std::string("rect")),
           point("min", "rect: the lower-left corner"),
           point("max", "rect: the upper-right corner"), point("center", "circle: the center"),
           WorldKey::number("radius", "circle: the radius").above(0)})
          .def_doc("none"),
      WorldKey::records(
          "resources", "resource",
          "the resource patches (discs); the robot consumes from the one its center is on",
          {WorldKey::string("name", "unique; names the visit column `in_<name>`")
               .safe()
               .def_doc("`<kind><index>`"),
           WorldKey::string("kind",
                            "what it is: food, water or any name; needs name it in `fed_by`")
               .safe()
               .require(),
           point("at", "the patch's center").require(),
           WorldKey::number("radius", "the patch's radius, metres").above(0).def(0.05),
           WorldKey::number("rate", "level gained per step on it (at most what the need lacks)")
               .at_least(0)
               .def(0.02),
           WorldKey::number("capacity", "what it holds at each reset; consumption depletes it")
               .at_least(0)
               .def_doc("endless"),
           WorldKey::number("regrowth", "regained per step, up to the capacity")
               .at_least(0)
               .def(0.0),
           WorldKey::number("pleasure", "its hedonic value (liking.arena_pleasure, M2)")
               .range(-100, 100)
               .def(0.0)})
          .count(1, 64)
          .require(),
      WorldKey::records(
          "needs", "need", "the robot's needs (drives follow their order)",
          {WorldKey::string("name", "unique").safe().require(),
           WorldKey::string("fed_by", "the kind of resource that feeds it")
               .safe()
               .def_doc("the need's name"),
           WorldKey::number("max", "the level's maximum").above(0).def(1.0),
           WorldKey::number("homeostasis", "the homeostatic level, within [0, max]")
               .at_least(0)
               .def(0.7),
           WorldKey::number("metabolism", "level lost per step").at_least(0).def(0.002),
           WorldKey::numbers("initial", "`[lo, hi]`: each reset draws the level uniformly in it")
               .count(2)
               .shape("[lo, hi]")
               .expect("[lo, hi] with 0 < lo <= hi <= max")
               .at_least(0)
               .def(std::vector<double>{0.3, 1.0})})
          .count(1, 4)
          .require(),
      WorldKey::record(
          "robot", "the robot's body",
          {WorldKey::number("radius", "its radius, metres").above(0).def(0.02),
           WorldKey::number("wheel_base", "distance between its wheels, metres").above(0).def(0.05),
           WorldKey::number("speed", "wheel speed of `forward`, m/s").at_least(0).def(0.1),
           WorldKey::number("turn_speed", "wheel speed of `left` / `right` (wheels opposite), m/s")
               .at_least(0)
               .def(0.05),
           WorldKey::number("dt", "seconds per step").above(0).def(0.1),
           point("start", "a fixed start").def_doc("drawn in free space at each reset"),
           WorldKey::number("heading", "the start's heading, degrees (0: +x, 90: +y)")
               .range(-360, 360)
               .def_doc("drawn at each reset")})
          .def_doc("the defaults"),
      WorldKey::record("rays", "the proximity rays",
                       {WorldKey::integer("count", "how many, spread over the field of view")
                            .range(0, 64)
                            .def(std::int64_t{8}),
                        WorldKey::number("range", "how far they reach, metres").above(0).def(0.2),
                        WorldKey::number("fov", "field of view, degrees, centred on the heading")
                            .above(0)
                            .range(0, 360)
                            .def(270.0)})
          .def_doc("the defaults"),
      WorldKey::record(
          "sensor", "the resource sensor: the nearest patch of each kind",
          {WorldKey::number("range", "how far it sees, metres (to a patch's edge)")
               .above(0)
               .def(0.6),
           WorldKey::number("fov", "field of view, degrees").above(0).range(0, 360).def(360.0),
           WorldKey::boolean("occlusion", "obstacles hide the patches behind them").def(true)})
          .def_doc("the defaults"),
      WorldKey::integer("test_starts",
                        "fixed test starts, drawn once in free space from a stream of a fixed "
                        "seed (every model and seed is tested from the same); 0: tests draw "
                        "their starts as training does")
          .range(0, 10000)
          .def(std::int64_t{20}),
      WorldKey::number("actuator_noise", "relative standard deviation of each wheel's speed")
          .range(0, 10)
          .def(0.0),
      WorldKey::number("sensor_noise", "standard deviation of each distance reading, in ranges")
          .range(0, 10)
          .def(0.0)};
  m.notes =
      "### Dynamics\n\n"
      "Each step: the action sets the wheel speeds (forward: both `robot.speed`; left / right: "
      "the wheels opposite at `robot.turn_speed`; stay: none), each multiplied by "
      "(1 + actuator_noise N(0, 1)); v = (l + r) / 2, w = (r - l) / wheel_base; the robot moves "
      "v dt along its heading at mid-step and turns w dt. The move is swept against the walls "
      "and every obstacle (the disc of the robot's radius against the rectangle or circle grown "
      "by it) and stops just short of the first contact: no speed carries it through (no "
      "tunnelling). Then each need loses its `metabolism`; on a patch (its center within the "
      "patch's radius; the first listed when several) the need its kind feeds gains min(rate, "
      "what the patch holds, max - level), which the patch loses; every patch regrows by "
      "`regrowth` up to its `capacity`, and is full again at each reset. A need at 0 is death: "
      "the episode ends. Reset draws, in this order, the start (uniform in free space, unless "
      "`robot.start`), the heading (unless `robot.heading`), each need's level (uniform in "
      "`initial`) and, with noise on, the seed of the world's noise stream: the same seed gives "
      "the same bytes. Tests start from `test_starts` fixed starts (position, heading, levels), "
      "drawn the same way once, from a stream of a fixed seed: every model and every seed is "
      "tested from the same starts.\n\n"
      "### Observation\n\n"
      "`sensing.observation` reads, each in [0, 1]: per ray its proximity 1 - d / range (0: "
      "clear; rays spread evenly over `rays.fov`, from the right edge to the left); per kind (in "
      "order of first appearance among the resources) seen (0/1), bearing (0.5 ahead, 1 at the "
      "left edge of the sensor's field of view, 0 at the right) and closeness 1 - d / range to "
      "the nearest patch's edge (0 when none is seen: out of range or view, empty, or hidden by "
      "an obstacle with `sensor.occlusion`); per need its level / max. `sensing.arena_rays` and "
      "`sensing.arena_resources` give the same readings as separate vectors; "
      "`liking.arena_pleasure` the `pleasure` of the patch the robot is on (M2). The places "
      "(visit columns `in_<name>`) are the patches.\n\n"
      "### Errors\n\n"
      "Beyond the keys' types and ranges (a negative or NaN speed, rate or metabolism, rays of "
      "range 0: at the value's line and column), the arena reports, each at its value: a "
      "resource center outside the walls or inside an obstacle; a start where the robot does "
      "not fit (outside the walls, or overlapping an obstacle); obstacles that leave no room "
      "for the robot anywhere; a rectangle whose `max` is not above its `min`; a circle or a "
      "rectangle without its keys; two resources or two needs of one name; homeostasis above "
      "max; `initial` outside (0, max]. All are input errors: exit 2, nothing written. A "
      "need whose `fed_by` names no resource kind is a warning at its `fed_by` (or at the "
      "need, when `fed_by` is left to the need's name), naming the need and the kind: "
      "`mindgraph validate` and `run` print it and go on (the need only falls, and the robot "
      "dies of it).\n";
  m.services.push_back(
      {typeid(World), "world (the World interface)", "mindgraph::World", "the arena as any world"});
  m.services.push_back({typeid(ArenaWorld), "arena world", "mindgraph::arena::ArenaWorld",
                        "the robot, its sensors and the patches"});
  return m;
}

namespace {

class Builder {
 public:
  Builder(const WorldRecord& v, Diagnostics& problems) : v_(v), problems_(problems) {}

  ArenaConfig build() {
    if (auto s = v_.numbers("size"); s && s->size() == 2) c_.width = (*s)[0], c_.height = (*s)[1];
    read_robot();
    for (const WorldRecord& o : v_.records("obstacles")) read_obstacle(o);
    for (const WorldRecord& p : v_.records("resources")) read_patch(p);
    for (const WorldRecord& n : v_.records("needs")) read_need(n);
    if (const auto* r = first(v_, "rays")) {
      c_.rays.count = static_cast<int>(r->integer("count").value_or(c_.rays.count));
      c_.rays.range = r->number("range").value_or(c_.rays.range);
      c_.rays.fov = r->number("fov").value_or(c_.rays.fov);
    }
    if (const auto* s = first(v_, "sensor")) {
      c_.sensor.range = s->number("range").value_or(c_.sensor.range);
      c_.sensor.fov = s->number("fov").value_or(c_.sensor.fov);
      c_.sensor.occlusion = s->flag("occlusion").value_or(c_.sensor.occlusion);
    }
    c_.test_starts = static_cast<int>(v_.integer("test_starts").value_or(20));
    c_.actuator_noise = v_.number("actuator_noise").value_or(0.0);
    c_.sensor_noise = v_.number("sensor_noise").value_or(0.0);
    find_free_point();
    check_start();
    return std::move(c_);
  }

 private:
  static const WorldRecord* first(const WorldRecord& v, std::string_view key) {
    const auto& r = v.records(key);
    return r.empty() || !r.front().is_map ? nullptr : &r.front();
  }

  void error(const SourceLocation& where, std::string message, std::string expected) {
    problems_.error(where, std::move(message), std::move(expected));
  }

  bool inside_walls(Vec2 p, double margin) const {
    return p.x - margin >= 0 && p.x + margin <= c_.width && p.y - margin >= 0 &&
           p.y + margin <= c_.height;
  }

  void read_robot() {
    const WorldRecord* r = first(v_, "robot");
    if (r == nullptr) return;
    Robot& b = c_.robot;
    b.radius = r->number("radius").value_or(b.radius);
    b.wheel_base = r->number("wheel_base").value_or(b.wheel_base);
    b.speed = r->number("speed").value_or(b.speed);
    b.turn_speed = r->number("turn_speed").value_or(b.turn_speed);
    b.dt = r->number("dt").value_or(b.dt);
    if (auto s = r->numbers("start"); s && s->size() == 2) {
      b.start = Vec2{(*s)[0], (*s)[1]};
      start_where_ = r->at("start").where;
    }
    if (auto h = r->number("heading")) b.start_heading = *h * std::numbers::pi / 180.0;
  }

  void read_obstacle(const WorldRecord& o) {
    if (!o.is_map) return;
    Shape s;
    const bool circle = o.text("shape").value_or("rect") == "circle";
    if (circle) {
      s.kind = Shape::Kind::Circle;
      auto c = o.numbers("center");
      auto r = o.number("radius");
      if (!o.given("center") || !o.given("radius")) {
        error(o.where, "a circle needs `center` and `radius`",
              "{shape: circle, center: [x, y], radius: r}");
        return;
      }
      if (!c || c->size() != 2 || !r) return;
      s.lo = {(*c)[0], (*c)[1]};
      s.r = *r;
    } else {
      auto lo = o.numbers("min");
      auto hi = o.numbers("max");
      if (!o.given("min") || !o.given("max")) {
        error(o.where, "a rectangle needs `min` and `max`", "{min: [x0, y0], max: [x1, y1]}");
        return;
      }
      if (!lo || !hi || lo->size() != 2 || hi->size() != 2) return;
      s.lo = {(*lo)[0], (*lo)[1]};
      s.hi = {(*hi)[0], (*hi)[1]};
      if (!(s.hi.x > s.lo.x && s.hi.y > s.lo.y)) {
        error(o.at("max").where,
              fmt::format("the rectangle's max [{}, {}] is not above its min [{}, {}]", s.hi.x,
                          s.hi.y, s.lo.x, s.lo.y),
              "max above min on both axes");
        return;
      }
    }
    c_.obstacles.push_back(s);
  }

  void read_patch(const WorldRecord& p) {
    if (!p.is_map) return;
    Patch patch;
    patch.kind = p.text("kind").value_or("");
    if (patch.kind.empty()) return;  // reported by the check (required)
    auto at = p.numbers("at");
    if (!at || at->size() != 2) return;
    patch.at = {(*at)[0], (*at)[1]};
    patch.radius = p.number("radius").value_or(patch.radius);
    patch.rate = p.number("rate").value_or(patch.rate);
    if (auto cap = p.number("capacity")) patch.capacity = *cap;
    patch.regrowth = p.number("regrowth").value_or(0.0);
    patch.pleasure = p.number("pleasure").value_or(0.0);
    auto k = std::find(c_.kinds.begin(), c_.kinds.end(), patch.kind);
    patch.kind_index = static_cast<int>(k - c_.kinds.begin());
    if (k == c_.kinds.end()) c_.kinds.push_back(patch.kind);
    patch.name = p.text("name").value_or(fmt::format("{}{}", patch.kind, c_.patches.size()));
    const SourceLocation& where = p.at("at").where;
    if (!inside_walls(patch.at, 0.0))
      error(where,
            fmt::format("the resource '{}' at [{}, {}] is outside the walls [0, {}] x [0, {}]",
                        patch.name, patch.at.x, patch.at.y, c_.width, c_.height),
            "a center inside world.size");
    for (const Shape& s : c_.obstacles)
      if (overlaps(patch.at, s, 0.0)) {
        error(where,
              fmt::format("the resource '{}' at [{}, {}] is inside an obstacle", patch.name,
                          patch.at.x, patch.at.y),
              "a center in free space");
        break;
      }
    for (const Patch& q : c_.patches)
      if (q.name == patch.name)
        error(p.at("name").given ? p.at("name").where : p.where,
              fmt::format("two resources are named '{}'", patch.name), "unique resource names");
    c_.patches.push_back(patch);
  }

  void read_need(const WorldRecord& n) {
    if (!n.is_map) return;
    Need need;
    need.name = n.text("name").value_or("");
    if (need.name.empty()) return;
    need.fed_by = n.text("fed_by").value_or(need.name);
    need.max = n.number("max").value_or(need.max);
    need.homeostasis = n.number("homeostasis").value_or(need.homeostasis);
    need.metabolism = n.number("metabolism").value_or(need.metabolism);
    if (auto in = n.numbers("initial"); in && in->size() == 2)
      need.initial_lo = (*in)[0], need.initial_hi = (*in)[1];
    if (need.homeostasis > need.max)
      error(n.at("homeostasis").where,
            fmt::format("need '{}': homeostasis {} is above max {}", need.name, need.homeostasis,
                        need.max),
            "homeostasis <= max");
    if (!(need.initial_lo > 0 && need.initial_lo <= need.initial_hi && need.initial_hi <= need.max))
      error(n.at("initial").where,
            fmt::format("need '{}': initial [{}, {}] is not within (0, max = {}]", need.name,
                        need.initial_lo, need.initial_hi, need.max),
            "[lo, hi] with 0 < lo <= hi <= max");
    auto k = std::find(c_.kinds.begin(), c_.kinds.end(), need.fed_by);
    if (k == c_.kinds.end()) {
      // A warning, not an error: the world runs (the need only decays, to death), which may
      // be what a scenario means to show; the file is most likely a typo of a kind.
      std::string kinds;
      for (const auto& s : c_.kinds) kinds += (kinds.empty() ? "" : ", ") + s;
      problems_.warning(n.at("fed_by").given ? n.at("fed_by").where : n.where,
                        fmt::format("need '{}' has no resource that feeds it: no resource is of "
                                    "kind '{}' (its level only falls: the robot can only die "
                                    "of it)",
                                    need.name, need.fed_by),
                        "`fed_by` naming a resource kind: " + kinds);
    } else {
      need.kind_index = static_cast<int>(k - c_.kinds.begin());
    }
    for (const Need& q : c_.needs)
      if (q.name == need.name)
        error(n.at("name").where, fmt::format("two needs are named '{}'", need.name),
              "unique need names");
    c_.needs.push_back(need);
  }

  bool free(Vec2 p) const {
    for (const Shape& s : c_.obstacles)
      if (overlaps(p, s, c_.robot.radius)) return false;
    return inside_walls(p, c_.robot.radius);
  }

  void find_free_point() {
    // A 200 x 200 lattice over the room the robot's center has: the first free point.
    const double r = c_.robot.radius;
    if (2 * r < c_.width && 2 * r < c_.height)
      for (int i = 0; i < 200; ++i)
        for (int j = 0; j < 200; ++j) {
          const Vec2 p{r + (c_.width - 2 * r) * (i + 0.5) / 200.0,
                       r + (c_.height - 2 * r) * (j + 0.5) / 200.0};
          if (free(p)) {
            c_.free_point = p;
            return;
          }
        }
    const WorldValue& obstacles = v_.at("obstacles");
    error(obstacles.given ? obstacles.where : v_.where,
          fmt::format("the obstacles leave no free space for the robot (radius {}) in the {} x "
                      "{} arena",
                      r, c_.width, c_.height),
          "obstacles that leave room for the robot");
  }

  void check_start() {
    if (!c_.robot.start) return;
    const Vec2 p = *c_.robot.start;
    if (!inside_walls(p, c_.robot.radius))
      error(start_where_,
            fmt::format("the start [{}, {}] is outside the walls (the robot's radius {} inside "
                        "[0, {}] x [0, {}])",
                        p.x, p.y, c_.robot.radius, c_.width, c_.height),
            "a start where the robot fits");
    else if (!free(p))
      error(start_where_,
            fmt::format("the start [{}, {}] is inside an obstacle (the robot's radius {})", p.x,
                        p.y, c_.robot.radius),
            "a start in free space");
  }

  const WorldRecord& v_;
  Diagnostics& problems_;
  ArenaConfig c_;
  SourceLocation start_where_;
};

}  // namespace

ArenaConfig build_arena(const WorldRecord& values, Diagnostics& problems) {
  return Builder(values, problems).build();
}

YAML::Node to_yaml(const ArenaConfig& c) {
  YAML::Node n;
  n["type"] = "arena";
  n["size"].push_back(c.width);
  n["size"].push_back(c.height);
  n["obstacles"] = YAML::Node(YAML::NodeType::Sequence);
  for (const Shape& s : c.obstacles) {
    YAML::Node o;
    if (s.kind == Shape::Kind::Circle) {
      o["shape"] = "circle";
      o["center"].push_back(s.lo.x);
      o["center"].push_back(s.lo.y);
      o["radius"] = s.r;
    } else {
      o["shape"] = "rect";
      o["min"].push_back(s.lo.x);
      o["min"].push_back(s.lo.y);
      o["max"].push_back(s.hi.x);
      o["max"].push_back(s.hi.y);
    }
    n["obstacles"].push_back(o);
  }
  for (const Patch& p : c.patches) {
    YAML::Node r;
    r["name"] = p.name;
    r["kind"] = p.kind;
    r["at"].push_back(p.at.x);
    r["at"].push_back(p.at.y);
    r["radius"] = p.radius;
    r["rate"] = p.rate;
    if (std::isfinite(p.capacity)) r["capacity"] = p.capacity;
    r["regrowth"] = p.regrowth;
    r["pleasure"] = p.pleasure;
    n["resources"].push_back(r);
  }
  for (const Need& q : c.needs) {
    YAML::Node r;
    r["name"] = q.name;
    r["fed_by"] = q.fed_by;
    r["max"] = q.max;
    r["homeostasis"] = q.homeostasis;
    r["metabolism"] = q.metabolism;
    r["initial"].push_back(q.initial_lo);
    r["initial"].push_back(q.initial_hi);
    n["needs"].push_back(r);
  }
  YAML::Node robot;
  robot["radius"] = c.robot.radius;
  robot["wheel_base"] = c.robot.wheel_base;
  robot["speed"] = c.robot.speed;
  robot["turn_speed"] = c.robot.turn_speed;
  robot["dt"] = c.robot.dt;
  if (c.robot.start) {
    robot["start"].push_back(c.robot.start->x);
    robot["start"].push_back(c.robot.start->y);
  }
  if (c.robot.start_heading) robot["heading"] = *c.robot.start_heading * 180.0 / std::numbers::pi;
  n["robot"] = robot;
  n["rays"]["count"] = c.rays.count;
  n["rays"]["range"] = c.rays.range;
  n["rays"]["fov"] = c.rays.fov;
  n["sensor"]["range"] = c.sensor.range;
  n["sensor"]["fov"] = c.sensor.fov;
  n["sensor"]["occlusion"] = c.sensor.occlusion;
  n["test_starts"] = c.test_starts;
  n["actuator_noise"] = c.actuator_noise;
  n["sensor_noise"] = c.sensor_noise;
  return n;
}

}  // namespace mindgraph::arena
