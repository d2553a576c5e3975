// The grid world's dynamics: membership, moves, the energy update order, death, resets,
// slips and closed stations (docs/model.md section 3).
#include <catch2/catch.hpp>
#include <set>

#include "mindgraph/grid/perception.hpp"
#include "mindgraph/grid/test_starts.hpp"
#include "mindgraph/grid/world.hpp"

using namespace mindgraph;
using namespace mindgraph::grid;

namespace {

GridState at(const GridWorldConfig& cfg, int x, int y, double energy) {
  GridState s;
  place(cfg, s, x, y, {energy});
  return s;
}

}  // namespace

TEST_CASE("grid: the reference worlds hold docs/model.md's stations and values", "[grid]") {
  const GridWorldConfig same = reference_world(Metabolism::Slow, WorldKind::Same);
  const GridWorldConfig diff = reference_world(Metabolism::Fast, WorldKind::Different);
  REQUIRE(same.width == 20);
  REQUIRE(same.height == 20);
  REQUIRE(same.needs.size() == 1);
  REQUIRE(same.needs[0].decay == 0.1);
  REQUIRE(same.needs[0].decay_name == "slow");
  REQUIRE(diff.needs[0].decay == 3.0);
  REQUIRE(reference_world(Metabolism::Regular, WorldKind::Same).needs[0].decay == 1.0);
  REQUIRE(same.needs[0].max == 50);
  REQUIRE(same.needs[0].homeostasis == 30);
  REQUIRE(same.needs[0].initial_min == 0);
  REQUIRE(same.needs[0].initial_max == 50);
  REQUIRE(same.world_name == "same");
  REQUIRE(diff.world_name == "different");
  const int x0[] = {4, 13, 2, 15}, y0[] = {2, 4, 16, 14};
  const double rs[] = {3, 3, 3, 3}, rd[] = {1, 4, 3, 2}, pl[] = {3, 2, 4, 1};
  for (int j = 0; j < 4; ++j) {
    CAPTURE(j);
    REQUIRE(same.stations[j].name == std::string(1, char('A' + j)));
    REQUIRE(same.stations[j].x0 == x0[j]);
    REQUIRE(same.stations[j].y0 == y0[j]);
    REQUIRE(same.stations[j].width == 2);
    REQUIRE(same.stations[j].height == 2);
    REQUIRE(same.stations[j].recharge == rs[j]);
    REQUIRE(diff.stations[j].recharge == rd[j]);
    REQUIRE(same.stations[j].pleasure == pl[j]);
    REQUIRE(diff.stations[j].pleasure == pl[j]);
  }
}

TEST_CASE("grid: station membership at each block's corners and just outside each edge", "[grid]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  for (int j = 0; j < 4; ++j) {
    const Station& s = cfg.stations[j];
    CAPTURE(s.name);
    REQUIRE(station_at(cfg, s.x0, s.y0) == j);
    REQUIRE(station_at(cfg, s.x0 + 1, s.y0) == j);
    REQUIRE(station_at(cfg, s.x0, s.y0 + 1) == j);
    REQUIRE(station_at(cfg, s.x0 + 1, s.y0 + 1) == j);
    REQUIRE(station_at(cfg, s.x0 - 1, s.y0) == -1);      // left edge
    REQUIRE(station_at(cfg, s.x0 + 2, s.y0 + 1) == -1);  // right edge
    REQUIRE(station_at(cfg, s.x0, s.y0 - 1) == -1);      // bottom edge
    REQUIRE(station_at(cfg, s.x0 + 1, s.y0 + 2) == -1);  // top edge
  }
  // docs/model.md's station A (y0 2, x0 4): x 4..5, y 2..3.
  REQUIRE(station_at(cfg, 4, 2) == 0);
  REQUIRE(station_at(cfg, 2, 4) == -1);
}

TEST_CASE("grid: moves follow the action table and clamp at the border", "[grid]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  GridState s = at(cfg, 10, 10, 40);
  apply_action(cfg, s, kUp, nullptr);
  REQUIRE((s.x == 10 && s.y == 11));
  apply_action(cfg, s, kDown, nullptr);
  REQUIRE((s.x == 10 && s.y == 10));
  apply_action(cfg, s, kLeft, nullptr);
  REQUIRE((s.x == 9 && s.y == 10));
  apply_action(cfg, s, kRight, nullptr);
  REQUIRE((s.x == 10 && s.y == 10));
  apply_action(cfg, s, kStop, nullptr);
  REQUIRE((s.x == 10 && s.y == 10));
  REQUIRE(s.step == 5);
  REQUIRE(s.last_action == kStop);

  GridState low = at(cfg, 0, 0, 40);
  apply_action(cfg, low, kLeft, nullptr);
  apply_action(cfg, low, kDown, nullptr);
  REQUIRE((low.x == 0 && low.y == 0));
  REQUIRE(low.energy() == 38);  // a blocked move still costs the step's decay
  GridState high = at(cfg, 19, 19, 40);
  apply_action(cfg, high, kRight, nullptr);
  apply_action(cfg, high, kUp, nullptr);
  REQUIRE((high.x == 19 && high.y == 19));
  REQUIRE_THROWS_AS(apply_action(cfg, high, 5, nullptr), std::invalid_argument);
  REQUIRE_THROWS_AS(apply_action(cfg, high, -1, nullptr), std::invalid_argument);
}

TEST_CASE("grid: energy decays, then recharges, then is capped at the maximum", "[grid]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  // In A (recharge 3) at 49: 49 - 1 + 3 = 51 -> 50. (Recharge-cap-decay would give 49.)
  GridState s = at(cfg, 4, 2, 49);
  apply_action(cfg, s, kStop, nullptr);
  REQUIRE(s.energy() == 50);
  REQUIRE(s.station == 0);
  // Moving into A from outside recharges on that very step: the station now occupied.
  GridState e = at(cfg, 3, 2, 20);
  REQUIRE(e.station == -1);
  apply_action(cfg, e, kRight, nullptr);
  REQUIRE(e.station == 0);
  REQUIRE(e.energy() == 22);
  // Leaving a station gives nothing on that step.
  apply_action(cfg, e, kLeft, nullptr);
  REQUIRE(e.energy() == 21);
  REQUIRE(e.station == -1);
}

TEST_CASE("grid: death is decided after the recharge, at energy <= 0", "[grid]") {
  const GridWorldConfig regular = reference_world(Metabolism::Regular, WorldKind::Same);
  GridState s = at(regular, 10, 10, 1);
  apply_action(regular, s, kStop, nullptr);
  REQUIRE(s.energy() == 0);
  REQUIRE(s.dead);  // exactly 0 is death
  GridState alive = at(regular, 10, 10, 1.5);
  apply_action(regular, alive, kStop, nullptr);
  REQUIRE_FALSE(alive.dead);

  const GridWorldConfig fast = reference_world(Metabolism::Fast, WorldKind::Different);
  GridState in_b = at(fast, 13, 4, 1);  // B gives 4: 1 - 3 = -2 then +4 = 2: alive
  apply_action(fast, in_b, kStop, nullptr);
  REQUIRE(in_b.energy() == 2);
  REQUIRE_FALSE(in_b.dead);
  GridState in_a = at(fast, 4, 2, 1);  // A gives 1: 1 - 3 + 1 = -1: dead, not clamped
  apply_action(fast, in_a, kStop, nullptr);
  REQUIRE(in_a.energy() == -1);
  REQUIRE(in_a.dead);
}

TEST_CASE("grid: a slow agent that never recharges dies at step 300, energy -1.574e-13", "[grid]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Slow, WorldKind::Same);
  GridState s = at(cfg, 10, 10, 30);
  for (int t = 1; t < 300; ++t) {
    apply_action(cfg, s, kStop, nullptr);
    REQUIRE_FALSE(s.dead);
  }
  REQUIRE(s.energy() == 0.0999999999998426);  // 299 in-place subtractions of 0.1
  apply_action(cfg, s, kStop, nullptr);
  REQUIRE(s.dead);
  REQUIRE(s.step == 300);
  REQUIRE(s.energy() == -0x1.627p-43);  // -1.5740186931623157e-13, not 0
  REQUIRE(s.energy() == -1.5740186931623157e-13);
}

TEST_CASE("grid: reset draws levels, then x, then y", "[grid]") {
  GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  cfg.needs.push_back(Need{"water", 10, 0, 5, 0.5, "custom", 2, 8});
  for (const std::uint64_t seed : {1u, 42u, 11u}) {
    Rng rng(seed), replay(seed);
    GridState s;
    s.dead = true, s.step = 99;
    reset(cfg, s, rng);
    REQUIRE(s.energy() == double(replay.uniform_int(0, 50)));
    REQUIRE(s.level[1] == double(replay.uniform_int(2, 8)));
    REQUIRE(s.x == replay.uniform_int(0, 19));
    REQUIRE(s.y == replay.uniform_int(0, 19));
    REQUIRE(rng == replay);
    REQUIRE(s.level[2] == 0);
    REQUIRE(s.need_count == 2);
    REQUIRE(s.step == 0);
    REQUIRE_FALSE(s.dead);
    REQUIRE(s.last_action == -1);
    REQUIRE(s.station == station_at(cfg, s.x, s.y));
  }
  GridWorldConfig too_many = cfg;
  too_many.needs.resize(kMaxNeeds + 1);
  GridState s;
  Rng rng(1);
  REQUIRE_THROWS_AS(reset(too_many, s, rng), std::invalid_argument);
}

TEST_CASE("grid: reset covers the whole grid and the whole initial range", "[grid]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  Rng rng(3);
  std::set<int> levels, xs, ys;
  GridState s;
  for (int i = 0; i < 5000; ++i) {
    reset(cfg, s, rng);
    levels.insert(int(s.energy()));
    xs.insert(s.x);
    ys.insert(s.y);
  }
  REQUIRE(levels.size() == 51);
  REQUIRE(*levels.begin() == 0);
  REQUIRE(*levels.rbegin() == 50);
  REQUIRE(xs.size() == 20);
  REQUIRE(ys.size() == 20);
}

TEST_CASE("grid: place and place_at_homeostasis start an episode without randomness", "[grid]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  GridState s;
  place_at_homeostasis(cfg, s, 4, 3);
  REQUIRE(s.energy() == 30);
  REQUIRE(s.station == 0);
  REQUIRE(s.step == 0);
  place(cfg, s, 7, 7, {12.5});
  REQUIRE(s.energy() == 12.5);
  REQUIRE(s.station == -1);
}

TEST_CASE("grid: slips are deterministic for a seed and pick another action", "[grid]") {
  GridWorldConfig cfg = reference_world(Metabolism::Slow, WorldKind::Same);
  cfg.slip_probability = 0.3;
  auto path = [&](std::uint64_t seed) {
    Rng rng(seed);
    GridState s = at(cfg, 10, 10, 50);
    std::vector<int> trace;
    for (int t = 0; t < 200; ++t) {
      apply_action(cfg, s, t % 2 ? kUp : kRight, &rng);
      trace.push_back(s.x * 100 + s.y);
      trace.push_back(s.last_action);
    }
    return trace;
  };
  REQUIRE(path(5) == path(5));
  REQUIRE(path(5) != path(6));

  // The draw: one uniform(); below p, one uniform_int(0, 3) indexes the other actions.
  Rng rng(9), replay(9);
  GridState s = at(cfg, 10, 10, 50);
  int slips = 0;
  for (int t = 0; t < 500; ++t) {
    const int chosen = t % kActionCount;
    apply_action(cfg, s, chosen, &rng);
    int expected = chosen;
    if (replay.uniform() < 0.3) {
      const int r = int(replay.uniform_int(0, 3));
      expected = r < chosen ? r : r + 1;
      REQUIRE(expected != chosen);
      ++slips;
    }
    REQUIRE(s.last_action == expected);
  }
  REQUIRE(rng == replay);
  REQUIRE(slips > 100);
  REQUIRE(slips < 200);

  cfg.slip_probability = 1.0;
  for (int t = 0; t < 50; ++t) {
    apply_action(cfg, s, kStop, &rng);
    REQUIRE(s.last_action != kStop);
  }
  // No slip probability: the stream is not touched.
  cfg.slip_probability = 0;
  const Rng before = rng;
  apply_action(cfg, s, kUp, &rng);
  REQUIRE(rng == before);
  REQUIRE(s.last_action == kUp);
}

TEST_CASE("grid: a closed station gives no recharge in its window", "[grid]") {
  GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  cfg.stations[0].closed = {ClosedWindow{2, 4, 0}};
  GridState s = at(cfg, 4, 2, 20);
  const double expected[] = {22, 24, 23, 22, 24, 26};  // steps 2 and 3 only decay
  for (double e : expected) {
    apply_action(cfg, s, kStop, nullptr);
    REQUIRE(s.energy() == e);
  }
  // The other stations are not affected.
  GridState b = at(cfg, 13, 4, 20);
  for (int t = 0; t < 4; ++t) apply_action(cfg, b, kStop, nullptr);
  REQUIRE(b.energy() == 28);
}

TEST_CASE("grid: closed windows repeat with their period", "[grid]") {
  Station s;
  s.closed = {ClosedWindow{10, 13, 5}};  // closed 10..12, 15..17, 20..22, ...
  std::vector<int> closed;
  for (int step = 0; step < 25; ++step) {
    if (!is_open(s, step)) closed.push_back(step);
  }
  REQUIRE(closed == std::vector<int>{10, 11, 12, 15, 16, 17, 20, 21, 22});
  s.closed = {ClosedWindow{0, 3, 0}, ClosedWindow{7, 8, 0}};
  REQUIRE_FALSE(is_open(s, 0));
  REQUIRE_FALSE(is_open(s, 2));
  REQUIRE(is_open(s, 3));
  REQUIRE_FALSE(is_open(s, 7));
  REQUIRE(is_open(s, 8));
}

TEST_CASE("grid: a second need is recharged only by its own stations", "[grid]") {
  GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  cfg.needs.push_back(Need{"water", 10, 0, 5, 0.5, "custom", 0, 10});
  cfg.stations[1].need = 1;  // B serves water
  GridState s;
  place(cfg, s, 13, 4, {20, 3});
  apply_action(cfg, s, kStop, nullptr);
  REQUIRE(s.level[0] == 19);
  REQUIRE(s.level[1] == 5.5);  // 3 - 0.5 + 3
  place(cfg, s, 10, 10, {20, 0.5});
  apply_action(cfg, s, kStop, nullptr);
  REQUIRE(s.dead);  // water reached 0
}

TEST_CASE("grid: the 50 test starts are docs/model.md's, in order", "[grid]") {
  REQUIRE(kTestStarts.size() == 50);
  REQUIRE(kTestStarts[0] == std::pair{0, 0});
  REQUIRE(kTestStarts[3] == std::pair{19, 0});
  REQUIRE(kTestStarts[13] == std::pair{18, 4});
  REQUIRE(kTestStarts[29] == std::pair{10, 10});
  REQUIRE(kTestStarts[45] == std::pair{0, 19});
  REQUIRE(kTestStarts[49] == std::pair{19, 19});
  std::set<std::pair<int, int>> distinct(kTestStarts.begin(), kTestStarts.end());
  REQUIRE(distinct.size() == 50);
  for (auto [x, y] : kTestStarts) {
    REQUIRE((x >= 0 && x < 20 && y >= 0 && y < 20));
  }
}
