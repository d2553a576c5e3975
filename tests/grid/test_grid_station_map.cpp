// grid::StationMap: the per-cell table behind the station percepts' "inside" gives
// station_at() on every cell, off the world too, in overlapping, odd-sized and huge worlds.
#include <catch2/catch.hpp>

#include "mindgraph/grid/perception.hpp"
#include "mindgraph/grid/world.hpp"

using namespace mindgraph;
using namespace mindgraph::grid;

namespace {

// Every cell of the world and a ring of cells just off it.
void require_same_as_station_at(const GridWorldConfig& cfg) {
  const StationMap map(cfg);
  for (int x = -2; x < cfg.width + 2; ++x) {
    for (int y = -2; y < cfg.height + 2; ++y) {
      CAPTURE(x, y);
      REQUIRE(map.at(x, y) == station_at(cfg, x, y));
    }
  }
}

}  // namespace

TEST_CASE("grid: StationMap equals station_at on the reference worlds", "[grid]") {
  for (const WorldKind kind : {WorldKind::Same, WorldKind::Different}) {
    const GridWorldConfig cfg = reference_world(Metabolism::Regular, kind);
    REQUIRE(StationMap(cfg).tabled());
    require_same_as_station_at(cfg);
    // Spot checks that do not lean on station_at: station A's block and a free cell.
    const StationMap map(cfg);
    REQUIRE(map.at(4, 2) == 0);
    REQUIRE(map.at(5, 3) == 0);
    REQUIRE(map.at(6, 2) == -1);
    REQUIRE(map.at(0, 0) == -1);
  }
}

TEST_CASE("grid: StationMap keeps the first station where blocks overlap, any block size",
          "[grid]") {
  GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  cfg.width = 7;
  cfg.height = 5;
  cfg.stations.resize(3);
  const auto put = [&](std::size_t j, int x0, int y0, int width, int height) {
    cfg.stations[j].x0 = x0;
    cfg.stations[j].y0 = y0;
    cfg.stations[j].width = width;
    cfg.stations[j].height = height;
  };
  put(0, 1, 1, 3, 3);
  put(1, 3, 2, 1, 1);  // inside station 0's block: station 0 wins
  put(2, 6, 4, 1, 1);  // the far corner cell
  require_same_as_station_at(cfg);
  const StationMap map(cfg);
  REQUIRE(map.at(3, 2) == 0);
  REQUIRE(map.at(6, 4) == 2);
  REQUIRE(map.at(-1, 4) == -1);
  REQUIRE(map.at(7, 4) == -1);
}

TEST_CASE("grid: StationMap of a world too large to table computes station_at", "[grid]") {
  GridWorldConfig big = reference_world(Metabolism::Regular, WorldKind::Same);
  big.width = 5000;
  big.height = 1000;  // 5 M cells, over kMaxCells
  const StationMap map(big);
  REQUIRE_FALSE(map.tabled());
  REQUIRE(map.at(4, 2) == 0);
  REQUIRE(map.at(4999, 999) == -1);
  REQUIRE(map.at(15, 14) == station_at(big, 15, 14));
}
