// The arena's geometry and collisions (worlds/arena geometry.hpp, world.cpp): sweeps against
// circles, rounded rectangles and the walls; a robot at any speed never passes through a
// wall or an obstacle (no tunnelling), and stops at the first contact.
#include <catch2/catch.hpp>
#include <cmath>

#include "arena_test_world.hpp"
#include "mindgraph/arena/geometry.hpp"
#include "mindgraph/random.hpp"

using namespace mindgraph::arena;
using Catch::Detail::Approx;

TEST_CASE("arena geometry: sweeps stop at the first contact", "[arena]") {
  // A circle of radius 0.1 at (0.5, 0.5), a disc of radius 0.02 coming from the left.
  CHECK(sweep_circle({0.0, 0.5}, {1.0, 0.0}, {0.5, 0.5}, 0.12) == Approx(0.38));
  CHECK(sweep_circle({0.0, 0.9}, {1.0, 0.0}, {0.5, 0.5}, 0.12) == 1.0);   // passes above
  CHECK(sweep_circle({0.0, 0.5}, {-1.0, 0.0}, {0.5, 0.5}, 0.12) == 1.0);  // moving away
  // Touching: moving in is blocked at once, moving out is free.
  CHECK(sweep_circle({0.38, 0.5}, {0.1, 0.0}, {0.5, 0.5}, 0.12) == Approx(0.0).margin(1e-9));
  CHECK(sweep_circle({0.38, 0.5}, {-0.1, 0.0}, {0.5, 0.5}, 0.12) == 1.0);
  // A rectangle [0.4, 0.6] x [0.4, 0.6] grown by 0.02: a face, and a rounded corner.
  CHECK(sweep_rect({0.0, 0.5}, {1.0, 0.0}, {0.4, 0.4}, {0.6, 0.6}, 0.02) == Approx(0.38));
  const double t = sweep_rect({0.3, 0.3}, {0.1, 0.1}, {0.4, 0.4}, {0.6, 0.6}, 0.02);
  const double corner = (0.1 * std::sqrt(2.0) - 0.02) / (0.1 * std::sqrt(2.0));
  CHECK(t == Approx(corner));
  // The walls of a 1 x 1 arena for a disc of radius 0.02.
  CHECK(sweep_walls({0.5, 0.5}, {1.0, 0.0}, 1.0, 1.0, 0.02) == Approx(0.48));
  CHECK(sweep_walls({0.5, 0.5}, {0.0, -0.1}, 1.0, 1.0, 0.02) == 1.0);
  CHECK(overlaps({0.5, 0.5}, Shape{Shape::Kind::Rect, {0.4, 0.4}, {0.6, 0.6}, 0}, 0.0));
  CHECK_FALSE(overlaps({0.3, 0.5}, Shape{Shape::Kind::Rect, {0.4, 0.4}, {0.6, 0.6}, 0}, 0.05));
  CHECK(overlaps({0.36, 0.5}, Shape{Shape::Kind::Rect, {0.4, 0.4}, {0.6, 0.6}, 0}, 0.05));
}

TEST_CASE("arena: the robot stops at a wall and at an obstacle, facing it", "[arena]") {
  ArenaConfig c = mindgraph::testing::small_arena();
  c.obstacles.push_back(Shape{Shape::Kind::Rect, {0.6, 0.0}, {0.62, 1.0}, 0});  // a thin wall
  c.robot.speed = 1.0;                                                          // 0.1 m a step
  ArenaWorld w(c);
  w.place_robot({0.3, 0.5}, 0.0);  // facing +x, the wall's face 0.28 ahead
  for (int i = 0; i < 10; ++i) w.step(kForward);
  CHECK(w.position().x == Approx(0.6 - 0.02).margin(1e-6));
  CHECK(w.position().x < 0.58);  // not touching: just outside
  CHECK(w.bumped());
  CHECK(w.position().y == Approx(0.5));
  // The same against the arena's left wall.
  w.place_robot({0.3, 0.5}, M_PI);
  for (int i = 0; i < 10; ++i) w.step(kForward);
  CHECK(w.position().x == Approx(0.02).margin(1e-6));
  CHECK(w.position().x > 0.02);
}

TEST_CASE("arena: no tunnelling at any speed, through thin walls and small circles", "[arena]") {
  ArenaConfig c = mindgraph::testing::small_arena();
  c.obstacles.push_back(Shape{Shape::Kind::Rect, {0.495, 0.1}, {0.505, 0.9}, 0});  // 1 cm
  c.obstacles.push_back(Shape{Shape::Kind::Circle, {0.25, 0.25}, {}, 0.01});
  c.obstacles.push_back(Shape{Shape::Kind::Circle, {0.75, 0.75}, {}, 0.01});
  c.robot.speed = 50.0;  // 5 m a step: 500 times the wall's thickness
  c.robot.turn_speed = 0.7;
  c.actuator_noise = 0.3;
  c.needs[0].metabolism = 0;  // never dies
  ArenaWorld w(c);
  mindgraph::Rng rng(7);
  w.reset(rng);
  Vec2 before = w.position();
  int bumps = 0, crossings = 0;
  for (int i = 0; i < 20000; ++i) {
    w.step(static_cast<std::int64_t>(rng.uniform_int(0, 3)));
    bumps += w.bumped() ? 1 : 0;
    const Vec2 p = w.position();
    REQUIRE(p.x >= 0.02);
    REQUIRE(p.x <= 0.98);
    REQUIRE(p.y >= 0.02);
    REQUIRE(p.y <= 0.98);
    for (const Shape& s : c.obstacles) REQUIRE_FALSE(overlaps(p, s, c.robot.radius));
    // The wall's gaps (below 0.1 and above 0.9) are the only way across: a move (a straight
    // segment) that crossed x = 0.5 crossed it clear of the wall grown by the radius.
    if ((p.x < 0.5) != (before.x < 0.5)) {
      const double y = before.y + (0.5 - before.x) * (p.y - before.y) / (p.x - before.x);
      REQUIRE((y < 0.1 - 0.02 + 1e-9 || y > 0.9 + 0.02 - 1e-9));
      ++crossings;
    }
    before = p;
  }
  CHECK(bumps > 1000);   // it did hit things, often
  CHECK(crossings > 0);  // and went through the gaps
}

TEST_CASE("arena: rays read the distance to the nearest wall or obstacle", "[arena]") {
  ArenaConfig c = mindgraph::testing::small_arena();
  c.rays.count = 3;
  c.rays.fov = 180;  // right, ahead, left
  c.rays.range = 0.5;
  c.obstacles.push_back(Shape{Shape::Kind::Circle, {0.7, 0.5}, {}, 0.1});
  ArenaWorld w(c);
  w.place_robot({0.3, 0.5}, 0.0);
  const auto d = w.ray_distances();
  REQUIRE(d.size() == 3);
  CHECK(d[1] == Approx(0.3));  // ahead: the circle's edge at x = 0.6
  CHECK(d[0] == Approx(0.5));  // right (-y): the wall at 0.5, exactly at range
  CHECK(d[2] == Approx(0.5));
  w.place_robot({0.3, 0.8}, 0.0);
  CHECK(w.ray_distances()[2] == Approx(0.2));  // left (+y): the top wall
  CHECK(w.observation()[2] == Approx(1.0 - 0.2 / 0.5));
}
