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

// --- the `world:` section ---------------------------------------------------------------

mindgraph::SourceLocation at(const YAML::Node& node, const std::string& file,
                             const std::string& path) {
  const YAML::Mark m = node.Mark();
  return {file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, path};
}

Config parse(const YAML::Node& section, const std::string& file) {
  Config c;
  mindgraph::Diagnostics problems;
  const auto number = [&](const char* key, double& out, double lo, double hi) {
    const YAML::Node n = section[key];
    if (!n) return;
    try {
      const double v = n.as<double>();
      if (!(v >= lo && v <= hi)) throw std::range_error("out of range");
      out = v;
    } catch (const std::exception&) {
      problems.error(at(n, file, std::string("world.") + key),
                     std::string("world.") + key + " is not a number in [" + std::to_string(lo) +
                         ", " + std::to_string(hi) + "]",
                     "a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
  };
  const auto integer = [&](const char* key, int& out, int lo, int hi) {
    double v = out;
    number(key, v, lo, hi);
    if (v != std::floor(v))
      problems.error(at(section[key], file, std::string("world.") + key),
                     std::string("world.") + key + " is not a whole number", "an integer");
    out = static_cast<int>(v);
  };
  static const std::array<std::string, 9> known = {"type",     "length",      "food",
                                                   "max",      "homeostasis", "decay",
                                                   "recharge", "initial_min", "initial_max"};
  for (const auto& kv : section) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) == known.end())
      problems.error(at(kv.first, file, "world." + key), "unknown key world." + key,
                     "one of type, length, food, max, homeostasis, decay, recharge, "
                     "initial_min, initial_max");
  }
  integer("length", c.length, 2, 1000);
  c.food = c.length - 1;
  integer("food", c.food, 0, 999);
  number("max", c.max, 1e-9, 1e9);
  c.homeostasis = std::min(c.homeostasis, c.max);
  number("homeostasis", c.homeostasis, 0, 1e9);
  number("decay", c.decay, 0, 1e9);
  number("recharge", c.recharge, 0, 1e9);
  c.initial_max = static_cast<int>(std::min<double>(c.initial_max, c.max));
  integer("initial_min", c.initial_min, 0, 1000000000);
  integer("initial_max", c.initial_max, 0, 1000000000);
  if (section["food"] && c.food >= c.length)
    problems.error(at(section["food"], file, "world.food"),
                   "the food cell " + std::to_string(c.food) + " is outside the corridor (0 .. " +
                       std::to_string(c.length - 1) + ")",
                   "a cell below world.length");
  if (c.homeostasis > c.max)
    problems.error(
        at(section, file, "world.homeostasis"),
        "homeostasis " + std::to_string(c.homeostasis) + " is above max " + std::to_string(c.max),
        "homeostasis <= max");
  if (c.initial_min > c.initial_max || c.initial_max > c.max)
    problems.error(at(section, file, "world.initial_max"),
                   "the initial energy range [" + std::to_string(c.initial_min) + ", " +
                       std::to_string(c.initial_max) + "] is empty or above max",
                   "initial_min <= initial_max <= max");
  problems.throw_if_any();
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
      [](mindgraph::Mind& mind, const YAML::Node& section, const std::string& file) {
        auto world = std::make_shared<corridor::Corridor>(corridor::parse(section, file));
        mind.provide<mindgraph::World>(world);
      },
      [](const mindgraph::Mind& mind) {
        const auto* world = mind.find_service<mindgraph::World>();
        const auto* corridor = dynamic_cast<const corridor::Corridor*>(world);
        return corridor != nullptr ? corridor::describe(corridor->config()) : YAML::Node();
      }});
}
