// The reference architectures of architectures/arena/ (docs/arena.md): every one validates
// and trains through the `episodic` protocol's run folder; `extends` and `--set` reach the
// world's keys; the same seed gives the same bytes (with actuator and sensor noise on),
// another seed other bytes.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/world.hpp"

namespace fs = std::filesystem;
namespace ex = mindgraph::experiment;
using Catch::Matchers::Contains;

namespace {

ex::RunRequest arena_request(const std::string& file, const fs::path& out, int episodes = 20) {
  ex::RunRequest r;
  r.architecture = file;
  r.episodes = episodes;
  r.max_steps = 200;
  r.test_episodes = 3;
  r.test_max_steps = 200;
  r.checkpoint_every = 0;
  r.out_dir = out.string();
  return r;
}

std::string arena_file(const std::string& name) {
  return mindgraph::testing::source_path("architectures/arena/" + name);
}

}  // namespace

TEST_CASE("arena architectures: every file validates and trains briefly", "[arena]") {
  const auto dir = mindgraph::testing::scratch_dir("arena_architectures");
  int files = 0;
  for (const auto& e :
       fs::directory_iterator(mindgraph::testing::source_path("architectures/arena"))) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const std::string file = e.path().string();
    INFO(file);
    std::string problems;
    for (const auto& d : mindgraph::validate_architecture(file)) problems += d.str() + "\n";
    CHECK(problems.empty());
    const auto summary = ex::execute_run(arena_request(file, dir / e.path().stem(), 5));
    CHECK(summary.completed);
    const std::string train = mindgraph::testing::read_text(dir / e.path().stem() / "train.csv");
    CHECK_THAT(train, Contains("mean_energy,"));
  }
  CHECK(files >= 9);  // base, two_needs, M1 and M2 over one need and scenarios I, II, III
  // The two-need files have both needs and a visit column per patch.
  const std::string test = mindgraph::testing::read_text(dir / "m2_scenario_iii" / "test.csv");
  CHECK_THAT(test, Contains("mean_energy,mean_hydration,final_energy,final_hydration,in_food1,"
                            "in_food2,in_food3,in_water1"));
}

TEST_CASE("arena architectures: extends and --set reach every world key", "[arena]") {
  const auto arch =
      mindgraph::load_architecture(arena_file("m2_scenario_ii.yaml"),
                                   {"world.robot.speed=0.4", "world.rays.count=5",
                                    "world.sensor.occlusion=false", "world.resources[0].rate=0.05",
                                    "world.needs[1].homeostasis=0.6", "world.actuator_noise=0.1"});
  auto mind = mindgraph::build_mind(arch, 1);
  const auto info = mind->find_service<mindgraph::World>();
  REQUIRE(info != nullptr);
  CHECK(info->observation_size() == 5 + 3 * 2 + 2);  // the rays, food and water, two needs
  CHECK(info->needs()[1].name == "hydration");
  CHECK(info->needs()[1].homeostasis == 0.6);
  CHECK(info->places() ==
        std::vector<std::string>{"food1", "food2", "water1", "water2"});  // scenario II's
  // run.json's resolved world shows the values set.
  const auto dir = mindgraph::testing::scratch_dir("arena_set");
  auto req = arena_request(arena_file("m2_scenario_ii.yaml"), dir / "out", 3);
  req.overrides = {"world.robot.speed=0.4", "world.rays.count=5", "world.resources[0].rate=0.05"};
  REQUIRE(ex::execute_run(req).completed);
  const auto run = nlohmann::json::parse(mindgraph::testing::read_text(dir / "out" / "run.json"));
  const auto& world = run["world"]["config"];
  CHECK(world["robot"]["speed"] == 0.4);
  CHECK(world["rays"]["count"] == 5);
  CHECK(world["resources"][0]["rate"] == 0.05);
  CHECK(world["obstacles"].size() == 1);  // scenario II's wall, through extends
  CHECK(world["needs"].size() == 2);
}

TEST_CASE("arena: the same seed gives the same bytes, noise included; another seed others",
          "[arena]") {
  const auto dir = mindgraph::testing::scratch_dir("arena_determinism");
  auto run = [&](const std::string& name, std::uint64_t seed) {
    auto req = arena_request(arena_file("m1_scenario_i.yaml"), dir / name, 15);
    req.overrides = {"world.actuator_noise=0.2", "world.sensor_noise=0.05"};
    req.seed = seed;
    REQUIRE(ex::execute_run(req).completed);
    return mindgraph::testing::read_text(dir / name / "train.csv") +
           mindgraph::testing::read_text(dir / name / "test_trace.csv") +
           mindgraph::testing::read_text(dir / name / "weights_last.csv");
  };
  const std::string a = run("a", 5), b = run("b", 5), c = run("c", 6);
  CHECK(a.size() > 1000);
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("arena: sensing.arena_pose records the trajectory, inside the walls", "[arena]") {
  const auto dir = mindgraph::testing::scratch_dir("arena_pose");
  auto req = arena_request(arena_file("m1_scenario_ii.yaml"), dir / "out", 2);
  req.overrides = {"memories.pose=vector",
                   "codelets.pose={type: sensing.arena_pose, inputs: {world: world}, "
                   "outputs: {pose: pose}}"};
  req.record = "pose";
  REQUIRE(ex::execute_run(req).completed);
  std::ifstream in(dir / "out" / "test_record.csv");
  std::string line;
  std::getline(in, line);
  CHECK(line == "test,step,pose_0,pose_1,pose_2");
  int rows = 0;
  while (std::getline(in, line)) {
    double x = 0, y = 0, heading = 0;
    int test = 0, step = 0;
    REQUIRE(std::sscanf(line.c_str(), "%d,%d,%lf,%lf,%lf", &test, &step, &x, &y, &heading) == 5);
    CHECK((x >= 0.02 && x <= 0.98 && y >= 0.02 && y <= 0.98));
    CHECK(std::abs(heading) <= 3.14159265358979323846);
    CHECK_FALSE((x > 0.45 - 0.02 && x < 0.55 + 0.02 && y > 0.2 && y < 0.8));  // the wall
    ++rows;
  }
  CHECK(rows > 100);
}
