#include "mindgraph/grid/world.hpp"

#include <algorithm>
#include <stdexcept>

#include "mindgraph/grid/perception.hpp"

namespace mindgraph::grid {

double metabolism_rate(Metabolism m) {
  switch (m) {
    case Metabolism::Slow:
      return 0.1;
    case Metabolism::Regular:
      return 1.0;
    case Metabolism::Fast:
      return 3.0;
  }
  return 1.0;
}

std::string_view metabolism_name(Metabolism m) {
  switch (m) {
    case Metabolism::Slow:
      return "slow";
    case Metabolism::Regular:
      return "regular";
    case Metabolism::Fast:
      return "fast";
  }
  return "regular";
}

std::string_view world_kind_name(WorldKind k) {
  return k == WorldKind::Same ? "same" : "different";
}

std::vector<Station> reference_stations(WorldKind kind) {
  const bool same = kind == WorldKind::Same;
  // The paper gives corners as (y0, x0): A (2, 4), B (4, 13), C (16, 2), D (14, 15).
  // Fields: name, x0, y0, width, height, recharge, pleasure, need, closed.
  return {Station{"A", 4, 2, 2, 2, same ? 3.0 : 1.0, 3, 0, {}},
          Station{"B", 13, 4, 2, 2, same ? 3.0 : 4.0, 2, 0, {}},
          Station{"C", 2, 16, 2, 2, 3.0, 4, 0, {}},
          Station{"D", 15, 14, 2, 2, same ? 3.0 : 2.0, 1, 0, {}}};
}

GridWorldConfig reference_world(Metabolism metabolism, WorldKind kind) {
  GridWorldConfig cfg;
  cfg.needs[0].decay = metabolism_rate(metabolism);
  cfg.needs[0].decay_name = std::string(metabolism_name(metabolism));
  cfg.stations = reference_stations(kind);
  cfg.world_name = std::string(world_kind_name(kind));
  return cfg;
}

namespace {

// A slip replaces the action by a uniformly drawn different one (see the header).
int slip(double probability, int action, Rng& rng) {
  if (!(rng.uniform() < probability)) return action;
  const int other = static_cast<int>(rng.uniform_int(0, kActionCount - 2));
  return other < action ? other : other + 1;
}

void move(const GridWorldConfig& cfg, GridState& s, int action) {
  switch (action) {
    case kUp:
      if (s.y < cfg.height - 1) ++s.y;
      break;
    case kDown:
      if (s.y > 0) --s.y;
      break;
    case kLeft:
      if (s.x > 0) --s.x;
      break;
    case kRight:
      if (s.x < cfg.width - 1) ++s.x;
      break;
    default:  // kStop
      break;
  }
}

double recharge_for(const GridWorldConfig& cfg, const GridState& s, int need) {
  if (s.station < 0) return 0.0;
  const Station& st = cfg.stations[s.station];
  // A station held by other agents serves them, not us (docs/multi-agent.md). The shift
  // is guarded: a world of more than 32 stations is never shared (the protocol refuses it).
  const bool held = s.station < kMaxSharedStations && ((s.occupied >> s.station) & 1u) != 0;
  return st.need == need && !held && is_open(st, s.step) ? st.recharge : 0.0;
}

// GridState holds at most kMaxNeeds levels; the YAML loader rejects larger worlds, this
// guards worlds built in code.
void check_need_count(const GridWorldConfig& cfg) {
  if (cfg.needs.size() > static_cast<std::size_t>(kMaxNeeds)) {
    throw std::invalid_argument("grid world: " + std::to_string(cfg.needs.size()) +
                                " needs, at most " + std::to_string(kMaxNeeds) + " supported");
  }
}

void start(const GridWorldConfig& cfg, GridState& s, int x, int y) {
  s.x = x;
  s.y = y;
  s.need_count = static_cast<int>(cfg.needs.size());
  s.station = station_at(cfg, x, y);
  s.step = 0;
  s.dead = false;
  s.last_action = -1;
  s.occupied = 0;  // a shared world's protocol fills these after the start
  s.others = 0;
}

}  // namespace

void apply_action(const GridWorldConfig& cfg, GridState& s, int action, Rng* slip_rng) {
  if (action < 0 || action >= kActionCount) {
    throw std::invalid_argument("grid world: action " + std::to_string(action) +
                                " is not one of 0..4 (Stop, Up, Down, Left, Right)");
  }
  if (slip_rng != nullptr && cfg.slip_probability > 0.0) {
    action = slip(cfg.slip_probability, action, *slip_rng);
  }
  move(cfg, s, action);
  s.last_action = action;
  s.station = station_at(cfg, s.x, s.y);
  // Decay first, then recharge and cap: the order (and doing it in place, step by step) fixes
  // the bits of the energy trajectory, e.g. 30 - 0.1 x 300 ends at -1.6e-13, not 0.
  for (int i = 0; i < s.need_count; ++i) s.level[i] -= cfg.needs[i].decay;
  bool dead = false;
  for (int i = 0; i < s.need_count; ++i) {
    s.level[i] = std::min(cfg.needs[i].max, s.level[i] + recharge_for(cfg, s, i));
    dead = dead || s.level[i] <= cfg.needs[i].min;
  }
  s.dead = dead;
  s.step += 1;
}

void reset(const GridWorldConfig& cfg, GridState& s, Rng& rng) {
  check_need_count(cfg);
  s.level.fill(0.0);
  for (std::size_t i = 0; i < cfg.needs.size(); ++i) {
    s.level[i] =
        static_cast<double>(rng.uniform_int(cfg.needs[i].initial_min, cfg.needs[i].initial_max));
  }
  const int x = static_cast<int>(rng.uniform_int(0, cfg.width - 1));
  const int y = static_cast<int>(rng.uniform_int(0, cfg.height - 1));
  start(cfg, s, x, y);
}

void place(const GridWorldConfig& cfg, GridState& s, int x, int y,
           const std::array<double, kMaxNeeds>& levels) {
  check_need_count(cfg);
  s.level.fill(0.0);
  for (std::size_t i = 0; i < cfg.needs.size(); ++i) s.level[i] = levels[i];
  start(cfg, s, x, y);
}

void place_at_homeostasis(const GridWorldConfig& cfg, GridState& s, int x, int y) {
  std::array<double, kMaxNeeds> levels{};
  for (std::size_t i = 0; i < cfg.needs.size(); ++i) levels[i] = cfg.needs[i].homeostasis;
  place(cfg, s, x, y, levels);
}

}  // namespace mindgraph::grid
