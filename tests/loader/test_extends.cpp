// `extends`: child overrides, additions and removals; declaration order; where each value
// came from; missing parents and cycles.
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"

using namespace loader_test;

namespace {
const std::string kParent = R"(name: PARENT
model: M1
description: the parent
world: {type: test_world, size: 4, label: parent}
memories:
  k: double
  x: double
  y: {type: double, initial: 1}
  old: double
codelets:
  source: {type: test.source, params: {value: 2}, outputs: {out: k}}
  adder:
    type: test.add
    params: {alpha: 0.5, count: 2}
    inputs: {a: k, b: y}
    outputs: {sum: x}
  sink: {type: test.sink, inputs: {in: x}}
  old_writer: {type: test.source, outputs: {out: old}}
run: {protocol: test_episodic, episodes: 100, max_steps: 10}
)";
}  // namespace

TEST_CASE("extends: the child overrides, adds and removes", "[loader][extends]") {
  const std::string dir = scratch_dir("extends_basic");
  const std::string parent = write_file(dir, "base/parent.yaml", kParent);
  const std::string child_text = R"(extends: base/parent.yaml
world: {size: 9}
memories:
  old: ~
  z: double
codelets:
  adder:
    params: {alpha: 0.25}
  old_writer: null
  sink2: {type: test.sink, inputs: {in: z}}
  zw: {type: test.source, outputs: {out: z}}
run: {episodes: 5}
)";
  const std::string child = write_file(dir, "child.yaml", child_text);
  const auto arch = mindgraph::load_architecture(child);
  CHECK(arch.name == "child");  // name is not inherited
  CHECK(arch.model == "M1");    // model is
  CHECK_FALSE(arch.document["description"].IsDefined());
  CHECK_FALSE(arch.document["extends"].IsDefined());
  CHECK(arch.files == std::vector<std::string>{child, (fs::path(dir) / "base/parent.yaml").string()});

  // Mappings merge recursively.
  CHECK(arch.document["world"]["size"].as<int>() == 9);
  CHECK(arch.document["world"]["label"].as<std::string>() == "parent");
  CHECK(arch.document["codelets"]["adder"]["params"]["alpha"].as<double>() == 0.25);
  CHECK(arch.document["codelets"]["adder"]["params"]["count"].as<int>() == 2);
  CHECK(arch.document["codelets"]["adder"]["type"].as<std::string>() == "test.add");
  CHECK(arch.run["episodes"].as<int>() == 5);
  CHECK(arch.run["max_steps"].as<int>() == 10);
  // Removals.
  CHECK_FALSE(arch.document["codelets"]["old_writer"].IsDefined());
  CHECK_FALSE(arch.document["memories"]["old"].IsDefined());

  // Locations: inherited values point into the parent, overridden ones into the child.
  CHECK(arch.locate("codelets.adder.params.count").file == parent);
  CHECK(arch.locate("codelets.adder.params.count").line == line_of(kParent, "count: 2"));
  CHECK(arch.locate("codelets.adder.params.alpha").file == child);
  CHECK(arch.locate("codelets.adder.params.alpha").line == line_of(child_text, "alpha: 0.25"));
  CHECK(arch.locate("world.label").file == parent);
  CHECK(arch.locate("world.size").file == child);
  CHECK(arch.locate("codelets.sink2").file == child);

  // Order: the parent's entries first (overridden ones keep their place), then new ones.
  auto mind = mindgraph::build_mind(arch, 1);
  std::vector<std::string> names;
  for (const auto& n : mind->nodes()) names.push_back(n.codelet->name());
  CHECK(names == std::vector<std::string>{"source", "adder", "sink", "sink2", "zw"});
  std::vector<std::string> memories;
  for (const auto& m : mind->memories()) memories.push_back(m->name());
  CHECK(memories == std::vector<std::string>{"k", "x", "y", "z"});
  mind->step();
  CHECK(mind->memory("x").get<double>() == 0.25 * 2.0 + 1.0);
}

TEST_CASE("extends: a codelet whose type changes is replaced whole", "[loader][extends]") {
  const std::string dir = scratch_dir("extends_type");
  write_file(dir, "parent.yaml", kParent);
  const std::string child = write_file(dir, "child.yaml", R"(extends: parent.yaml
codelets:
  adder:          # a different type: the parent's params and ports do not carry over
    type: test.source
    outputs: {out: x}
memories:
  y: vector       # shorthand replacing a mapping: replaced whole (initial is gone)
  k: {initial: 4} # mapping over the parent's shorthand: merged as {type: double}
)");
  const auto arch = mindgraph::load_architecture(child);
  const YAML::Node adder = arch.document["codelets"]["adder"];
  CHECK(adder["type"].as<std::string>() == "test.source");
  CHECK_FALSE(adder["params"].IsDefined());
  CHECK_FALSE(adder["inputs"].IsDefined());
  CHECK(arch.document["memories"]["y"].as<std::string>() == "vector");
  CHECK(arch.document["memories"]["k"]["type"].as<std::string>() == "double");
  CHECK(arch.document["memories"]["k"]["initial"].as<double>() == 4.0);
  auto mind = mindgraph::build_mind(arch, 1);
  CHECK(mind->memory("k").get<double>() == 4.0);
}

TEST_CASE("extends: several parents merge in order, a chain of three", "[loader][extends]") {
  const std::string dir = scratch_dir("extends_chain");
  // A file that names a protocol runs a mind: it needs a codelet (the loader refuses one
  // without, docs/yaml-reference.md).
  write_file(dir, "a.yaml",
             "model: A\nmemories: {m1: double}\ncodelets: {src: {type: test.source, outputs: "
             "{out: m1}}}\nrun: {protocol: test_episodic, episodes: 1, seed: 1}\n");
  write_file(dir, "b.yaml", "model: B\nmemories: {m2: double}\nrun: {protocol: test_episodic, episodes: 2}\n");
  write_file(dir, "sub/c.yaml", "extends: [../a.yaml, ../b.yaml]\nmemories: {m3: double}\n");
  const std::string d = write_file(dir, "d.yaml", "extends: sub/c.yaml\nname: D\n");
  const auto arch = mindgraph::load_architecture(d);
  CHECK(arch.name == "D");
  CHECK(arch.model == "B");
  CHECK(arch.run["episodes"].as<int>() == 2);
  CHECK(arch.run["seed"].as<int>() == 1);
  CHECK(arch.files.size() == 4);
  auto mind = mindgraph::build_mind(arch, 1);
  std::vector<std::string> memories;
  for (const auto& m : mind->memories()) memories.push_back(m->name());
  CHECK(memories == std::vector<std::string>{"m1", "m2", "m3"});
}

TEST_CASE("extends: missing files, cycles and bad removals are errors", "[loader][extends]") {
  const std::string dir = scratch_dir("extends_errors");
  const std::string missing = write_file(dir, "missing.yaml", "name: x\nextends: parnet.yaml\n");
  write_file(dir, "parent.yaml", kParent);
  auto ds = mindgraph::validate_architecture(missing);
  INFO(all_text(ds));
  CHECK(find_problem(ds, missing, 2, {"not found", "parnet.yaml", "did you mean 'parent.yaml'"}));
  CHECK_THROWS_AS(mindgraph::load_architecture(missing), mindgraph::InputError);

  const std::string a = write_file(dir, "a.yaml", "memories: {m: double}\nextends: b.yaml\n");
  write_file(dir, "b.yaml", "extends: [c.yaml]\n");
  write_file(dir, "c.yaml", "extends: a.yaml\n");
  ds = mindgraph::validate_architecture(a);
  INFO(all_text(ds));
  CHECK(find_problem(ds, "c.yaml", 1, {"extends cycle", "a.yaml -> b.yaml -> c.yaml -> a.yaml"}));

  const std::string self = write_file(dir, "self.yaml", "extends: ./self.yaml\n");
  ds = mindgraph::validate_architecture(self);
  CHECK(find_problem(ds, self, 1, {"extends cycle"}));

  const std::string removes = write_file(dir, "removes.yaml",
                                         "extends: parent.yaml\ncodelets:\n  addr: ~\n");
  ds = mindgraph::validate_architecture(removes);
  INFO(all_text(ds));
  CHECK(find_problem(ds, removes, 3, {"removes codelet 'addr'", "did you mean 'adder'"}));

  // A problem in an inherited value names the parent file's line.
  const std::string bad_parent = write_file(dir, "bad_parent.yaml",
                                            "memories: {m: {type: doubel}}\n");
  const std::string child = write_file(dir, "child.yaml", "extends: bad_parent.yaml\n");
  ds = mindgraph::validate_architecture(child);
  CHECK(find_problem(ds, "bad_parent.yaml", 1, {"unknown memory type 'doubel'"}));
}

TEST_CASE("extends: a parent with a syntax error stops with its own location", "[loader][extends]") {
  const std::string dir = scratch_dir("extends_syntax");
  write_file(dir, "parent.yaml", "memories:\n  a: [1, 2\n");
  const std::string child = write_file(dir, "child.yaml", "extends: parent.yaml\n");
  const auto ds = mindgraph::validate_architecture(child);
  INFO(all_text(ds));
  REQUIRE_FALSE(ds.empty());
  CHECK(find_problem(ds, "parent.yaml", -1, {"YAML syntax error"}));
}
