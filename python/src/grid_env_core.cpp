#include "grid_env_core.hpp"

#include <stdexcept>
#include <string>

#include "mindgraph/experiment/fused_loop.hpp"
#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/codelets/liking/liking.hpp"
#include "mindgraph/codelets/reward/reward.hpp"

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
  return m;
}

EnvStepper::EnvStepper(EnvModel model)
    : model_(std::move(model)),
      table_(model_.world),
      stations_(model_.world),
      nonzero_(static_cast<std::size_t>(model_.features)) {}

inline void EnvStepper::features(const grid::GridState& s, double* obs) const {
  // fill() writes every feature; the one-hot blocks are cleared each time (HotCells
  // unknown), since obs is the caller's buffer, not one the stepper owns. nonzero_ is scratch.
  learning::HotCells hot;
  learning::fill(model_.layout, model_.world, stations_, table_, s, obs,
                 const_cast<int*>(nonzero_.data()), hot);
}

void EnvStepper::reset(EnvSlot& slot, double* obs) const {
  grid::reset(model_.world, slot.state, slot.rng);
  slot.t = 0;
  slot.done = false;
  features(slot.state, obs);
}

void EnvStepper::place(EnvSlot& slot, int x, int y, const double* levels, int n_levels,
                       double* obs) const {
  const grid::GridWorldConfig& w = model_.world;
  if (x < 0 || x >= w.width || y < 0 || y >= w.height)
    throw std::invalid_argument("start cell (" + std::to_string(x) + ", " + std::to_string(y) +
                                ") is outside the " + std::to_string(w.width) + " x " +
                                std::to_string(w.height) + " grid");
  if (n_levels == 0) {
    grid::place_at_homeostasis(w, slot.state, x, y);
  } else {
    if (n_levels != static_cast<int>(w.needs.size()))
      throw std::invalid_argument("expected " + std::to_string(w.needs.size()) +
                                  " need level(s), got " + std::to_string(n_levels));
    std::array<double, grid::kMaxNeeds> l{};
    for (int i = 0; i < n_levels; ++i) l[static_cast<std::size_t>(i)] = levels[i];
    grid::place(w, slot.state, x, y, l);
  }
  slot.t = 0;
  slot.done = false;
  features(slot.state, obs);
}

inline double EnvStepper::step(EnvSlot& slot, int action, double* obs, bool& terminated,
                               bool& truncated) const {
  const grid::GridWorldConfig& w = model_.world;
  grid::apply_action(w, slot.state, action, w.slip_probability > 0 ? &slot.rng : nullptr);
  ++slot.t;
  // What reward.drive / reward.drive_plus_liking compute from the drive codelet's D1.
  const double d = motivation::drive(slot.state.level[0], model_.homeostasis);
  const double r = model_.liking
                       ? motivation::r2(d, motivation::liking(w, slot.state.station,
                                                              model_.liking_scale),
                                        model_.want_weight, model_.like_weight)
                       : motivation::r1(d);
  features(slot.state, obs);
  terminated = slot.state.dead;
  truncated = !terminated && slot.t >= model_.max_steps;
  slot.done = terminated || truncated;
  return r;
}

void EnvStepper::step_all(EnvSlot* slots, int n, const std::int64_t* actions, double* obs,
                          double* reward, bool* terminated, bool* truncated) const {
  for (int i = 0; i < n; ++i)
    if (actions[i] < 0 || actions[i] >= grid::kActionCount)
      throw std::invalid_argument("action " + std::to_string(actions[i]) + " of env " +
                                  std::to_string(i) + " is outside 0..4");
  const int f = model_.features;
  for (int i = 0; i < n; ++i) {
    double* o = obs + static_cast<std::ptrdiff_t>(i) * f;
    EnvSlot& s = slots[i];
    if (s.done) {
      reset(s, o);
      reward[i] = 0.0;
      terminated[i] = false;
      truncated[i] = false;
    } else {
      reward[i] = step(s, static_cast<int>(actions[i]), o, terminated[i], truncated[i]);
    }
  }
}

}  // namespace mindgraph::python
