// `--set path=value` overrides: scalars, lists, list items, new keys, removals, and bad
// paths with "did you mean".
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"

using namespace loader_test;

namespace {
const std::string kBase = R"(name: SET
world: {type: test_world, size: 4, label: base}
memories:
  k: double
  x: double
  list: {type: vector, initial: [1, 2, 3]}
codelets:
  source: {type: test.source, params: {value: 2}, outputs: {out: k}}
  learner:
    type: test.add
    inputs: {a: k, b: k}
    outputs: {sum: x}
  sink: {type: test.sink, inputs: {in: x}}
run: {protocol: test_episodic, episodes: 100}
)";

std::string base_file(const std::string& dir) { return write_file(dir, "base.yaml", kBase); }
}  // namespace

TEST_CASE("overrides: scalars, new keys and lists", "[loader][set]") {
  const std::string dir = scratch_dir("set_scalars");
  const std::string file = base_file(dir);
  const auto arch = mindgraph::load_architecture(
      file, {"codelets.learner.params.alpha=0.001", "world.size=12", "name=EXP10",
             "memories.list.initial=[4, 5, 6, 7]", "run.episodes=3", "run.seed=9",
             "model=M2"});
  CHECK(arch.name == "EXP10");
  CHECK(arch.model == "M2");
  CHECK(arch.document["codelets"]["learner"]["params"]["alpha"].as<double>() == 0.001);
  CHECK(arch.document["world"]["size"].as<int>() == 12);
  CHECK(arch.run["episodes"].as<int>() == 3);
  CHECK(arch.run["seed"].as<int>() == 9);
  // Where: "--set".
  CHECK(arch.locate("codelets.learner.params.alpha").file == "--set");
  CHECK(arch.locate("world.size").file == "--set");
  CHECK(arch.locate("world.label").file == file);
  auto mind = mindgraph::build_mind(arch, 1);
  CHECK(mind->memory("list").get<mindgraph::Vector>().size() == 4);
  mind->step();
  CHECK(mind->memory("x").get<double>() == 0.001 * 2.0 + 2.0);
}

TEST_CASE("overrides: list items, appending, and removal with ~", "[loader][set]") {
  const std::string dir = scratch_dir("set_lists");
  const std::string file = write_file(dir, "lists.yaml", R"(world:
  type: test_world
  label: x
memories:
  v: {type: vector, initial: [1, 2, 3]}
  gone: double
codelets:
  vs: {type: test.vector_sink, inputs: {in: v}, groups: [a, b]}
  extra: {type: test.source, outputs: {out: gone}}
)");
  const auto arch = mindgraph::load_architecture(
      file, {"memories.v.initial[1]=20", "memories.v.initial[3]=40",
             "codelets.vs.groups[0]=first", "codelets.extra=~", "memories.gone=~",
             "world.size=3"});
  const YAML::Node v = arch.document["memories"]["v"]["initial"];
  REQUIRE(v.size() == 4);
  CHECK(v[1].as<int>() == 20);
  CHECK(v[3].as<int>() == 40);
  CHECK(arch.document["codelets"]["vs"]["groups"][0].as<std::string>() == "first");
  CHECK_FALSE(arch.document["codelets"]["extra"].IsDefined());
  CHECK_FALSE(arch.document["memories"]["gone"].IsDefined());
  CHECK(arch.locate("memories.v.initial[1]").file == "--set");
  CHECK(arch.locate("memories.v.initial[0]").file == file);
  auto mind = mindgraph::build_mind(arch, 1);
  CHECK(mind->nodes().size() == 1);
  CHECK(mind->codelet_group("first").size() == 1);
}

TEST_CASE("overrides: nested world paths are created, values are YAML", "[loader][set]") {
  const std::string dir = scratch_dir("set_world");
  const std::string file = write_file(dir, "w.yaml", "world: {type: test_world}\n");
  const auto arch = mindgraph::load_architecture(file, {"world.label=a b", "world.size=0x10"});
  CHECK(arch.document["world"]["label"].as<std::string>() == "a b");
  auto mind = mindgraph::build_mind(arch, 1);
  (void)mind;
  // The world type's own errors about a --set value name "--set".
  const auto ds = mindgraph::validate_architecture(file, {"world.sise=3"});
  INFO(all_text(ds));
  const auto* d = find_problem(ds, "--set", 0, {"unknown key 'sise'", "did you mean 'size'"});
  REQUIRE(d);
  CHECK(d->where.yaml_path == "world.sise");
}

TEST_CASE("overrides: bad paths and values are errors with did-you-mean", "[loader][set]") {
  const std::string dir = scratch_dir("set_errors");
  const std::string file = base_file(dir);
  const auto problems = [&](const std::string& o) {
    return mindgraph::validate_architecture(file, {o});
  };
  auto ds = problems("codelets.lerner.params.alpha=0.1");
  INFO(all_text(ds));
  CHECK(find_problem(ds, "--set", 0, {"has no 'lerner'", "did you mean 'learner'"}));
  ds = problems("codelet.learner.params.alpha=0.1");
  CHECK(find_problem(ds, "--set", 0, {"has no 'codelet'", "did you mean 'codelets'"}));
  ds = problems("memories.list.initial[7]=1");
  CHECK(find_problem(ds, "--set", 0, {"index 7 is out of range", "3 items"}));
  ds = problems("name[0]=1");
  CHECK(find_problem(ds, "--set", 0, {"not a list"}));
  ds = problems("world.stations[0].recharge=2");  // no stations list in this file
  CHECK(find_problem(ds, "--set", 0, {"'world.stations' does not exist", "no item 0"}));
  ds = problems("world.size.deep=1");
  CHECK(find_problem(ds, "--set", 0, {"not a mapping"}));
  ds = problems("noequals");
  CHECK(find_problem(ds, "--set", 0, {"no '='", "path=value"}));
  ds = problems("a..b=1");
  CHECK(find_problem(ds, "--set", 0, {"bad path"}));
  ds = problems("world.size=[1, 2");
  CHECK(find_problem(ds, "--set", 0, {"not valid YAML"}));
  ds = problems("extends=other.yaml");
  CHECK(find_problem(ds, "--set", 0, {"extends cannot be overridden"}));
  ds = problems("codelets.nothing=~");
  CHECK(find_problem(ds, "--set", 0, {"nothing to remove"}));
  // A new key at the end is allowed; the schema check then catches a typo.
  ds = problems("codelets.learner.threshhold=0.5");
  CHECK(find_problem(ds, "--set", 0, {"unknown key 'threshhold'", "did you mean 'threshold'"}));
  // A value of the wrong type, set from the command line.
  ds = problems("codelets.learner.params.alpha=.nan");
  CHECK(find_problem(ds, "--set", 0, {"alpha", "finite"}));
  CHECK_THROWS_AS(mindgraph::load_architecture(file, {"codelets.lerner.params.alpha=0.1"}),
                  mindgraph::InputError);
}
