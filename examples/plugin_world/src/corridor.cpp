// corridor: a world from outside the mindgraph tree, built as a plugin. A corridor of
// `length` cells, one food patch, one need (energy) that decays by `decay` per step and
// refills by `recharge` per step spent on the food, death at 0. Actions: 0 stay, 1 left,
// 2 right. The agent observes its position and its energy, both scaled to [0, 1]. The test
// phase starts once from every cell, energy at homeostasis.
//
// It implements mindgraph::World (mindgraph/world.hpp), so the `episodic` protocol drives it
// and the domain-general codelets (motor.world, sensing.observation, sensing.need,
// drive.world_need, learning.rbf_features, learning.linear_q) learn on it.
//
//   world: {type: corridor, length: 12, food: 11, decay: 1, recharge: 4}
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mindgraph/diagnostics.hpp>
#include <mindgraph/mind.hpp>
#include <mindgraph/plugin.hpp>
#include <mindgraph/world.hpp>
#include <mindgraph/world_manifest.hpp>
#include <mindgraph/world_registry.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace corridor {

struct Config {
  int length = 10;  // cells 0 .. length-1
  int food = 9;     // the food patch's cell
  double max = 20;  // energy in [0, max]
  double homeostasis = 12;
  double decay = 1;     // per step
  double recharge = 3;  // per step that ends on the food
  int initial_min = 5;  // reset draws an integer energy in [initial_min, initial_max]
  int initial_max = 20;
};

class Corridor final : public mindgraph::World {
 public:
  explicit Corridor(Config c) : c_(c), needs_{{"energy", 0.0, c.max, c.homeostasis}} {
    observation_ = mindgraph::Vector::Zero(2);
  }

  std::int64_t action_count() const override { return 3; }
  std::size_t observation_size() const override { return 2; }
  const std::vector<mindgraph::WorldNeed>& needs() const override { return needs_; }
  const std::vector<std::string>& places() const override { return places_; }
  std::size_t test_start_count() const override { return static_cast<std::size_t>(c_.length); }

  void reset(mindgraph::Rng& rng) override {
    // The order of the draws fixes what a seed means: energy, then the cell.
    energy_[0] = static_cast<double>(rng.uniform_int(c_.initial_min, c_.initial_max));
    x_ = static_cast<int>(rng.uniform_int(0, c_.length - 1));
    start();
  }
  void reset_to_test_start(std::size_t index) override {
    x_ = static_cast<int>(index % static_cast<std::size_t>(c_.length));
    energy_[0] = c_.homeostasis;
    start();
  }
  void step(std::int64_t action) override {
    if (action < 0 || action > 2)
      throw std::out_of_range("corridor: action " + std::to_string(action) +
                              " is not 0 (stay), 1 (left) or 2 (right)");
    if (action == 1) x_ = std::max(0, x_ - 1);
    if (action == 2) x_ = std::min(c_.length - 1, x_ + 1);
    energy_[0] -= c_.decay;
    if (x_ == c_.food) energy_[0] = std::min(c_.max, energy_[0] + c_.recharge);
    dead_ = energy_[0] <= 0.0;
    ++steps_;
    observe();
  }

  const mindgraph::Vector& observation() const override { return observation_; }
  std::span<const double> need_levels() const override { return energy_; }
  bool terminated() const override { return dead_; }
  bool died() const override { return dead_; }
  int place() const override { return x_ == c_.food ? 0 : -1; }
  std::int64_t steps() const override { return steps_; }

  const Config& config() const { return c_; }

 private:
  void start() {
    dead_ = false;
    steps_ = 0;
    observe();
  }
  void observe() {
    observation_[0] = static_cast<double>(x_) / static_cast<double>(c_.length - 1);
    observation_[1] = energy_[0] / c_.max;
  }

  Config c_;
  std::vector<mindgraph::WorldNeed> needs_;
  std::vector<std::string> places_{"food"};
  int x_ = 0;
  std::array<double, 1> energy_{};
  bool dead_ = false;
  std::int64_t steps_ = 0;
  mindgraph::Vector observation_;
};

// --- the `world:` section: keys declared in a manifest, which mindgraph checks (types,
// ranges, unknown keys with did-you-mean, file:line:col) before install() runs; install()
// adds the rules between keys.

std::shared_ptr<const mindgraph::WorldManifest> manifest() {
  using mindgraph::WorldKey;
  auto m = std::make_shared<mindgraph::WorldManifest>();
  m->name = "corridor";
  m->doc =
      "A corridor of `length` cells with one food patch and one need, `energy`, that decays "
      "by `decay` per step and refills by `recharge` per step on the food; death at 0. "
      "Actions: 0 stay, 1 left, 2 right; the observation is the cell and the energy, both "
      "scaled to [0, 1]; tests start once from every cell at homeostasis. The example world "
      "plugin (examples/plugin_world).";
  m->keys = {
      WorldKey::integer("length", "cells of the corridor").range(2, 1000).def(std::int64_t{10}),
      WorldKey::integer("food", "the food patch's cell").at_least(0).def_doc("length - 1"),
      WorldKey::number("max", "the energy's maximum").above(0).def(20.0),
      WorldKey::number("homeostasis", "the energy's homeostatic level").at_least(0).def(12.0),
      WorldKey::number("decay", "energy lost per step (the metabolism)").at_least(0).def(1.0),
      WorldKey::number("recharge", "energy gained per step on the food").at_least(0).def(3.0),
      WorldKey::integer("initial_min", "lowest energy a training episode starts with")
          .at_least(0)
          .def(std::int64_t{5}),
      WorldKey::integer("initial_max", "highest energy a training episode starts with")
          .at_least(0)
          .def(std::int64_t{20})};
  m->services.push_back({typeid(mindgraph::World), "world (the World interface)",
                         "mindgraph::World", "the corridor"});
  return m;
}

/// The checked values as a Config; the rules between keys are reported at their values.
Config build(const mindgraph::WorldSection& section) {
  const mindgraph::WorldRecord& v = section.values;
  Config c;
  c.length = static_cast<int>(v.integer("length").value_or(c.length));
  c.food = static_cast<int>(v.integer("food").value_or(c.length - 1));
  c.max = v.number("max").value_or(c.max);
  c.homeostasis = v.number("homeostasis").value_or(c.homeostasis);
  c.decay = v.number("decay").value_or(c.decay);
  c.recharge = v.number("recharge").value_or(c.recharge);
  c.initial_min = static_cast<int>(v.integer("initial_min").value_or(c.initial_min));
  c.initial_max = static_cast<int>(v.integer("initial_max").value_or(c.initial_max));
  if (c.food >= c.length)
    section.problems.error(v.at("food").where,
                           "the food cell " + std::to_string(c.food) +
                               " is outside the corridor (0 .. " + std::to_string(c.length - 1) +
                               ")",
                           "a cell below world.length");
  if (c.homeostasis > c.max)
    section.problems.error(
        v.at("homeostasis").where,
        "homeostasis " + std::to_string(c.homeostasis) + " is above max " + std::to_string(c.max),
        "homeostasis <= max");
  if (c.initial_min > c.initial_max || c.initial_max > c.max)
    section.problems.error(v.at("initial_max").where,
                           "the initial energy range [" + std::to_string(c.initial_min) + ", " +
                               std::to_string(c.initial_max) + "] is empty or above max",
                           "initial_min <= initial_max <= max");
  return c;
}

YAML::Node describe(const Config& c) {
  YAML::Node n;
  n["type"] = "corridor";
  n["length"] = c.length;
  n["food"] = c.food;
  n["max"] = c.max;
  n["homeostasis"] = c.homeostasis;
  n["decay"] = c.decay;
  n["recharge"] = c.recharge;
  n["initial_min"] = c.initial_min;
  n["initial_max"] = c.initial_max;
  return n;
}

}  // namespace corridor

MINDGRAPH_PLUGIN(registry) {
  registry.add_world_type(mindgraph::WorldType{
      "corridor",
      "A corridor with one food patch and one need (energy): the example world plugin "
      "(examples/plugin_world)",
      [](mindgraph::Mind& mind, const mindgraph::WorldSection& section) {
        const corridor::Config config = corridor::build(section);
        if (section.problems.empty())  // no world when any key is wrong
          mind.provide<mindgraph::World>(std::make_shared<corridor::Corridor>(config));
      },
      [](const mindgraph::Mind& mind) {
        const auto* world = mind.find_service<mindgraph::World>();
        const auto* corridor = dynamic_cast<const corridor::Corridor*>(world);
        return corridor != nullptr ? corridor::describe(corridor->config()) : YAML::Node();
      },
      corridor::manifest()});
}
