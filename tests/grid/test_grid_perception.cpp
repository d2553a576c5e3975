// Perception: distances (both measures, the "counts as 0" rule), the nearest station and its
// tie rule, direction bits and See bits (docs/model.md section 4).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "mindgraph/codelets/learning/features.hpp"
#include "mindgraph/codelets/learning/linear_q.hpp"
#include "mindgraph/grid/perception.hpp"

using namespace mindgraph::grid;
namespace learning = mindgraph::learning;
using Distance = GridWorldConfig::Distance;

namespace {

GridWorldConfig world(Distance d) {
  GridWorldConfig cfg = reference_world(Metabolism::Regular, WorldKind::Same);
  cfg.distance = d;
  return cfg;
}

Station block(int x0, int y0, int w, int h) { return Station{"S", x0, y0, w, h, 0, 0, 0, {}}; }

}  // namespace

TEST_CASE("grid: Euclidean distance to the centre (x0 + 0.5, y0 + 0.5)", "[grid]") {
  const GridWorldConfig cfg = world(Distance::Euclidean);
  const Station& a = cfg.stations[0];  // x 4..5, y 2..3, centre (4.5, 2.5)
  // Inside: sqrt(0.5) = 0.707 < 1 counts as 0.
  REQUIRE(distance_to(cfg, a, 4, 2) == 0.0);
  REQUIRE(distance_to(cfg, a, 5, 3) == 0.0);
  REQUIRE(distance_to(cfg, a, 3, 2) == std::sqrt(2.5));  // (-1.5, -0.5)
  REQUIRE(distance_to(cfg, a, 6, 3) == std::sqrt(2.5));
  REQUIRE(distance_to(cfg, a, 4, 0) == std::sqrt(6.5));  // (-0.5, -2.5)
  REQUIRE(distance_to(cfg, a, 0, 0) == std::sqrt(26.5));
  REQUIRE(distance_to(cfg, cfg.stations[3], 19, 19) == std::sqrt(3.5 * 3.5 + 4.5 * 4.5));
}

TEST_CASE("grid: Manhattan distance to the centre, at most 1 counts as 0", "[grid]") {
  const GridWorldConfig cfg = world(Distance::Manhattan);
  const Station& a = cfg.stations[0];
  REQUIRE(distance_to(cfg, a, 4, 2) == 0.0);  // exactly 1: at the station
  REQUIRE(distance_to(cfg, a, 5, 2) == 0.0);
  REQUIRE(distance_to(cfg, a, 3, 2) == 2.0);
  REQUIRE(distance_to(cfg, a, 3, 3) == 2.0);
  REQUIRE(distance_to(cfg, a, 6, 4) == 3.0);
  REQUIRE(distance_to(cfg, a, 0, 0) == 7.0);
}

TEST_CASE("grid: the counts-as-0 thresholds on a 1 x 1 station, and big blocks", "[grid]") {
  // A 1 x 1 station's neighbours are exactly 1 from its centre: Euclidean keeps 1 (not
  // below 1), Manhattan gives 0 (at most 1).
  GridWorldConfig e = world(Distance::Euclidean), m = world(Distance::Manhattan);
  const Station one = block(5, 5, 1, 1);
  REQUIRE(distance_to(e, one, 5, 5) == 0.0);
  REQUIRE(distance_to(e, one, 6, 5) == 1.0);
  REQUIRE(distance_to(m, one, 6, 5) == 0.0);
  REQUIRE(distance_to(e, one, 6, 6) == std::sqrt(2.0));
  REQUIRE(distance_to(m, one, 6, 6) == 2.0);
  // A 3 x 3 block's centre is its middle cell; its corners are inside, so 0.
  const Station big = block(5, 5, 3, 3);
  REQUIRE(distance_to(e, big, 5, 5) == 0.0);
  REQUIRE(distance_to(m, big, 7, 7) == 0.0);
  REQUIRE(distance_to(e, big, 4, 6) == 2.0);
  REQUIRE(distance_to(m, big, 4, 4) == 4.0);
}

TEST_CASE("grid: the nearest station, ties to the first in station order", "[grid]") {
  for (const Distance d : {Distance::Euclidean, Distance::Manhattan}) {
    GridWorldConfig cfg = world(d);
    // (8, 8) is equally far from A (4.5, 2.5) and B (13.5, 4.5): 3.5 and 5.5 apart.
    const double da = distance_to(cfg, cfg.stations[0], 8, 8);
    REQUIRE(da == distance_to(cfg, cfg.stations[1], 8, 8));
    NearestStation n = nearest_station(cfg, 8, 8);
    REQUIRE(n.index == 0);
    REQUIRE(n.distance == da);
    std::swap(cfg.stations[0], cfg.stations[1]);
    REQUIRE(nearest_station(cfg, 8, 8).index == 0);  // now B, still the first
    REQUIRE(nearest_station(cfg, 9, 8).index == 0);  // B strictly nearer
  }
  const GridWorldConfig cfg = world(Distance::Euclidean);
  REQUIRE(nearest_station(cfg, 9, 4).index == 1);  // B sqrt(20.5) < A sqrt(22.5)
  REQUIRE(nearest_station(cfg, 9, 4).distance == std::sqrt(20.5));
  REQUIRE(nearest_station(cfg, 16, 15).index == 3);
  REQUIRE(nearest_station(cfg, 16, 15).distance == 0.0);
  GridWorldConfig empty = cfg;
  empty.stations.clear();
  REQUIRE(nearest_station(empty, 1, 1).index == -1);
  REQUIRE(std::isinf(nearest_station(empty, 1, 1).distance));
}

TEST_CASE("grid: direction bits inside and around a station", "[grid]") {
  const GridWorldConfig cfg = world(Distance::Euclidean);
  const Station& a = cfg.stations[0];  // x 4..5, y 2..3
  using B = DirectionBits;
  for (int x : {4, 5}) {
    for (int y : {2, 3}) REQUIRE(direction_to(a, x, y) == B{});
  }
  // {up, down, left, right}, named after the move toward the station.
  REQUIRE(direction_to(a, 3, 2) == B{false, false, false, true});
  REQUIRE(direction_to(a, 6, 3) == B{false, false, true, false});
  REQUIRE(direction_to(a, 4, 1) == B{true, false, false, false});
  REQUIRE(direction_to(a, 5, 4) == B{false, true, false, false});
  REQUIRE(direction_to(a, 0, 0) == B{true, false, false, true});
  REQUIRE(direction_to(a, 19, 19) == B{false, true, true, false});
  REQUIRE(direction_to(a, 3, 19) == B{false, true, false, true});
  REQUIRE(direction_to(a, 8, 0) == B{true, false, true, false});
}

TEST_CASE("grid: See bits at the field-of-view boundary", "[grid]") {
  GridWorldConfig cfg = world(Distance::Euclidean);
  REQUIRE(sees(cfg, 6.0));
  REQUIRE_FALSE(sees(cfg, std::nextafter(6.0, 7.0)));
  REQUIRE(sees(cfg, 0.0));
  // Euclidean: a 1 x 1 station at (10, 10): (16, 10) is exactly 6 away, (16, 11) sqrt(37).
  const Station one = block(10, 10, 1, 1);
  REQUIRE(sees(cfg, distance_to(cfg, one, 16, 10)));
  REQUIRE_FALSE(sees(cfg, distance_to(cfg, one, 16, 11)));
  REQUIRE(sees(cfg, distance_to(cfg, one, 10, 4)));
  // Manhattan, station A (4.5, 2.5): (10, 2) is 5.5 + 0.5 = 6 away, (11, 2) is 7.
  cfg.distance = Distance::Manhattan;
  REQUIRE(distance_to(cfg, cfg.stations[0], 10, 2) == 6.0);
  REQUIRE(sees(cfg, distance_to(cfg, cfg.stations[0], 10, 2)));
  REQUIRE_FALSE(sees(cfg, distance_to(cfg, cfg.stations[0], 11, 2)));
  cfg.field_of_view = 7;
  REQUIRE(sees(cfg, distance_to(cfg, cfg.stations[0], 11, 2)));
}

TEST_CASE("grid: the distance table and the features filled from it give distance_to's bits",
          "[grid]") {
  for (const WorldKind kind : {WorldKind::Same, WorldKind::Different}) {
    for (const Distance d : {Distance::Euclidean, Distance::Manhattan}) {
      GridWorldConfig cfg = reference_world(Metabolism::Regular, kind);
      cfg.distance = d;
      const DistanceTable table(cfg);
      REQUIRE(table.tabled());
      REQUIRE(table.stations() == static_cast<int>(cfg.stations.size()));
      const learning::FeatureLayout layout;
      std::vector<double> plain(static_cast<std::size_t>(layout.size(cfg)));
      std::vector<double> looked_up(plain.size());
      for (int x = 0; x < cfg.width; ++x) {
        for (int y = 0; y < cfg.height; ++y) {
          double at[16];
          table.at(x, y, at);
          for (int j = 0; j < table.stations(); ++j)
            REQUIRE(at[j] == distance_to(cfg, cfg.stations[j], x, y));
          const NearestStation a = nearest_station(cfg, x, y);
          const NearestStation b = nearest_of(at, table.stations());
          REQUIRE(a.index == b.index);
          REQUIRE(a.distance == b.distance);
          GridState s;
          place(cfg, s, x, y, {17.25});
          plain = learning::features_of(layout, cfg, s);
          std::vector<int> nonzero(plain.size());
          learning::HotCells hot;
          const int count = learning::fill(layout, cfg, StationMap(cfg), table, s, looked_up.data(),
                                           nonzero.data(), hot);
          REQUIRE(std::memcmp(plain.data(), looked_up.data(), plain.size() * sizeof(double)) == 0);
          // The support written beside the values: the non-zero entries, ascending.
          learning::Support scanned(static_cast<Eigen::Index>(plain.size()));
          scanned.scan(plain.data(), static_cast<Eigen::Index>(plain.size()));
          REQUIRE(count == scanned.count());
          REQUIRE(std::equal(scanned.begin(), scanned.end(), nonzero.begin()));
        }
      }
    }
  }
  // A world too big to table computes each distance instead, with the same values.
  GridWorldConfig big = reference_world(Metabolism::Regular, WorldKind::Same);
  big.width = 1000;
  big.height = 400;
  const DistanceTable computed(big);
  REQUIRE_FALSE(computed.tabled());
  double at[16];
  computed.at(999, 399, at);
  for (int j = 0; j < computed.stations(); ++j)
    REQUIRE(at[j] == distance_to(big, big.stations[j], 999, 399));
}
