// The feature vector (docs/model.md section 7): sizes, names, and the values of known states
// in the 50- and 46-feature layouts, written out by hand from docs/model.md.
#include <catch2/catch.hpp>
#include <cmath>

#include "mindgraph/codelets/learning/features.hpp"

using namespace mindgraph;
using namespace mindgraph::grid;
using namespace mindgraph::learning;

namespace {

std::vector<double> features_at(const FeatureLayout& l, const GridWorldConfig& cfg, int x, int y,
                                double energy) {
  GridState s;
  place(cfg, s, x, y, {energy});
  return features_of(l, cfg, s);
}

std::vector<double> one_hot(int n, int hot) {
  std::vector<double> v(n, 0.0);
  v[hot] = 1.0;
  return v;
}

std::vector<double> concat(std::vector<double> a, const std::vector<double>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_CASE("learning: feature sizes and names", "[learning]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Slow, WorldKind::Same);
  const FeatureLayout full;
  const FeatureLayout m1{.see = false};
  REQUIRE(full.size(cfg) == 50);
  REQUIRE(m1.size(cfg) == 46);
  const auto names = full.names(cfg);
  REQUIRE(names.size() == 50);
  const std::vector<std::string> head = {"D1",    "MinDist", "Up",   "Down", "Left",
                                         "Right", "SeeA",    "SeeB", "SeeC", "SeeD"};
  REQUIRE(std::vector<std::string>(names.begin(), names.begin() + 10) == head);
  REQUIRE(names[10] == "Y0");
  REQUIRE(names[29] == "Y19");
  REQUIRE(names[30] == "X0");
  REQUIRE(names[49] == "X19");
  REQUIRE(m1.names(cfg)[6] == "Y0");
  REQUIRE(describe(full, cfg) ==
          "D1, MinDist, Up, Down, Left, Right, SeeA, SeeB, SeeC, SeeD, Y0..Y19, X0..X19");
  REQUIRE(describe(m1, cfg) == "D1, MinDist, Up, Down, Left, Right, Y0..Y19, X0..X19");

  GridWorldConfig small = cfg;
  small.width = 7, small.height = 3;
  small.needs.push_back(Need{"water", 10, 0, 5, 1, "regular", 0, 10});
  small.stations.resize(1);
  REQUIRE(full.size(small) == 2 + 1 + 4 + 1 + 3 + 7);
  REQUIRE(full.names(small)[1] == "D2");
  REQUIRE(describe(full, small) == "D1, D2, MinDist, Up, Down, Left, Right, SeeA, Y0..Y2, X0..X6");
  REQUIRE(
      FeatureLayout{
          .drive = false, .min_dist = false, .direction = false, .see = false, .onehot_y = false}
          .size(cfg) == 20);
}

TEST_CASE("learning: the feature vector of a known state, 50 and 46 features", "[learning]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Slow, WorldKind::Same);
  // (9, 4), energy 30.5: D1 0.5; B (centre 13.5, 4.5) is nearest at sqrt(20.5), A is at
  // sqrt(22.5); B lies to the right, in the same row band (y 4..5): only Right. A and B are
  // within 6 cells, C and D are not.
  const std::vector<double> head50 = {0.5, std::sqrt(20.5), 0, 0, 0, 1, 1, 1, 0, 0};
  const std::vector<double> tail = concat(one_hot(20, 4), one_hot(20, 9));
  REQUIRE(features_at(FeatureLayout{}, cfg, 9, 4, 30.5) == concat(head50, tail));
  const std::vector<double> head46 = {0.5, std::sqrt(20.5), 0, 0, 0, 1};
  REQUIRE(features_at(FeatureLayout{.see = false}, cfg, 9, 4, 30.5) == concat(head46, tail));

  // (6, 5), energy 20, absolute drive: |D1| = 10; nearest A at sqrt(8.5), to the lower left.
  const std::vector<double> abs_head = {10, std::sqrt(8.5), 0, 1, 1, 0, 1, 0, 0, 0};
  REQUIRE(features_at(FeatureLayout{.absolute_drive = true}, cfg, 6, 5, 20) ==
          concat(abs_head, concat(one_hot(20, 5), one_hot(20, 6))));
  // Signed, the same state: -10.
  REQUIRE(features_at(FeatureLayout{}, cfg, 6, 5, 20)[0] == -10);

  // Inside D: MinDist 0, no direction, sees D only.
  const std::vector<double> in_d = features_at(FeatureLayout{}, cfg, 16, 15, 50);
  REQUIRE(std::vector<double>(in_d.begin(), in_d.begin() + 10) ==
          std::vector<double>{20, 0, 0, 0, 0, 0, 0, 0, 0, 1});

  // Manhattan changes MinDist only: |9 - 13.5| + |4 - 4.5| = 5.
  GridWorldConfig manhattan = cfg;
  manhattan.distance = GridWorldConfig::Distance::Manhattan;
  REQUIRE(features_at(FeatureLayout{}, manhattan, 9, 4, 30.5)[1] == 5.0);
}
