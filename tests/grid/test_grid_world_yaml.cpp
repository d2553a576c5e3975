// The `world:` mapping: the shorthands of the experiment files, custom stations, and every
// invalid world rejected with a message naming the line, column and YAML path.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/grid/world_yaml.hpp"

using namespace mindgraph;
using namespace mindgraph::grid;
using Catch::Matchers::Contains;

namespace {

GridWorldConfig parse(const std::string& text) {
  return parse_grid_world(YAML::Load(text)["world"], "exp.yaml");
}

std::vector<Diagnostic> errors(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

// The one diagnostic of `text`, checked to name the file, the line and the YAML path.
std::string error(const std::string& text, int line, const std::string& path) {
  const auto ds = errors(text);
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].where.file == "exp.yaml");
  CHECK(ds[0].where.line == line);
  CHECK(ds[0].where.column > 0);
  CHECK(ds[0].where.yaml_path == path);
  return ds[0].str();
}

}  // namespace

TEST_CASE("grid: world: no world is the reference world", "[grid]") {
  REQUIRE(parse("other: 1") == reference_world(Metabolism::Regular, WorldKind::Same));
  REQUIRE(parse("world: ~") == reference_world(Metabolism::Regular, WorldKind::Same));
  REQUIRE(parse("world: {}") == reference_world(Metabolism::Regular, WorldKind::Same));
}

TEST_CASE("grid: world: the experiment files' shorthands give the reference worlds", "[grid]") {
  REQUIRE(parse("world: {metabolism: slow, recharge: [1, 4, 3, 2], pleasure: [3, 2, 4, 1]}") ==
          reference_world(Metabolism::Slow, WorldKind::Different));
  REQUIRE(parse("world: {metabolism: fast}") == reference_world(Metabolism::Fast, WorldKind::Same));
  REQUIRE(parse("world: {preset: different, metabolism: regular}") ==
          reference_world(Metabolism::Regular, WorldKind::Different));
  const GridWorldConfig custom = parse("world: {recharge: [1, 1, 1, 1]}");
  REQUIRE(custom.world_name == "custom");
  REQUIRE(parse("world: {recharge: [1, 1, 1, 1], name: mine}").world_name == "mine");
  const GridWorldConfig numeric = parse("world: {metabolism: 0.1}");
  REQUIRE(numeric.needs[0].decay == 0.1);
  REQUIRE(numeric.needs[0].decay_name == "slow");
  REQUIRE(parse("world: {metabolism: 0.5}").needs[0].decay_name == "custom");
}

TEST_CASE("grid: world: the architectures' world sections", "[grid]") {
  // As m1.yaml writes it, then overridden by an experiment file.
  REQUIRE(parse("world: {type: grid, preset: same, metabolism: regular, distance: euclidean, "
                "field_of_view: 6}") == reference_world(Metabolism::Regular, WorldKind::Same));
  REQUIRE(parse("world: {type: grid, preset: different, metabolism: slow}") ==
          reference_world(Metabolism::Slow, WorldKind::Different));
  // A station list replaces the preset (a file that extends m1.yaml keeps its preset key).
  const GridWorldConfig own = parse("world: {preset: same, stations: [{corner: [1, 1]}]}");
  REQUIRE(own.stations.size() == 1);
  REQUIRE(own.world_name == "custom");
}

TEST_CASE("grid: world: every key of a custom world", "[grid]") {
  const GridWorldConfig cfg = parse(R"(
world:
  name: two drives
  size: [12, 8]
  field_of_view: 4.5
  distance: manhattan
  slip_probability: 0.1
  energy: {max: 40, homeostasis: 20, initial: [10, 30]}
  needs:
    - {name: energy, decay: 2}
    - {name: water, max: 10, min: 0, homeostasis: 5, decay: slow}
  metabolism: 0.5
  stations:
    - {name: Food, corner: [1, 2], recharge: 3, pleasure: -1}
    - name: Well
      corner: [9, 5]
      size: [3, 1]
      recharge: 2
      need: water
      closed: [{from: 10, to: 20, period: 100}, {from: 5, to: 6}]
)");
  REQUIRE(cfg.world_name == "two drives");
  REQUIRE(cfg.width == 12);
  REQUIRE(cfg.height == 8);
  REQUIRE(cfg.field_of_view == 4.5);
  REQUIRE(cfg.distance == GridWorldConfig::Distance::Manhattan);
  REQUIRE(cfg.slip_probability == 0.1);
  REQUIRE(cfg.needs.size() == 2);
  REQUIRE(cfg.needs[0] == Need{"energy", 40, 0, 20, 0.5, "custom", 10, 30});
  REQUIRE(cfg.needs[1] == Need{"water", 10, 0, 5, 0.1, "slow", 0, 10});
  REQUIRE(cfg.stations.size() == 2);
  REQUIRE(cfg.stations[0] == Station{"Food", 1, 2, 2, 2, 3, -1, 0, {}});
  REQUIRE(cfg.stations[1] ==
          Station{"Well", 9, 5, 3, 1, 2, 0, 1, {ClosedWindow{10, 20, 100}, ClosedWindow{5, 6, 0}}});
  REQUIRE(parse("world: {width: 30, height: 25, preset: same}").width == 30);
  REQUIRE(
      parse("world: {stations: [{corner: [0, 0]}, {corner: [5, 5], need: 0}]}").stations[1].name ==
      "B");
}

TEST_CASE("grid: world: reading leaves the YAML tree as it was", "[grid]") {
  const std::string text = R"(world:
  size: [20, 20]
  stations:
    - {name: A, corner: [4, 2], recharge: 1}
    - {name: A, corner: [4, 3]}
    - {name: C, corner: [10, 10]}
)";
  const YAML::Node root = YAML::Load(text);
  const std::string before = YAML::Dump(root);
  REQUIRE_THROWS_AS(parse_grid_world(root["world"], "exp.yaml"), InputError);
  REQUIRE(YAML::Dump(root) == before);
}

TEST_CASE("grid: world: the resolved form reads back to the same world", "[grid]") {
  for (const GridWorldConfig& cfg :
       {reference_world(Metabolism::Slow, WorldKind::Different),
        reference_world(Metabolism::Fast, WorldKind::Same),
        parse("world: {metabolism: 0.7, distance: manhattan, slip_probability: 0.25, "
              "needs: [{name: e}, {name: w, decay: 0.3, max: 9, homeostasis: 4, initial: [1, 2]}], "
              "stations: [{name: X, corner: [3, 3], need: w, recharge: 0.1, "
              "closed: [{from: 1, to: 2, period: 7}]}]}")}) {
    const YAML::Node resolved = YAML::Load(YAML::Dump(to_yaml(cfg)));
    REQUIRE(parse_grid_world(resolved, "run.json") == cfg);
  }
  const std::string text = YAML::Dump(to_yaml(reference_world(Metabolism::Slow, WorldKind::Same)));
  REQUIRE_THAT(
      text, Contains("decay: slow") && Contains("corner: [4, 2]") && Contains("field_of_view: 6"));
}

TEST_CASE("grid: world: a station outside the grid", "[grid]") {
  const std::string msg = error(R"(world:
  stations:
    - {name: A, corner: [0, 0]}
    - {name: B, corner: [5, 5]}
    - {name: C, corner: [19, 2]}
)",
                                5, "world.stations[2].corner");
  REQUIRE_THAT(msg, Contains("exp.yaml:5:") && Contains("station 'C' at corner [19, 2]") &&
                        Contains("covers x 19..20, y 2..3") &&
                        Contains("outside the 20 x 20 grid") && Contains("x 0..19, y 0..19"));
  error("world: {stations: [{corner: [-1, 3]}]}", 1, "world.stations[0].corner");
  // The reference stations in a grid too small for them.
  const auto small = errors("world:\n  size: [10, 10]\n  preset: same\n");
  REQUIRE(small.size() == 3);  // B, C and D; A (x 4..5, y 2..3) fits
  for (const auto& d : small) {
    REQUIRE(d.where.line == 3);
    REQUIRE(d.where.yaml_path == "world.preset");
  }
  REQUIRE_THAT(small[0].str(), Contains("station 'B'") && Contains("10 x 10"));
}

TEST_CASE("grid: world: overlapping stations and duplicate names", "[grid]") {
  const std::string msg = error(R"(world:
  stations:
    - {name: A, corner: [4, 2]}
    - {name: B, corner: [5, 3]}
)",
                                4, "world.stations[1].corner");
  REQUIRE_THAT(msg, Contains("station 'B' (x 5..6, y 3..4) overlaps station 'A' (x 4..5, y 2..3"));
  const std::string dup = error(R"(world:
  stations:
    - {name: A, corner: [4, 2]}
    - {name: A, corner: [10, 10]}
)",
                                4, "world.stations[1].name");
  REQUIRE_THAT(dup, Contains("duplicate station name 'A'"));
}

TEST_CASE("grid: world: negative and zero sizes", "[grid]") {
  // Each bad side at its own item, with the range the manifest declares.
  REQUIRE_THAT(error("world:\n  size: [0, 20]\n", 2, "world.size[0]"),
               Contains("found 0") && Contains("an integer in [1, 4096]"));
  REQUIRE_THAT(error("world:\n  size: [20, 5000]\n", 2, "world.size[1]"),
               Contains("found 5000") && Contains("an integer in [1, 4096]"));
  REQUIRE_THAT(error("world:\n  width: -3\n", 2, "world.width"),
               Contains("found -3") && Contains("an integer in [1, 4096]"));
  REQUIRE_THAT(error("world:\n  stations:\n    - {corner: [1, 1], size: [2, 0]}\n", 3,
                     "world.stations[0].size[1]"),
               Contains("found 0") && Contains("an integer >= 1"));
  REQUIRE_THAT(error("world:\n  size: [20]\n", 2, "world.size"), Contains("1 items"));
  REQUIRE_THAT(error("world:\n  size: [20, 20]\n  width: 10\n", 2, "world.size"),
               Contains("both size and width/height"));
}

TEST_CASE("grid: world: recharge and pleasure lists need one value per station", "[grid]") {
  REQUIRE_THAT(error("world:\n  recharge: [1, 4, 3]\n", 2, "world.recharge"),
               Contains("found 3 values") && Contains("4 numbers, one per station (A, B, C, D)"));
  REQUIRE_THAT(error("world:\n  pleasure: [3, 2, 4, 1, 0]\n", 2, "world.pleasure"),
               Contains("found 5 values"));
  REQUIRE_THAT(error("world:\n  pleasure: 3\n", 2, "world.pleasure"), Contains("found '3'"));
  REQUIRE_THAT(error("world:\n  recharge: [1, -4, 3, 2]\n", 2, "world.recharge[1]"),
               Contains(">= 0"));
}

TEST_CASE("grid: world: NaN, infinities and wrong types", "[grid]") {
  REQUIRE_THAT(error("world:\n  field_of_view: .nan\n", 2, "world.field_of_view"),
               Contains("found '.nan'") && Contains("finite"));
  REQUIRE_THAT(error("world:\n  pleasure: [1, .inf, 2, 3]\n", 2, "world.pleasure[1]"),
               Contains("'.inf'"));
  REQUIRE_THAT(error("world:\n  field_of_view: far\n", 2, "world.field_of_view"),
               Contains("found 'far'"));
  REQUIRE_THAT(
      error("world:\n  stations:\n    - {corner: [1.5, 2]}\n", 3, "world.stations[0].corner[0]"),
      Contains("found '1.5'") && Contains("an integer"));
  REQUIRE_THAT(error("world:\n  stations: {corner: [1, 2]}\n", 2, "world.stations"),
               Contains("a mapping") && Contains("a list of stations"));
  REQUIRE_THAT(error("world:\n  name: [a, b]\n", 2, "world.name"), Contains("a string"));
  REQUIRE_THAT(error("world: 5\n", 1, "world"), Contains("a mapping"));
  REQUIRE_THAT(error("world:\n  stations:\n    - {name: A}\n", 3, "world.stations[0]"),
               Contains("has no corner") && Contains("x first"));
}

TEST_CASE("grid: world: metabolism is a known name or a positive number", "[grid]") {
  REQUIRE_THAT(error("world:\n  metabolism: slo\n", 2, "world.metabolism"),
               Contains("found 'slo'") && Contains("did you mean 'slow'?") &&
                   Contains("slow (0.1), regular (1), fast (3) or a positive number"));
  REQUIRE_THAT(
      error("world:\n  metabolism: -1\n", 2, "world.metabolism"),
      Contains("found -1") && Contains("slow (0.1), regular (1), fast (3) or a positive number"));
  error("world:\n  metabolism: 0\n", 2, "world.metabolism");
  error("world:\n  metabolism: .inf\n", 2, "world.metabolism");
}

TEST_CASE("grid: world: slip probability, distance, field of view", "[grid]") {
  REQUIRE_THAT(error("world:\n  slip_probability: 1.5\n", 2, "world.slip_probability"),
               Contains("found 1.5") && Contains("[0, 1]"));
  error("world:\n  slip_probability: -0.1\n", 2, "world.slip_probability");
  REQUIRE(parse("world: {slip_probability: 1}").slip_probability == 1);
  REQUIRE_THAT(error("world:\n  distance: manhatan\n", 2, "world.distance"),
               Contains("did you mean 'manhattan'?"));
  error("world:\n  field_of_view: -1\n", 2, "world.field_of_view");
}

TEST_CASE("grid: world: needs and the stations that serve them", "[grid]") {
  REQUIRE_THAT(error("world:\n  stations:\n    - {corner: [1, 1], need: watr}\n", 3,
                     "world.stations[0].need"),
               Contains("unknown need 'watr'") && Contains("energy (index 0..0)"));
  REQUIRE_THAT(error("world:\n  needs: [{name: energy}, {name: water}]\n  stations:\n"
                     "    - {corner: [1, 1], need: watr}\n",
                     4, "world.stations[0].need"),
               Contains("did you mean 'water'?"));
  error("world:\n  stations:\n    - {corner: [1, 1], need: 1}\n", 3, "world.stations[0].need");
  REQUIRE_THAT(error("world:\n  needs: [{name: a}, {name: b}, {name: c}, {name: d}, {name: e}]\n",
                     2, "world.needs"),
               Contains("found 5 needs") && Contains("1 to 4 needs"));
  error("world:\n  needs: []\n", 2, "world.needs");
  REQUIRE_THAT(error("world:\n  needs: [{name: a}, {name: a}]\n", 2, "world.needs[1]"),
               Contains("duplicate need name 'a'"));
  REQUIRE_THAT(error("world:\n  energy: {max: 10, min: 20}\n", 2, "world.energy"),
               Contains("max 10 <= min 20"));
  REQUIRE_THAT(error("world:\n  energy: {homeostasis: 60}\n", 2, "world.energy"),
               Contains("homeostasis 60") && Contains("[0, 50]"));
  REQUIRE_THAT(error("world:\n  energy: {initial: [10, 60]}\n", 2, "world.energy.initial"),
               Contains("found [10, 60]"));
  REQUIRE_THAT(error("world:\n  energy: {decay: 2}\n", 2, "world.energy.decay"),
               Contains("unknown key 'decay'"));
  // Changing the range moves the default initial range with it.
  REQUIRE(parse("world: {energy: {max: 80}}").needs[0].initial_max == 80);
  const GridWorldConfig both =
      parse("world: {needs: [{initial: [10, 20]}], energy: {homeostasis: 25}}");
  REQUIRE(both.needs[0].initial_min == 10);
  REQUIRE(both.needs[0].initial_max == 20);
  REQUIRE(both.needs[0].homeostasis == 25);
}

TEST_CASE("grid: world: closed windows", "[grid]") {
  REQUIRE_THAT(
      error("world:\n  stations:\n    - corner: [1, 1]\n      closed: [{from: 5, to: 5}]\n", 4,
            "world.stations[0].closed[0]"),
      Contains("from 5, to 5") && Contains("0 <= from < to"));
  error("world:\n  stations:\n    - corner: [1, 1]\n      closed: [{from: 0, to: 10, period: 5}]\n",
        4, "world.stations[0].closed[0]");
  error("world:\n  stations:\n    - corner: [1, 1]\n      closed: [{from: 0}]\n", 4,
        "world.stations[0].closed[0]");
}

TEST_CASE("grid: world: unknown keys get a did-you-mean hint", "[grid]") {
  REQUIRE_THAT(error("world:\n  metabolsm: slow\n", 2, "world.metabolsm"),
               Contains("exp.yaml:2:3") && Contains("unknown key 'metabolsm'") &&
                   Contains("did you mean 'metabolism'?"));
  REQUIRE_THAT(error("world:\n  stations:\n    - {corner: [1, 1], recharg: 3}\n", 3,
                     "world.stations[0].recharg"),
               Contains("did you mean 'recharge'?"));
  REQUIRE_THAT(error("world:\n  preset: diferent\n", 2, "world.preset"),
               Contains("did you mean 'different'?"));
  REQUIRE_THAT(error("world:\n  type: gird\n", 2, "world.type"),
               Contains("found 'gird'") && Contains("grid"));
}

TEST_CASE("grid: world: all the problems of one file are reported together", "[grid]") {
  const auto ds = errors(R"(world:
  metabolism: slo
  size: [20, 20]
  slip_probability: 2
  distance: cosine
  stations:
    - {name: A, corner: [4, 2]}
    - {name: A, corner: [4, 3]}
    - {name: C, corner: [30, 2], size: [2, -2]}
  pleasure: [1, 2]
  colour: red
)");
  std::vector<std::string> paths;
  for (const auto& d : ds) paths.push_back(d.where.yaml_path);
  std::sort(paths.begin(), paths.end());
  // Station C's bad size keeps it out of the checks against the grid and the others.
  REQUIRE(paths == std::vector<std::string>{"world.colour", "world.distance", "world.metabolism",
                                            "world.pleasure", "world.slip_probability",
                                            "world.stations[1].corner", "world.stations[1].name",
                                            "world.stations[2].size[1]"});
  try {
    parse("world:\n  metabolism: slo\n  distance: cosine\n");
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string what = e.what();
    REQUIRE_THAT(what, Contains("exp.yaml:2:15") && Contains("exp.yaml:3:13"));
    REQUIRE(what.find("exp.yaml:2:15") < what.find("exp.yaml:3:13"));  // in file order
  }
}
