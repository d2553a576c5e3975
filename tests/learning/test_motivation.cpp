// Drive, the drive reward R1 and liking (docs/model.md sections 5 and 6).
#include <catch2/catch.hpp>

#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/codelets/liking/liking.hpp"
#include "mindgraph/codelets/reward/reward.hpp"

using namespace mindgraph::grid;
using namespace mindgraph::motivation;

TEST_CASE("motivation: the drive is the level minus the homeostasis", "[motivation]") {
  REQUIRE(drive(30, 30) == 0);
  REQUIRE(drive(0, 30) == -30);
  REQUIRE(drive(50, 30) == 20);
  REQUIRE(drive(29.5, 30) == -0.5);
}

TEST_CASE("motivation: R1 is D1 below, 1 in homeostasis, -D1/2 above", "[motivation]") {
  REQUIRE(r1(-1) == -1);
  REQUIRE(r1(-0.5) == -0.5);
  REQUIRE(r1(0) == 1);
  REQUIRE(r1(0.99) == 1);
  REQUIRE(r1(1) == -0.5);
  REQUIRE(r1(20) == -10);
  REQUIRE(r1(-30) == -30);
  REQUIRE(r1(-1e-300) == -1e-300);
}

TEST_CASE("motivation: liking is the pleasure of the occupied station, 0 outside", "[motivation]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Different);
  REQUIRE(liking(cfg, -1) == 0);
  REQUIRE(liking(cfg, 0) == 3);
  REQUIRE(liking(cfg, 1) == 2);
  REQUIRE(liking(cfg, 2) == 4);
  REQUIRE(liking(cfg, 3) == 1);
  // R2 = R1 + L_j, e.g. in C at energy 30: 1 + 4.
  REQUIRE(r1(drive(30, 30)) + liking(cfg, 2) == 5);
}
