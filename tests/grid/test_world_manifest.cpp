// The framework's checker of a `world:` section against a world manifest: unknown keys with
// did-you-mean, wrong types, ranges, choices and named numbers, required keys, lists of
// records with their own line:col, every problem of a section at once; the checked values
// with their defaults. Checked on a continuous arena's manifest (walls, obstacles,
// resources, needs), which is what the schema must also cover, and on the grid's.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/grid/world_yaml.hpp"
#include "mindgraph/world.hpp"
#include "mindgraph/world_manifest.hpp"
#include "mindgraph/world_registry.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {

WorldManifest arena_manifest() {
  WorldManifest m;
  m.name = "arena";
  m.doc = "A continuous arena.";
  const auto point = [](std::string name, std::string doc) {
    return std::move(WorldKey::numbers(std::move(name), std::move(doc)).count(2).shape("[x, y]"));
  };
  m.keys = {
      WorldKey::numbers("size", "width and height")
          .count(2)
          .above(0)
          .shape("[w, h]")
          .def(std::vector<double>{10, 10}),
      WorldKey::boolean("walls", "the border stops the agent").def(true),
      WorldKey::integer("agents", "how many").range(1, 8).def(std::int64_t{1}),
      WorldKey::choice("friction", {"none", "low", "high"}, "floor").def(std::string("low")),
      WorldKey::number("speed", "per step").above(0).named({{"slow", 0.5}, {"fast", 2}}).def(1.0),
      WorldKey::records("obstacles", "obstacle", "discs the agent cannot enter",
                        {point("centre", "where").require(),
                         WorldKey::number("radius", "how large").above(0).def(1.0)}),
      WorldKey::records(
          "resources", "resource", "what the needs feed on",
          {WorldKey::string("name", "heads the columns").safe().require(),
           point("at", "where").require(),
           WorldKey::records("refills", "refill", "when it comes back",
                             {WorldKey::integer("every", "steps").at_least(1).require()})}),
      WorldKey::records("needs", "need", "1 to 3",
                        {WorldKey::string("name", "the need").safe(),
                         WorldKey::number("decay", "per step").at_least(0).def(0.1)})
          .count(1, 3),
      WorldKey::record("start", "where the agent starts", {point("at", "the cell")}),
  };
  return m;
}

struct Checked {
  WorldRecord values;
  std::vector<Diagnostic> problems;
};

Checked check(const std::string& text) {
  Diagnostics d;
  const YAML::Node root = YAML::Load(text);
  Checked c{check_world_section(arena_manifest(), root["world"], "arena.yaml", d), {}};
  c.problems = d.items();
  return c;
}

// The one problem of `text`, at `line` and `path`.
std::string one(const std::string& text, int line, const std::string& path) {
  const auto c = check(text);
  INFO(text);
  REQUIRE(c.problems.size() == 1);
  CHECK(c.problems[0].where.file == "arena.yaml");
  CHECK(c.problems[0].where.line == line);
  CHECK(c.problems[0].where.column > 0);
  CHECK(c.problems[0].where.yaml_path == path);
  return c.problems[0].str();
}

}  // namespace

TEST_CASE("world manifest: defaults fill what a section leaves out", "[grid][world_manifest]") {
  const auto c = check("world: {type: arena, agents: 3, speed: fast}");
  REQUIRE(c.problems.empty());
  const WorldRecord& w = c.values;
  CHECK(w.is_map);
  CHECK(w.ok);
  CHECK(w.numbers("size") == std::vector<double>{10, 10});
  CHECK(w.flag("walls") == true);
  CHECK_FALSE(w.given("walls"));
  CHECK(w.integer("agents") == 3);
  CHECK(w.given("agents"));
  CHECK(w.number("speed") == 2);  // a named number holds its number
  CHECK(w.at("speed").text == "fast");
  CHECK(w.text("friction") == "low");
  CHECK(w.records("obstacles").empty());
  // No section: every key has its default.
  Diagnostics d;
  const WorldRecord none = check_world_section(arena_manifest(), YAML::Node(), "arena.yaml", d);
  CHECK(d.empty());
  CHECK_FALSE(none.is_map);
  CHECK(none.integer("agents") == 1);
  CHECK_THROWS_AS(none.at("colour"), std::logic_error);
}

TEST_CASE("world manifest: lists of records, each with its own keys and defaults",
          "[grid][world_manifest]") {
  const auto c = check(R"(world:
  obstacles:
    - {centre: [1, 2]}
    - {centre: [3.5, 4], radius: 0.5}
  resources:
    - name: food
      at: [1, 1]
      refills: [{every: 10}, {every: 20}]
  start: {at: [0.5, 0.5]}
)");
  REQUIRE(c.problems.empty());
  const auto& obstacles = c.values.records("obstacles");
  REQUIRE(obstacles.size() == 2);
  CHECK(obstacles[0].numbers("centre") == std::vector<double>{1, 2});
  CHECK(obstacles[0].number("radius") == 1.0);
  CHECK(obstacles[1].number("radius") == 0.5);
  CHECK(obstacles[1].where.line == 4);
  CHECK(obstacles[1].where.yaml_path == "world.obstacles[1]");
  const auto& refills = c.values.records("resources")[0].records("refills");
  REQUIRE(refills.size() == 2);
  CHECK(refills[1].integer("every") == 20);
  CHECK(refills[1].where.yaml_path == "world.resources[0].refills[1]");
  CHECK(c.values.records("start")[0].numbers("at") == std::vector<double>{0.5, 0.5});
}

TEST_CASE("world manifest: unknown keys get a did-you-mean, at every level",
          "[grid][world_manifest]") {
  CHECK_THAT(one("world:\n  wals: true\n", 2, "world.wals"),
             Contains("arena.yaml:2:3") && Contains("unknown key 'wals'") &&
                 Contains("did you mean 'walls'?") && Contains("one of type, size, walls"));
  CHECK_THAT(one("world:\n  obstacles:\n    - {centre: [1, 1], radus: 2}\n", 3,
                 "world.obstacles[0].radus"),
             Contains("arena.yaml:3:24") && Contains("did you mean 'radius'?") &&
                 Contains("one of centre, radius"));
  CHECK_THAT(
      one("world:\n  resources:\n    - {name: a, at: [0, 0], refills: [{every: 2, evry: 3}]}\n", 3,
          "world.resources[0].refills[0].evry"),
      Contains("did you mean 'every'?"));
  CHECK_THAT(one("world:\n  start: {att: [1, 1]}\n", 2, "world.start.att"),
             Contains("did you mean 'at'?"));
}

TEST_CASE("world manifest: wrong types say what was found and what was expected",
          "[grid][world_manifest]") {
  CHECK_THAT(one("world:\n  walls: maybe\n", 2, "world.walls"),
             Contains("found 'maybe'") && Contains("expected true or false"));
  CHECK_THAT(one("world:\n  agents: 2.5\n", 2, "world.agents"),
             Contains("found '2.5'") && Contains("an integer in [1, 8]"));
  CHECK(check("world:\n  agents: 2.0\n").problems.empty());  // a whole number is an integer
  CHECK(check("world:\n  agents: 0x4\n").values.integer("agents") == 4);
  CHECK_THAT(one("world:\n  speed: .nan\n", 2, "world.speed"),
             Contains("found '.nan'") && Contains("slow (0.5), fast (2) or a positive number"));
  CHECK_THAT(one("world:\n  size: 10\n", 2, "world.size"),
             Contains("found '10'") && Contains("[w, h], 2 positive numbers"));
  CHECK_THAT(one("world:\n  size: [10, ten]\n", 2, "world.size[1]"),
             Contains("found 'ten'") && Contains("a positive number"));
  CHECK_THAT(one("world:\n  obstacles: {centre: [1, 1]}\n", 2, "world.obstacles"),
             Contains("found a mapping") && Contains("a list of obstacles"));
  CHECK_THAT(one("world:\n  obstacles: [5]\n", 2, "world.obstacles[0]"),
             Contains("found '5'") && Contains("expected a mapping"));
  CHECK_THAT(one("world:\n  start: [1, 1]\n", 2, "world.start"), Contains("found a list"));
  CHECK_THAT(one("world:\n  needs: [{name: [a]}]\n", 2, "world.needs[0].name"),
             Contains("found a list") && Contains("a string"));
  CHECK_THAT(one("world:\n  needs: [{name: 'a,b'}]\n", 2, "world.needs[0].name"),
             Contains("need name 'a,b'") && Contains("CSV"));
  CHECK_THAT(one("world: [1, 2]\n", 1, "world"), Contains("found a list") && Contains("a mapping"));
  CHECK_THAT(one("world:\n  type: grid\n", 2, "world.type"),
             Contains("found 'grid'") && Contains("expected arena"));
}

TEST_CASE("world manifest: ranges, counts, choices and named numbers", "[grid][world_manifest]") {
  CHECK_THAT(one("world:\n  agents: 9\n", 2, "world.agents"),
             Contains("found 9") && Contains("an integer in [1, 8]"));
  CHECK_THAT(one("world:\n  size: [10, 0]\n", 2, "world.size[1]"),
             Contains("found 0") && Contains("a positive number"));
  CHECK_THAT(one("world:\n  size: [1, 2, 3]\n", 2, "world.size"),
             Contains("found a list of 3 items") && Contains("[w, h], 2 positive numbers"));
  CHECK_THAT(one("world:\n  needs: []\n", 2, "world.needs"),
             Contains("found 0 needs") && Contains("expected 1 to 3 needs"));
  CHECK_THAT(one("world:\n  needs: [{}, {}, {}, {}]\n", 2, "world.needs"),
             Contains("found 4 needs"));
  CHECK_THAT(one("world:\n  needs: [{decay: -1}]\n", 2, "world.needs[0].decay"),
             Contains("found -1") && Contains("a finite number >= 0"));
  CHECK_THAT(one("world:\n  friction: hihg\n", 2, "world.friction"),
             Contains("found 'hihg'") && Contains("none, low or high") &&
                 Contains("did you mean 'high'?"));
  CHECK_THAT(one("world:\n  speed: fsat\n", 2, "world.speed"), Contains("did you mean 'fast'?"));
  CHECK_THAT(one("world:\n  speed: 0\n", 2, "world.speed"), Contains("found 0"));
}

TEST_CASE("world manifest: a missing required key is reported at its mapping",
          "[grid][world_manifest]") {
  CHECK_THAT(one("world:\n  obstacles:\n    - {radius: 2}\n", 3, "world.obstacles[0]"),
             Contains("obstacle has no centre") && Contains("centre: [x, y], 2 finite numbers"));
  CHECK_THAT(one("world:\n  resources:\n    - {name: well}\n", 3, "world.resources[0]"),
             Contains("resource 'well' has no at"));
}

TEST_CASE("world manifest: every problem of a section at once, each at its place",
          "[grid][world_manifest]") {
  const auto c = check(R"(world:
  walls: 3
  speed: fsat
  obstacles:
    - {centre: [1, 1]}
    - {centre: [1], radius: -2}
    - {radius: 1}
  resources:
    - {name: a, at: [0, 0], refills: [{every: 0}]}
  colour: red
)");
  std::vector<Diagnostic> sorted = c.problems;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::pair{a.where.line, a.where.column} < std::pair{b.where.line, b.where.column};
  });
  std::vector<std::string> where;
  for (const auto& d : sorted)
    where.push_back(d.where.yaml_path + "@" + std::to_string(d.where.line));
  CHECK(where ==
        std::vector<std::string>{"world.walls@2", "world.speed@3", "world.obstacles[1].centre@6",
                                 "world.obstacles[1].radius@6", "world.obstacles[2]@7",
                                 "world.resources[0].refills[0].every@9", "world.colour@10"});
  // What failed is marked, what passed is kept.
  CHECK_FALSE(c.values.ok);
  CHECK(c.values.records("obstacles")[0].ok);
  CHECK_FALSE(c.values.records("obstacles")[1].ok);
  CHECK_FALSE(c.values.at("walls").ok);
  CHECK(c.values.flag("walls") == true);  // the default stands in for the bad value
  // Thrown in file order, whatever order the checks ran in.
  Diagnostics d;
  d.error({"f", 9, 1, "b"}, "second");
  d.error({"f", 2, 5, "a"}, "first");
  try {
    throw_in_file_order(d);
    FAIL("nothing thrown");
  } catch (const InputError& e) {
    REQUIRE(e.diagnostics().size() == 2);
    CHECK(e.diagnostics()[0].message == "first");
  }
}

TEST_CASE("world manifest: the grid world type carries its manifest", "[grid][world_manifest]") {
  const WorldType* grid = WorldRegistry::current().find("grid");
  REQUIRE(grid != nullptr);
  REQUIRE(grid->manifest != nullptr);
  const WorldManifest& m = *grid->manifest;
  CHECK(m.name == "grid");
  for (const char* key :
       {"name", "size", "width", "height", "metabolism", "energy", "needs", "preset", "stations",
        "recharge", "pleasure", "field_of_view", "distance", "slip_probability"})
    CHECK(m.key(key) != nullptr);
  const WorldKey* stations = m.key("stations");
  REQUIRE(stations->key("closed") != nullptr);
  CHECK(stations->key("closed")->key("from")->required);
  CHECK(stations->key("corner")->required);
  CHECK(m.key("metabolism")->default_text() == "regular");
  CHECK(m.key("size")->default_text() == "[20, 20]");
  CHECK(m.key("slip_probability")->expectation() == "a probability in [0, 1]");
  CHECK(m.key("field_of_view")->expectation() == "a finite number >= 0");
  REQUIRE(m.services.size() == 2);
  CHECK(m.services[0].type == std::type_index(typeid(grid::GridWorldConfig)));
  CHECK(m.services[0].name == "grid world");
  // The same grid through the World interface (grid_as_world.hpp), for the generic protocol.
  CHECK(m.services[1].type == std::type_index(typeid(World)));
}
