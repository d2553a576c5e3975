// The arena's needs and resources (world.cpp): metabolism, consumption at the patch's rate
// and never beyond the need's max, depletion and regrowth, death at 0; the resource sensor's
// nearest patch of each kind (field of view, range, occlusion, "none"); the liking of M2.
#include <catch2/catch.hpp>
#include <cmath>

#include "arena_test_world.hpp"
#include "mindgraph/random.hpp"

using namespace mindgraph::arena;
using Catch::Detail::Approx;

TEST_CASE("arena: metabolism, consumption up to max, depletion and regrowth", "[arena]") {
  ArenaConfig c = mindgraph::testing::small_arena();
  c.patches[0].capacity = 0.12;
  c.patches[0].regrowth = 0.01;
  ArenaWorld w(c);
  mindgraph::Rng rng(1);
  w.reset(rng);
  w.place_robot({0.3, 0.5}, 0.0);
  REQUIRE(w.need_levels()[0] == Approx(0.5));
  w.step(kStay);  // off the patch: only the metabolism
  CHECK(w.need_levels()[0] == Approx(0.49));
  CHECK(w.place() == -1);
  CHECK(w.consumed_patch() == -1);
  w.place_robot({0.8, 0.5}, 0.0);
  w.step(kStay);  // on it: -0.01 + 0.05; the patch 0.12 - 0.05, regrown + 0.01
  CHECK(w.need_levels()[0] == Approx(0.53));
  CHECK(w.place() == 0);
  CHECK(w.consumed_patch() == 0);
  CHECK(w.consumed_amount() == Approx(0.05));
  CHECK(w.patch_amounts()[0] == Approx(0.08));
  w.step(kStay);
  w.step(kStay);  // 0.08 -> 0.04 (+0.01) -> 0 (only 0.05 left: all of it, +0.01)
  CHECK(w.patch_amounts()[0] == Approx(0.01));
  CHECK(w.need_levels()[0] == Approx(0.53 + 0.04 + 0.03));
  w.step(kStay);  // what regrew (0.01) is all it gives
  CHECK(w.consumed_amount() == Approx(0.01));
  // Up to max and no more: an endless patch, the need near its max.
  ArenaConfig full = mindgraph::testing::small_arena();
  full.needs[0].initial_lo = full.needs[0].initial_hi = 0.98;
  ArenaWorld f(full);
  f.reset(rng);
  f.place_robot({0.8, 0.5}, 0.0);
  f.step(kStay);
  CHECK(f.need_levels()[0] == Approx(1.0));
  CHECK(f.consumed_amount() == Approx(0.03));
}

TEST_CASE("arena: a need at 0 is death, and ends the episode", "[arena]") {
  ArenaConfig c = mindgraph::testing::small_arena();
  c.needs[0].initial_lo = c.needs[0].initial_hi = 0.035;
  ArenaWorld w(c);
  mindgraph::Rng rng(1);
  w.reset(rng);
  w.place_robot({0.3, 0.5}, 0.0);
  w.step(kStay);
  w.step(kStay);
  w.step(kStay);
  CHECK_FALSE(w.died());
  w.step(kStay);
  CHECK(w.died());
  CHECK(w.terminated());
  CHECK(w.need_levels()[0] == 0.0);
  CHECK(w.steps() == 4);
  CHECK_THROWS_WITH(w.step(4),
                    "arena: action 4 is not 0 (forward), 1 (left), 2 (right) or 3 (stay)");
}

TEST_CASE("arena: the resource sensor sees the nearest patch of each kind, or none", "[arena]") {
  ArenaConfig c = mindgraph::testing::small_arena();
  c.kinds = {"food", "water"};
  Patch far = c.patches[0];
  far.name = "food2";
  far.at = {0.1, 0.5};
  c.patches.push_back(far);
  Patch water = c.patches[0];
  water.name = "water1";
  water.kind = "water";
  water.kind_index = 1;
  water.at = {0.5, 0.9};
  c.patches.push_back(water);
  c.sensor.range = 0.6;
  c.sensor.fov = 360;
  ArenaWorld w(c);
  w.place_robot({0.5, 0.5}, 0.0);  // facing +x
  auto k = w.kind_percepts();
  CHECK(k[0].seen);
  CHECK(k[0].patch == 0);  // (0.8, 0.5), 0.25 to its edge; food2 0.35
  CHECK(k[0].distance == Approx(0.25));
  CHECK(k[0].bearing == Approx(0.0).margin(1e-12));
  CHECK(k[1].seen);
  CHECK(k[1].bearing == Approx(M_PI / 2));  // water to the left
  // The observation: seen, bearing (0.5 + 0.5 * bearing / 180 degrees), closeness.
  const auto& o = w.observation();
  const Eigen::Index at = c.rays.count;
  CHECK(o[at] == 1.0);
  CHECK(o[at + 1] == Approx(0.5));
  CHECK(o[at + 2] == Approx(1.0 - 0.25 / 0.6));
  CHECK(o[at + 4] == Approx(0.75));
  // A field of view of 90 degrees ahead: the water (left) is not seen: "none".
  c.sensor.fov = 90;
  ArenaWorld narrow(c);
  narrow.place_robot({0.5, 0.5}, 0.0);
  CHECK(narrow.kind_percepts()[0].seen);
  CHECK_FALSE(narrow.kind_percepts()[1].seen);
  CHECK(narrow.observation()[at + 3] == 0.0);
  CHECK(narrow.observation()[at + 4] == 0.5);
  CHECK(narrow.observation()[at + 5] == 0.0);
  // Turned around (facing -x): the far food patch is the one in view.
  narrow.place_robot({0.5, 0.5}, M_PI);
  CHECK(narrow.kind_percepts()[0].patch == 1);
  // An obstacle between the robot and the near food hides it; without occlusion it shows.
  c.sensor.fov = 360;
  c.obstacles.push_back(Shape{Shape::Kind::Rect, {0.6, 0.4}, {0.65, 0.6}, 0});
  ArenaWorld hidden(c);
  hidden.place_robot({0.5, 0.5}, 0.0);
  CHECK(hidden.kind_percepts()[0].patch == 1);
  c.sensor.occlusion = false;
  ArenaWorld seen(c);
  seen.place_robot({0.5, 0.5}, 0.0);
  CHECK(seen.kind_percepts()[0].patch == 0);
  // Out of range: none.
  c.sensor.range = 0.1;
  ArenaWorld short_range(c);
  short_range.place_robot({0.5, 0.5}, 0.0);
  CHECK_FALSE(short_range.kind_percepts()[0].seen);
  CHECK_FALSE(short_range.kind_percepts()[1].seen);
}

TEST_CASE("arena: the needs and places the protocol sees", "[arena]") {
  ArenaConfig c = mindgraph::testing::small_arena();
  ArenaWorld w(c);
  REQUIRE(w.needs().size() == 1);
  CHECK(w.needs()[0].name == "energy");
  CHECK(w.needs()[0].homeostasis == 0.7);
  CHECK(w.places() == std::vector<std::string>{"food1"});
  CHECK(w.action_count() == 4);
  CHECK(w.observation_size() == 8 + 3 + 1);
  // 20 fixed test starts, the same for every world of this config (whatever the run's
  // seed), in free space, with levels drawn in `initial`.
  c.obstacles.push_back(Shape{Shape::Kind::Circle, {0.5, 0.5}, {}, 0.3});
  c.needs[0].initial_lo = 0.3;
  c.needs[0].initial_hi = 0.9;
  ArenaWorld a(c), b(c);
  REQUIRE(a.test_start_count() == 20);
  bool differ = false;
  for (std::size_t i = 0; i < 20; ++i) {
    a.reset_to_test_start(i);
    b.reset_to_test_start(i);
    CHECK(a.position().x == b.position().x);
    CHECK(a.heading() == b.heading());
    CHECK(a.need_levels()[0] == b.need_levels()[0]);
    CHECK((a.need_levels()[0] >= 0.3 && a.need_levels()[0] <= 0.9));
    CHECK_FALSE(overlaps(a.position(), c.obstacles[0], c.robot.radius));
    CHECK(a.steps() == 0);
    a.reset_to_test_start(0);
    differ = differ || a.position().x != b.position().x;
  }
  CHECK(differ);
  c.test_starts = 0;
  CHECK(ArenaWorld(c).test_start_count() == 0);
}
