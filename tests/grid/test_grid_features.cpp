// The feature vector (docs/model.md section 7): sizes, names, values of known states in the 50- and
// 46-feature layouts, and the `features:` YAML reader.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/grid/features.hpp"

using namespace mindgraph;
using namespace mindgraph::grid;
using Catch::Matchers::Contains;

namespace {

std::vector<double> features_of(const FeatureLayout& l, const GridWorldConfig& cfg, int x, int y,
                                double energy) {
  GridState s;
  place(cfg, s, x, y, {energy});
  std::vector<double> f(l.size(cfg), -99.0);
  fill(l, cfg, s, f.data());
  return f;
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

std::string layout_error(const std::string& text) {
  try {
    parse_feature_layout(YAML::Load(text)["features"], "arch.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("grid: feature sizes and names", "[grid]") {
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

TEST_CASE("grid: the feature vector of a known state, 50 and 46 features", "[grid]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Slow, WorldKind::Same);
  // (9, 4), energy 30.5: D1 0.5; B (centre 13.5, 4.5) is nearest at sqrt(20.5), A is at
  // sqrt(22.5); B lies to the right, in the same row band (y 4..5): only Right. A and B are
  // within 6 cells, C and D are not.
  const std::vector<double> head50 = {0.5, std::sqrt(20.5), 0, 0, 0, 1, 1, 1, 0, 0};
  const std::vector<double> tail = concat(one_hot(20, 4), one_hot(20, 9));
  REQUIRE(features_of(FeatureLayout{}, cfg, 9, 4, 30.5) == concat(head50, tail));
  const std::vector<double> head46 = {0.5, std::sqrt(20.5), 0, 0, 0, 1};
  REQUIRE(features_of(FeatureLayout{.see = false}, cfg, 9, 4, 30.5) == concat(head46, tail));

  // (6, 5), energy 20, absolute drive: |D1| = 10; nearest A at sqrt(8.5), to the lower left.
  const std::vector<double> abs_head = {10, std::sqrt(8.5), 0, 1, 1, 0, 1, 0, 0, 0};
  REQUIRE(features_of(FeatureLayout{.absolute_drive = true}, cfg, 6, 5, 20) ==
          concat(abs_head, concat(one_hot(20, 5), one_hot(20, 6))));
  // Signed, the same state: -10.
  REQUIRE(features_of(FeatureLayout{}, cfg, 6, 5, 20)[0] == -10);

  // Inside D: MinDist 0, no direction, sees D only.
  const std::vector<double> in_d = features_of(FeatureLayout{}, cfg, 16, 15, 50);
  REQUIRE(std::vector<double>(in_d.begin(), in_d.begin() + 10) ==
          std::vector<double>{20, 0, 0, 0, 0, 0, 0, 0, 0, 1});

  // Manhattan changes MinDist only: |9 - 13.5| + |4 - 4.5| = 5.
  GridWorldConfig manhattan = cfg;
  manhattan.distance = GridWorldConfig::Distance::Manhattan;
  REQUIRE(features_of(FeatureLayout{}, manhattan, 9, 4, 30.5)[1] == 5.0);
}

TEST_CASE("grid: features: reads a mapping or an ordered list of groups", "[grid]") {
  auto parse = [](const std::string& text) {
    return parse_feature_layout(YAML::Load(text)["features"], "arch.yaml");
  };
  REQUIRE(parse("other: 1") == FeatureLayout{});
  REQUIRE(parse("features: ~") == FeatureLayout{});
  REQUIRE(parse("features: {see: false}") == FeatureLayout{.see = false});
  REQUIRE(parse("features: {drive: absolute}") == FeatureLayout{.absolute_drive = true});
  REQUIRE(parse("features: {drive: off, onehot_x: false}") ==
          FeatureLayout{.drive = false, .onehot_x = false});
  REQUIRE(parse("features: {drive: true}") == FeatureLayout{});
  // The feature codelet's params, as the architecture files write them.
  REQUIRE(parse("features: {drive_mode: signed, min_dist: true, direction: true, see: false, "
                "onehot_y: true, onehot_x: true}") == FeatureLayout{.see = false});
  REQUIRE(parse("features: {drive_mode: absolute}") == FeatureLayout{.absolute_drive = true});
  REQUIRE(parse("features: [drive, min_dist, direction, onehot_y, onehot_x]") ==
          FeatureLayout{.see = false});
  REQUIRE(parse("features: [absolute_drive, see]") == FeatureLayout{.absolute_drive = true,
                                                                    .min_dist = false,
                                                                    .direction = false,
                                                                    .onehot_y = false,
                                                                    .onehot_x = false});
  const FeatureLayout l{.absolute_drive = true, .see = false};
  REQUIRE(parse_feature_layout(to_yaml(l), "run.json") == l);
  REQUIRE(parse_feature_layout(to_yaml(FeatureLayout{.drive = false}), "x") ==
          FeatureLayout{.drive = false});
}

TEST_CASE("grid: features: errors name the line, the path and the valid values", "[grid]") {
  REQUIRE_THAT(layout_error("features:\n  drive: abslute\n"),
               Contains("arch.yaml:2:10") && Contains("features.drive") &&
                   Contains("did you mean 'absolute'?"));
  REQUIRE_THAT(layout_error("features:\n  see: maybe\n"),
               Contains("arch.yaml:2:8") && Contains("true or false"));
  REQUIRE_THAT(layout_error("features:\n  sea: false\n"), Contains("arch.yaml:2:3") &&
                                                              Contains("unknown key 'sea'") &&
                                                              Contains("did you mean 'see'?"));
  REQUIRE_THAT(layout_error("features: [min_dist, drive]\n"),
               Contains("features[1]") && Contains("out of order"));
  REQUIRE_THAT(layout_error("features: [drive, drive]\n"), Contains("repeated"));
  REQUIRE_THAT(layout_error("features: [drive, onehot_z]\n"),
               Contains("unknown feature group 'onehot_z'") && Contains("onehot_x"));
  REQUIRE_THAT(layout_error("features: 12\n"), Contains("a mapping") && Contains("a list"));
  REQUIRE_THAT(layout_error("features: []\n"), Contains("every feature group is off"));
  REQUIRE_THAT(layout_error("features: {drive: signed, drive_mode: off}\n"),
               Contains("both drive and drive_mode"));
  // Several problems, one error.
  const std::string many = layout_error("features:\n  drive: x\n  see: y\n  zzz: 1\n");
  REQUIRE_THAT(many, Contains(":2:") && Contains(":3:") && Contains(":4:"));
}
