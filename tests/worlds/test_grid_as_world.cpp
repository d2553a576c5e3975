// The grid through the World interface (mindgraph/grid/grid_as_world.hpp): a step is the
// grid's own apply_action, the test starts are the model's 50, and the generic `episodic`
// protocol trains architectures/generic/m1_grid.yaml on it with the domain-general codelets.
#include <catch2/catch.hpp>
#include <filesystem>

#include "../agent/agent_helpers.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/grid/grid_as_world.hpp"
#include "mindgraph/grid/test_starts.hpp"

namespace fs = std::filesystem;
namespace ex = mindgraph::experiment;
using mindgraph::Rng;
using mindgraph::grid::GridAsWorld;
using mindgraph::grid::GridState;
using mindgraph::grid::GridWorldConfig;

namespace {
GridWorldConfig two_station_world(double slip = 0) {
  GridWorldConfig cfg;
  cfg.stations = {{"A", 4, 2, 2, 2, 3.0, 3.0, 0, {}}, {"B", 13, 4, 2, 2, 3.0, 2.0, 0, {}}};
  cfg.slip_probability = slip;
  return cfg;
}
}  // namespace

TEST_CASE("grid as World: every step is apply_action's, slips from the reset's stream",
          "[worlds][grid]") {
  const double slip = GENERATE(0.0, 0.3);
  const GridWorldConfig cfg = two_station_world(slip);
  GridAsWorld world(cfg);
  Rng a(11), b(11);
  world.reset(a);
  GridState expect;
  mindgraph::grid::reset(cfg, expect, b);
  CHECK(world.state() == expect);
  for (int t = 0; t < 300 && !world.terminated(); ++t) {
    const int action = (t * 7 + 3) % mindgraph::grid::kActionCount;
    world.step(action);
    mindgraph::grid::apply_action(cfg, expect, action, slip > 0 ? &b : nullptr);
    REQUIRE(world.state() == expect);
    CHECK(world.observation()[0] == expect.x / 19.0);
    CHECK(world.observation()[1] == expect.y / 19.0);
    CHECK(world.place() == expect.station);
    CHECK(world.need_levels()[0] == expect.level[0]);
  }
  CHECK(world.places() == std::vector<std::string>{"A", "B"});
  CHECK(world.action_count() == 5);
  CHECK_THROWS_WITH(world.step(5),
                    "grid: action 5 is not one of 0 (Stop), 1 (Up), 2 (Down), "
                    "3 (Left), 4 (Right)");
}

TEST_CASE("grid as World: the 50 test starts, at homeostasis", "[worlds][grid]") {
  const GridWorldConfig cfg = two_station_world();
  GridAsWorld world(cfg);
  REQUIRE(world.test_start_count() == 50);
  for (std::size_t i = 0; i < 50; ++i) {
    world.reset_to_test_start(i);
    CHECK(world.state().x == mindgraph::grid::kTestStarts[i].first);
    CHECK(world.state().y == mindgraph::grid::kTestStarts[i].second);
    CHECK(world.need_levels()[0] == 30.0);
    CHECK(world.steps() == 0);
  }
  CHECK_THROWS_WITH(world.reset_to_test_start(50), "grid: test start 50 of 50");
  GridWorldConfig small = cfg;
  small.width = small.height = 10;
  small.stations = {{"A", 1, 1, 2, 2, 3.0, 3.0, 0, {}}};
  CHECK(GridAsWorld(small).test_start_count() == 0);  // the 50 cells do not fit
}

TEST_CASE("grid as World: the episodic protocol trains the generic M1 on the grid",
          "[worlds][grid][episodic]") {
  const auto dir = mindgraph::testing::scratch_dir("grid_as_world");
  ex::RunRequest r;
  r.architecture = mindgraph::testing::source_path("architectures/generic/m1_grid.yaml");
  r.episodes = 60;
  r.max_steps = 300;
  r.test_episodes = 50;
  r.test_max_steps = 100;
  r.out_dir = (dir / "out").string();
  const auto summary = ex::execute_run(r);
  CHECK(summary.completed);
  CHECK(summary.tests == 50);
  const std::string test = mindgraph::testing::read_text(dir / "out" / "test.csv");
  CHECK(test.rfind("test,start,steps,reward,died,truncated,mean_drive,mean_energy,final_energy,"
                   "in_A,in_B,in_C,in_D\n",
                   0) == 0);
  r.out_dir = (dir / "again").string();
  ex::execute_run(r);  // same seed, same bytes
  for (const char* f : {"train.csv", "test.csv", "weights_last.csv"})
    CHECK(mindgraph::testing::read_text(dir / "out" / f) ==
          mindgraph::testing::read_text(dir / "again" / f));
}
