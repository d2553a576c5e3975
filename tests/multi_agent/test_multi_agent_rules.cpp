// The interaction rules of a shared world (docs/multi-agent.md), each on a situation built
// by hand with agents that do what the test tells them: station capacity (the first there
// keeps it, the other gets no recharge; capacity 2 and 0; per station), shared cells, the
// order of acting within a step, a dead agent leaving the world, the episode's end.
#include <catch2/catch.hpp>

#include "mindgraph/grid/world.hpp"
#include "multi_agent_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::testing;

namespace {
// B's cells in the "different" world: x 13..14, y 4..5; recharge 4, decay 1, energy 30.
const std::string kTwoOnB =
    "  - {name: a, extends: stand.yaml, start: [13, 4]}\n"
    "  - {name: b, extends: stand.yaml, start: [14, 4]}\n";

void test_phase(experiment::MultiAgentProtocol& p) {
  p.skip_training();
  p.step();  // the first step of the first test episode
}
}  // namespace

TEST_CASE("multi-agent: a station serves one agent, the first there keeps it", "[multi_agent]") {
  const auto dir = ma_scratch("ma_capacity_one");
  experiment::Experiment e(write_experiment(dir, kTwoOnB));
  auto& p = agents_of(e);
  test_phase(p);
  for (int i = 0; i < 4; ++i) p.step();
  // Both in B from the start: a (index 0) took it at the start, b waits, unserved.
  CHECK(state_of(p, 0).energy() == 45);       // 30 + 5 x (4 - 1)
  CHECK(state_of(p, 1).energy() == 25);       // 30 - 5 x 1: no recharge
  CHECK(state_of(p, 1).occupied == 1u << 1);  // it knows B is held
  CHECK(state_of(p, 0).occupied == 0);
  CHECK(p.agents()[0].held_station == 1);
  CHECK(p.agents()[1].held_station == -1);
}

TEST_CASE("multi-agent: when the holder leaves, the waiting agent is served", "[multi_agent]") {
  const auto dir = ma_scratch("ma_capacity_leave");
  experiment::Experiment e(write_experiment(dir, kTwoOnB));
  auto& p = agents_of(e);
  test_phase(p);  // step 1: a served (33), b not (29)
  REQUIRE(state_of(p, 1).energy() == 29);
  set_action(p, 0, grid::kLeft);  // a leaves B to x 12 on step 2
  p.step();
  CHECK(state_of(p, 0).station == -1);
  // b acts after a in the same step: B is free and serves it at once.
  CHECK(state_of(p, 1).energy() == 29 - 1 + 4);
  CHECK(p.agents()[1].held_station == 1);
  set_action(p, 0, grid::kRight);  // a comes back: B is b's now
  p.step();
  CHECK(state_of(p, 0).station == 1);
  CHECK(state_of(p, 0).energy() == 33 - 1 - 1);  // left (-1), came back unserved (-1)
  CHECK(p.agents()[0].held_station == -1);
}

TEST_CASE("multi-agent: capacity 2 and capacity 0 serve both", "[multi_agent]") {
  for (const std::string rule : {"interaction: {capacity: 2}\n", "interaction: {capacity: 0}\n"}) {
    INFO(rule);
    const auto dir = ma_scratch("ma_capacity_two");
    experiment::Experiment e(write_experiment(dir, kTwoOnB, rule));
    auto& p = agents_of(e);
    test_phase(p);
    CHECK(state_of(p, 0).energy() == 33);
    CHECK(state_of(p, 1).energy() == 33);
    CHECK(state_of(p, 1).occupied == 0);
  }
}

TEST_CASE("multi-agent: per-station capacity (B exclusive, the others shared)", "[multi_agent]") {
  const auto dir = ma_scratch("ma_capacity_station");
  // C: x 2..3, y 16..17 (recharge 3).
  const std::string agents = kTwoOnB + std::string(
                                           "  - {name: c, extends: stand.yaml, start: [2, 16]}\n"
                                           "  - {name: d, extends: stand.yaml, start: [3, 16]}\n");
  experiment::Experiment e(
      write_experiment(dir, agents, "interaction: {capacity: 0, stations: {B: 1}}\n"));
  auto& p = agents_of(e);
  test_phase(p);
  CHECK(state_of(p, 0).energy() == 33);
  CHECK(state_of(p, 1).energy() == 29);  // B serves one
  CHECK(state_of(p, 2).energy() == 32);  // C serves any number
  CHECK(state_of(p, 3).energy() == 32);
  CHECK(p.rules().station_capacity == std::vector<std::int64_t>{0, 1, 0, 0});
}

TEST_CASE("multi-agent: a tie goes to the agent that acts first (index order)", "[multi_agent]") {
  const auto dir = ma_scratch("ma_tie");
  // Both one cell left of B (x 12), on two rows; both step Right into B at step 1.
  experiment::Experiment e(
      write_experiment(dir,
                       "  - {name: a, extends: stand.yaml, start: [12, 4]}\n"
                       "  - {name: b, extends: stand.yaml, start: [12, 5]}\n"));
  auto& p = agents_of(e);
  p.skip_training();
  set_action(p, 0, grid::kRight);
  set_action(p, 1, grid::kRight);
  p.step();
  CHECK(state_of(p, 0).energy() == 33);
  CHECK(state_of(p, 1).energy() == 29);
  // Swapped in the file, the other one wins: the rule is the order, not the cell.
  const auto dir2 = ma_scratch("ma_tie_swapped");
  experiment::Experiment e2(
      write_experiment(dir2,
                       "  - {name: b, extends: stand.yaml, start: [12, 5]}\n"
                       "  - {name: a, extends: stand.yaml, start: [12, 4]}\n"));
  auto& p2 = agents_of(e2);
  p2.skip_training();
  set_action(p2, 0, grid::kRight);
  set_action(p2, 1, grid::kRight);
  p2.step();
  CHECK(state_of(p2, 0).energy() == 33);
  CHECK(state_of(p2, 0).y == 5);
  CHECK(state_of(p2, 1).energy() == 29);
}

TEST_CASE("multi-agent: cells are shared, and a shared cell is an encounter", "[multi_agent]") {
  const auto dir = ma_scratch("ma_cells");
  experiment::Experiment e(write_experiment(dir,
                                            "  - {name: a, extends: stand.yaml, start: [8, 8]}\n"
                                            "  - {name: b, extends: stand.yaml, start: [9, 8]}\n"));
  auto& p = agents_of(e);
  p.skip_training();
  set_action(p, 1, grid::kLeft);  // b moves onto a's cell: nothing blocks it
  p.step();
  CHECK(state_of(p, 1).x == 8);
  CHECK(state_of(p, 1).y == 8);
  set_action(p, 1, grid::kStop);
  p.step();
  // b sees a on its cell: the other agent's cell is in its state.
  CHECK(state_of(p, 1).others == 1);
  CHECK(state_of(p, 1).other_x[0] == 8);
  while (p.in_episode()) p.step();
  REQUIRE(p.interactions().size() == 1);
  CHECK(p.interactions().front().encounters == 20);  // every step of the 20
}

TEST_CASE("multi-agent: a dead agent leaves the world and frees its station", "[multi_agent]") {
  const auto dir = ma_scratch("ma_death");
  // a holds B but burns 10 a step (+4 recharge): 30 -> 24 -> 18 -> 12 -> 6 -> 0, dead at
  // step 5, in its turn: b, acting after it in the same step, is served at once.
  experiment::Experiment e(write_experiment(
      dir,
      "  - {name: a, extends: stand.yaml, start: [13, 4], set: [\"world.metabolism=10\"]}\n"
      "  - {name: b, extends: stand.yaml, start: [14, 4]}\n"));
  auto& p = agents_of(e);
  test_phase(p);
  for (int i = 1; i < 5; ++i) p.step();
  CHECK(state_of(p, 0).dead);
  CHECK_FALSE(p.agents()[0].alive);
  CHECK(state_of(p, 1).energy() == 30 - 4 - 1 + 4);  // unserved 4 steps, served on the 5th
  p.step();
  CHECK(state_of(p, 1).energy() == 32);
  CHECK(state_of(p, 1).others == 0);  // the dead are not seen
  while (p.in_episode()) p.step();
  // The episode ran on for b to the step limit; a's row counts its 5 steps.
  REQUIRE(p.agents()[0].test.tests.size() == 1);
  CHECK(p.agents()[0].test.tests[0].steps == 5);
  CHECK(p.agents()[1].test.tests[0].steps == 20);
  const auto& row = p.interactions().front();
  CHECK(row.contested[1] == 4);  // steps 1..4: two in B, one served (a died in step 5)
  CHECK(row.denied[1 * 2 + 1] == 4);
  CHECK(row.held[1 * 2 + 0] == 4);
}

TEST_CASE("multi-agent: an episode ends when every agent is dead", "[multi_agent]") {
  const auto dir = ma_scratch("ma_all_dead");
  experiment::Experiment e(write_experiment(
      dir,
      "  - {name: a, extends: stand.yaml, start: [8, 8], set: [\"world.metabolism=10\"]}\n"
      "  - {name: b, extends: stand.yaml, start: [9, 9], set: [\"world.metabolism=15\"]}\n"));
  auto& p = agents_of(e);
  p.skip_training();
  while (p.phase() == experiment::Phase::Test) p.step();
  CHECK(p.agents()[0].test.tests[0].steps == 3);
  CHECK(p.agents()[1].test.tests[0].steps == 2);
  CHECK(p.interactions().front().encounters == 0);
}
