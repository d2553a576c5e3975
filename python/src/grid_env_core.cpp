#include "grid_env_core.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/codelets/liking/liking.hpp"
#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/experiment/fused_loop.hpp"

namespace mindgraph::python {

EnvModel env_model_from(const Mind& mind, std::int64_t max_steps) {
  // The reward must be one the env computes (R1 or R2): another reward codelet (mood,
  // several drives, emotions) would silently be replaced by R1 here.
  int rewards = 0;
  for (const auto& n : mind.nodes()) {
    const std::string& t = n.codelet->type_name();
    if (t.rfind("reward.", 0) != 0) continue;
    ++rewards;
    if (t != "reward.drive" && t != "reward.drive_plus_liking")
      throw std::invalid_argument(
          "the grid environment computes M1's reward R1 (reward.drive) "
          "or M2's R2 (reward.drive_plus_liking); codelet '" +
          n.codelet->name() + "' is a " + t);
  }
  if (rewards != 1)
    throw std::invalid_argument(
        "the grid environment needs an M1/M2 architecture (one reward "
        "codelet, reward.drive or reward.drive_plus_liking)");
  const experiment::FusedConfig f = experiment::fused_config_from(mind);
  if (f.world.needs.size() != 1)
    throw std::invalid_argument("the grid environment has one need (energy); this world has " +
                                std::to_string(f.world.needs.size()));
  EnvModel m;
  m.world = f.world;
  m.layout = f.layout;
  m.liking = f.liking;
  m.liking_scale = f.liking_scale;
  m.want_weight = f.want_weight;
  m.like_weight = f.like_weight;
  m.homeostasis = f.world.needs.front().homeostasis;
  m.max_steps = max_steps;
  m.features = f.layout.size(f.world);
  feature_bounds(m);
  return m;
}

void feature_bounds(EnvModel& m) {
  const grid::GridWorldConfig& w = m.world;
  const learning::FeatureLayout& l = m.layout;
  const auto n = static_cast<std::size_t>(m.features);
  m.low.assign(n, std::numeric_limits<double>::infinity());
  m.high.assign(n, -std::numeric_limits<double>::infinity());
  std::size_t i = 0;
  const int drives = l.drive ? static_cast<int>(w.needs.size()) : 0;
  for (int j = 0; j < drives; ++j, ++i) {
    const grid::Need& need = w.needs[static_cast<std::size_t>(j)];
    double least_recharge = 0;  // a station could drain its need
    for (const grid::Station& s : w.stations)
      if (s.need == j) least_recharge = std::min(least_recharge, s.recharge);
    const double floor = std::min(need.min, static_cast<double>(need.initial_min));
    const double ceil =
        std::max({need.max, static_cast<double>(need.initial_max), need.homeostasis});
    const double lo = motivation::drive((floor - need.decay) + least_recharge, need.homeostasis);
    const double hi = motivation::drive(ceil, need.homeostasis);
    if (!l.absolute_drive) {
      m.low[i] = lo;
      m.high[i] = hi;
    } else if (lo >= 0) {
      m.low[i] = lo;
      m.high[i] = hi;
    } else if (hi <= 0) {
      m.low[i] = -hi;
      m.high[i] = -lo;
    } else {
      m.low[i] = 0;
      m.high[i] = std::max(-lo, hi);
    }
  }
  // MinDist, direction and See bits: the features of every cell (they do not depend on the
  // levels), folded over the entries before the one-hot blocks.
  const std::size_t cell_end = static_cast<std::size_t>(
      l.size(static_cast<int>(w.needs.size()), static_cast<int>(w.stations.size()), 0, 0));
  if (cell_end > i) {
    const grid::DistanceTable table(w);
    const grid::StationMap stations(w);
    std::vector<double> f(n);
    std::vector<int> nonzero(n);
    learning::HotCells hot;
    grid::GridState s;
    s.need_count = static_cast<int>(w.needs.size());
    for (std::size_t k = 0; k < w.needs.size(); ++k) s.level[k] = w.needs[k].homeostasis;
    for (int x = 0; x < w.width; ++x)
      for (int y = 0; y < w.height; ++y) {
        s.x = x;
        s.y = y;
        learning::fill(l, w, stations, table, s, f.data(), nonzero.data(), hot);
        for (std::size_t k = i; k < cell_end; ++k) {
          m.low[k] = std::min(m.low[k], f[k]);
          m.high[k] = std::max(m.high[k], f[k]);
        }
      }
  }
  i = cell_end;
  // One-hot Y then X: each column is 1 in its row (column) of cells and 0 elsewhere.
  const auto onehot = [&](bool on, int cells) {
    if (!on) return;
    for (int k = 0; k < cells; ++k, ++i) {
      m.low[i] = cells == 1 ? 1.0 : 0.0;
      m.high[i] = 1.0;
    }
  };
  onehot(l.onehot_y, w.height);
  onehot(l.onehot_x, w.width);
}

EnvStepper::EnvStepper(EnvModel model)
    : model_(std::move(model)),
      table_(model_.world),
      stations_(model_.world),
      nonzero_(static_cast<std::size_t>(model_.features)) {}

void EnvStepper::features(const grid::GridState& s, double* obs, int* nonzero) const {
  // fill() writes every feature; the one-hot blocks are cleared each time (HotCells
  // unknown), since obs is the caller's buffer, not one the stepper owns. The index output
  // is scratch: the caller's per thread, else nonzero_ (threads writing one buffer would
  // fight over its cache lines, and race).
  learning::HotCells hot;
  learning::fill(model_.layout, model_.world, stations_, table_, s, obs,
                 nonzero != nullptr ? nonzero : const_cast<int*>(nonzero_.data()), hot);
}

void EnvStepper::reset(EnvSlot& slot, double* obs, int* nonzero) const {
  grid::reset(model_.world, slot.state, slot.rng);
  slot.t = 0;
  slot.done = false;
  features(slot.state, obs, nonzero);
}

void place_checked(const grid::GridWorldConfig& w, grid::GridState& s, int x, int y,
                   const double* levels, int n_levels) {
  if (x < 0 || x >= w.width || y < 0 || y >= w.height)
    throw std::invalid_argument("start cell (" + std::to_string(x) + ", " + std::to_string(y) +
                                ") is outside the " + std::to_string(w.width) + " x " +
                                std::to_string(w.height) + " grid");
  if (n_levels == 0) {
    grid::place_at_homeostasis(w, s, x, y);
    return;
  }
  if (n_levels != static_cast<int>(w.needs.size()))
    throw std::invalid_argument("expected " + std::to_string(w.needs.size()) +
                                " need level(s), got " + std::to_string(n_levels));
  std::array<double, grid::kMaxNeeds> l{};
  for (int i = 0; i < n_levels; ++i) {
    const grid::Need& need = w.needs[static_cast<std::size_t>(i)];
    if (!(levels[i] >= need.min && levels[i] <= need.max))
      throw std::invalid_argument("level " + fmt::format("{}", levels[i]) + " of need '" +
                                  need.name + "' is outside its range [" +
                                  fmt::format("{}", need.min) + ", " + fmt::format("{}", need.max) +
                                  "]");
    l[static_cast<std::size_t>(i)] = levels[i];
  }
  grid::place(w, s, x, y, l);
}

void EnvStepper::place(EnvSlot& slot, int x, int y, const double* levels, int n_levels,
                       double* obs) const {
  place_checked(model_.world, slot.state, x, y, levels, n_levels);
  slot.t = 0;
  slot.done = false;
  features(slot.state, obs);
}

inline double EnvStepper::step(EnvSlot& slot, int action, double* obs, bool& terminated,
                               bool& truncated, int* nonzero) const {
  const grid::GridWorldConfig& w = model_.world;
  grid::apply_action(w, slot.state, action, w.slip_probability > 0 ? &slot.rng : nullptr);
  ++slot.t;
  // What reward.drive / reward.drive_plus_liking compute from the drive codelet's D1.
  const double d = motivation::drive(slot.state.level[0], model_.homeostasis);
  const double r =
      model_.liking
          ? motivation::r2(d, motivation::liking(w, slot.state.station, model_.liking_scale),
                           model_.want_weight, model_.like_weight)
          : motivation::r1(d);
  features(slot.state, obs, nonzero);
  terminated = slot.state.dead;
  truncated = !terminated && slot.t >= model_.max_steps;
  slot.done = terminated || truncated;
  return r;
}

void EnvStepper::check_actions(const std::int64_t* actions, int n) {
  for (int i = 0; i < n; ++i)
    if (actions[i] < 0 || actions[i] >= grid::kActionCount)
      throw std::invalid_argument("action " + std::to_string(actions[i]) + " of env " +
                                  std::to_string(i) + " is outside 0..4 (Discrete(5))");
}

template <class T>
void EnvStepper::step_rows(EnvSlot* slots, int begin, int end, const std::int64_t* actions, T* obs,
                           double* reward, bool* terminated, bool* truncated, double* scratch,
                           int* nonzero) const {
  const int f = model_.features;
  for (int i = begin; i < end; ++i) {
    T* row = obs + static_cast<std::ptrdiff_t>(i) * f;
    double* o;
    if constexpr (std::is_same_v<T, double>)
      o = row;
    else
      o = scratch;
    EnvSlot& s = slots[i];
    if (s.done) {
      reset(s, o, nonzero);
      reward[i] = 0.0;
      terminated[i] = false;
      truncated[i] = false;
    } else {
      reward[i] = step(s, static_cast<int>(actions[i]), o, terminated[i], truncated[i], nonzero);
    }
    if constexpr (!std::is_same_v<T, double>)
      for (int k = 0; k < f; ++k) row[k] = static_cast<T>(o[k]);
  }
}

template <class T>
void EnvStepper::step_all(EnvSlot* slots, int n, const std::int64_t* actions, T* obs,
                          double* reward, bool* terminated, bool* truncated,
                          double* scratch) const {
  check_actions(actions, n);
  step_rows(slots, 0, n, actions, obs, reward, terminated, truncated, scratch, nullptr);
}

template void EnvStepper::step_all<double>(EnvSlot*, int, const std::int64_t*, double*, double*,
                                           bool*, bool*, double*) const;
template void EnvStepper::step_all<float>(EnvSlot*, int, const std::int64_t*, float*, double*,
                                          bool*, bool*, double*) const;
template void EnvStepper::step_rows<double>(EnvSlot*, int, int, const std::int64_t*, double*,
                                            double*, bool*, bool*, double*, int*) const;
template void EnvStepper::step_rows<float>(EnvSlot*, int, int, const std::int64_t*, float*, double*,
                                           bool*, bool*, double*, int*) const;

}  // namespace mindgraph::python
