// A world the program provides (ExperimentOptions::world / RunRequest::world, the hook
// Python's mg.GymWorld uses): m1_vector.yaml, which has no `world:` section, trains on a
// world built in C++ here; `world: {type: external}` needs one and says so at its line; a
// file whose world is of another type refuses a provided one.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/world.hpp"

namespace fs = std::filesystem;
namespace ex = mindgraph::experiment;
using Catch::Matchers::Contains;

namespace {

/// A corridor of 6 cells with the food at the end, energy decaying by 1 and refilled by 3.
class ProvidedLine final : public mindgraph::World {
 public:
  std::int64_t action_count() const override { return 3; }
  std::size_t observation_size() const override { return 2; }
  const std::vector<mindgraph::WorldNeed>& needs() const override { return needs_; }
  void reset(mindgraph::Rng& rng) override {
    x_ = static_cast<int>(rng.uniform_int(0, 5));
    energy_[0] = static_cast<double>(rng.uniform_int(5, 20));
    steps_ = 0;
    observe();
  }
  void step(std::int64_t a) override {
    if (a < 0 || a > 2) throw std::out_of_range("line: action " + std::to_string(a));
    if (a == 1) x_ = std::max(0, x_ - 1);
    if (a == 2) x_ = std::min(5, x_ + 1);
    energy_[0] -= 1;
    if (x_ == 5) energy_[0] = std::min(20.0, energy_[0] + 3);
    ++steps_;
    observe();
  }
  const mindgraph::Vector& observation() const override { return obs_; }
  std::span<const double> need_levels() const override { return energy_; }
  bool terminated() const override { return energy_[0] <= 0; }
  bool died() const override { return energy_[0] <= 0; }
  std::int64_t steps() const override { return steps_; }

 private:
  void observe() {
    obs_[0] = x_ / 5.0;
    obs_[1] = energy_[0] / 20.0;
  }
  std::vector<mindgraph::WorldNeed> needs_{{"energy", 0.0, 20.0, 12.0}};
  int x_ = 0;
  std::array<double, 1> energy_{};
  std::int64_t steps_ = 0;
  mindgraph::Vector obs_ = mindgraph::Vector::Zero(2);
};

std::string provided_m1_vector() {
  return mindgraph::testing::source_path("architectures/generic/m1_vector.yaml");
}

ex::RunRequest provided_request(const std::string& file, const fs::path& out) {
  ex::RunRequest r;
  r.architecture = file;
  r.episodes = 40;
  r.max_steps = 100;
  r.test_episodes = 2;
  r.test_max_steps = 100;
  r.out_dir = out.string();
  r.world = std::make_shared<ProvidedLine>();
  return r;
}

}  // namespace

TEST_CASE("provided world: a world-less file trains on the program's world",
          "[worlds][provided_world]") {
  const auto dir = mindgraph::testing::scratch_dir("provided_world");
  const auto a = ex::execute_run(provided_request(provided_m1_vector(), dir / "a"));
  const auto b = ex::execute_run(provided_request(provided_m1_vector(), dir / "b"));
  CHECK(a.completed);
  CHECK(a.train_steps > 0);
  for (const char* name : {"train.csv", "test.csv", "test_trace.csv"})
    CHECK(mindgraph::testing::read_text(dir / "a" / name) ==
          mindgraph::testing::read_text(dir / "b" / name));
  // Without a world the same file cannot be built: the codelets say what they need.
  CHECK_THROWS_WITH(ex::Experiment(provided_m1_vector()), Contains("needs a world"));
}

TEST_CASE("provided world: world type external", "[worlds][provided_world]") {
  const auto dir = mindgraph::testing::scratch_dir("provided_world_external");
  const fs::path file = dir / "ext.yaml";
  std::ofstream(file) << "extends: " << provided_m1_vector()
                      << "\nname: ext\nworld: {type: external}\n";
  CHECK(ex::execute_run(provided_request(file.string(), dir / "run")).completed);
  // Run without one: an error at the file's world.type.
  ex::RunRequest none = provided_request(file.string(), dir / "none");
  none.world = nullptr;
  CHECK_THROWS_WITH(ex::execute_run(none),
                    Contains("ext.yaml:3") && Contains("no world was provided by the program"));
  std::ofstream(dir / "ext_keys.yaml")
      << "extends: " << provided_m1_vector() << "\nname: ext\nworld: {type: external, length: 3}\n";
  ex::ExperimentOptions with_world;
  with_world.world = std::make_shared<ProvidedLine>();
  CHECK_THROWS_WITH(ex::Experiment((dir / "ext_keys.yaml").string(), with_world),
                    Contains("unknown key 'length'"));
}

TEST_CASE("provided world: a file with its own world refuses one", "[worlds][provided_world]") {
  ex::ExperimentOptions o;
  o.world = std::make_shared<ProvidedLine>();
  CHECK_THROWS_WITH(
      ex::Experiment(mindgraph::testing::source_path("architectures/experiments/exp06.yaml"), o),
      Contains("a world was provided by the program") && Contains("type 'grid'"));
}
