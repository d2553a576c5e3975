// The `episodic` protocol over a world from outside the tree: the corridor of
// examples/plugin_world, built as a test plugin, with architectures/generic/m1_vector.yaml's
// domain-general codelets. The same run machinery as the grid's: the run folder, the same
// bytes for the same seed, a resume that ends byte for byte as the uninterrupted run, and
// clear errors when the world offers no World interface.
#include <atomic>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_job.hpp"

namespace fs = std::filesystem;
namespace ex = mindgraph::experiment;
using Catch::Matchers::Contains;

namespace {
/// An architecture file extending m1_vector.yaml with the corridor world (the test plugin,
/// by path: the tests consent with allow_plugins).
std::string corridor_file(const fs::path& dir, const std::string& extra = {}) {
  const fs::path file = dir / "corridor.yaml";
  std::ofstream(file) << "extends: "
                      << mindgraph::testing::source_path("architectures/generic/m1_vector.yaml")
                      << "\nname: corridor_test\nplugins: [" << MINDGRAPH_TEST_PLUGIN_CORRIDOR
                      << "]\nworld: {type: corridor, length: 8, food: 7, decay: 1, recharge: 3}\n"
                      << extra;
  return file.string();
}

ex::RunRequest request(const std::string& file, const fs::path& out) {
  ex::RunRequest r;
  r.architecture = file;
  r.episodes = 120;
  r.max_steps = 200;
  r.test_episodes = 8;
  r.test_max_steps = 200;
  r.checkpoint_every = 25;
  r.out_dir = out.string();
  r.allow_plugins = true;
  return r;
}

const char* const kFiles[] = {"train.csv", "test.csv", "test_trace.csv", "weights_last.csv",
                              "weights_best.csv"};
}  // namespace

TEST_CASE("episodic: a plugin world trains and tests through the run folder",
          "[worlds][episodic]") {
  const auto dir = mindgraph::testing::scratch_dir("episodic_folder");
  const auto summary = ex::execute_run(request(corridor_file(dir), dir / "out"));
  CHECK(summary.completed);
  CHECK(summary.tests == 8);
  for (const char* name : kFiles) CHECK(fs::exists(dir / "out" / name));
  CHECK_FALSE(fs::exists(dir / "out" / "checkpoint.bin"));  // removed once complete
  const std::string train = mindgraph::testing::read_text(dir / "out" / "train.csv");
  CHECK(train.substr(0, train.find('\n')) ==
        "episode,steps,reward,discounted_reward,epsilon,died,truncated,mean_energy,"
        "final_energy,in_food");
  CHECK(std::count(train.begin(), train.end(), '\n') == 121);
  const std::string test = mindgraph::testing::read_text(dir / "out" / "test.csv");
  CHECK(test.substr(0, test.find('\n')) ==
        "test,start,steps,reward,died,truncated,mean_drive,mean_energy,final_energy,in_food");
  const auto info = nlohmann::json::parse(mindgraph::testing::read_text(dir / "out" / "run.json"));
  CHECK(info["completed"] == true);
  CHECK(info["protocol"]["name"] == "episodic");
  CHECK(info["world"]["needs"][0]["name"] == "energy");
  CHECK(info["world"]["places"][0] == "food");
  CHECK(info["world"]["config"]["length"] == 8);
  CHECK(info.contains("config_hash"));
}

TEST_CASE("episodic: learning is visible in the corridor", "[worlds][episodic]") {
  // The first and the last 100 of 600 training episodes: a learner that finds the food
  // survives longer. (Deterministic by seed: the figures are those of this seed.)
  const auto dir = mindgraph::testing::scratch_dir("episodic_learning");
  ex::ExperimentOptions o;
  o.load.plugins.allow_any = true;
  o.run_values = {{"episodes", "600"}, {"max_steps", "300"}, {"test_episodes", "8"}};
  ex::Experiment exp(corridor_file(dir), o);
  std::vector<double> steps;
  exp.on_episode_end([&](const ex::EpisodeStats& s) {
    if (s.phase == ex::Phase::Train) steps.push_back(static_cast<double>(s.steps));
  });
  REQUIRE(exp.run());
  REQUIRE(steps.size() == 600);
  double first = 0, last = 0;
  for (std::size_t i = 0; i < 100; ++i) {
    first += steps[i];
    last += steps[steps.size() - 1 - i];
  }
  INFO("mean steps, first 100: " << first / 100 << ", last 100: " << last / 100);
  CHECK(last > 1.5 * first);
}

TEST_CASE("episodic: same seed, same bytes, and a resumed run ends as the uninterrupted one",
          "[worlds][episodic]") {
  const auto dir = mindgraph::testing::scratch_dir("episodic_bytes");
  const std::string file = corridor_file(dir);
  ex::execute_run(request(file, dir / "a"));
  ex::execute_run(request(file, dir / "b"));
  // Interrupted at episode 60 (between two checkpoints), then resumed.
  std::atomic<bool> stop{false};
  auto interrupted = request(file, dir / "c");
  interrupted.on_episode = [&](const ex::EpisodeStats& s) {
    if (s.phase == ex::Phase::Train && s.episode == 59) stop = true;
  };
  const auto first = ex::execute_run(interrupted, &stop);
  CHECK(first.interrupted);
  REQUIRE(fs::exists(dir / "c" / "checkpoint.bin"));
  ex::RunRequest resume;
  resume.resume_dir = (dir / "c").string();
  resume.allow_plugins = true;
  const auto second = ex::execute_run(resume);
  CHECK(second.completed);
  CHECK(second.resumed);
  for (const char* name : kFiles) {
    INFO(name);
    const std::string a = mindgraph::testing::read_text(dir / "a" / name);
    CHECK(a == mindgraph::testing::read_text(dir / "b" / name));
    CHECK(a == mindgraph::testing::read_text(dir / "c" / name));
  }
}

TEST_CASE("episodic: a world without the World interface is an input error", "[worlds][episodic]") {
  const auto dir = mindgraph::testing::scratch_dir("episodic_no_world");
  // test_world (the loader tests' world type) offers a service of its own, not World (the
  // grid offers both since it has the World interface, tests/worlds/test_grid_as_world.cpp).
  const fs::path file = dir / "no_world.yaml";
  std::ofstream(file) << "name: no_world_interface\n"
                         "world: {type: test_world, size: 3}\n"
                         "memories:\n"
                         "  world: {type: int, external: true}\n"
                         "  drive: {type: double, initial: -1}\n"
                         "  reward: double\n"
                         "codelets:\n"
                         "  reward: {type: reward.drive, inputs: {drive: drive}, outputs: {reward: "
                         "reward}}\n"
                         "run: {protocol: episodic}\n";
  try {
    ex::Experiment exp(file.string());
    FAIL("a world without the World interface ran under the episodic protocol");
  } catch (const mindgraph::InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("no_world.yaml:2:"));  // at world:
    CHECK_THAT(std::string(e.what()), Contains("implements the World interface"));
  }
}

TEST_CASE("episodic: bad corridor keys name the file, line and column", "[worlds][episodic]") {
  const auto dir = mindgraph::testing::scratch_dir("episodic_bad_world");
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << "extends: "
                      << mindgraph::testing::source_path("architectures/generic/m1_vector.yaml")
                      << "\nplugins: [" << MINDGRAPH_TEST_PLUGIN_CORRIDOR
                      << "]\nworld: {type: corridor, length: 8, food: 12, lenght: 3}\n";
  ex::ExperimentOptions o;
  o.load.plugins.allow_any = true;
  try {
    ex::Experiment exp(file.string(), o);
    FAIL("a corridor with its food outside loaded");
  } catch (const mindgraph::InputError& e) {
    const std::string text = e.what();
    CHECK_THAT(text, Contains("bad.yaml:3:42"));  // world.food's value
    CHECK_THAT(text, Contains("food cell 12 is outside the corridor"));
    CHECK_THAT(text, Contains("lenght"));  // the manifest's check: unknown key, did you mean
    CHECK_THAT(text, Contains("length"));
  }
}
