// Loading and building a well-formed architecture: every schema key takes effect, order is
// declaration order, locations point at the right lines.
#include <catch2/catch.hpp>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/schedule.hpp"

using namespace loader_test;

namespace {
const std::string kBasic = R"(# a small architecture using every key
name: BASIC
model: M0
description: a small graph
world: {type: test_world, size: 7, label: hello}
memories:
  a: {type: double, initial: 2.0}
  b: double
  sum: {type: double, group: results}
  vec: {type: vector, initial: [1, 2, 3]}
  size: int
  pool: {type: double, container: max, groups: [pools, results]}
  ext: {type: double, external: true}
codelets:
  src: {type: test.source, params: {value: 3}, outputs: {out: b}}
  adder:
    type: test.add
    params:
      alpha: 0.25
      count: 3
      mode: absolute
      weights: [1, 2.5]
      flag: true
      names: [x, y]
      sizes: [4, 5]
      label: text
    inputs: {a: a, b: b}
    outputs: {sum: sum}
    groups: [math, core]
  sink: {type: test.sink, inputs: {in: sum}, broadcast: [a, b]}
  vsink: {type: test.vector_sink, inputs: {in: vec}}
  probe: {type: test.world_probe, outputs: {size: size}}
  p1: {type: test.source, params: {value: 1}, outputs: {out: pool}}
  p2: {type: test.source, params: {value: 5}, outputs: {out: pool}}
  pool_reader: {type: test.sink, inputs: {in: pool}, threshold: 0.5, enabled: false, run_mode: on_change, time_step_ms: 2.5}
  ext_reader: {type: test.sink, inputs: {in: ext}, group: readers}
  logger: {type: test.logger, inputs: {any: vec}}
run:
  protocol: test_episodic
  episodes: 10
  max_steps: 100
  test_episodes: 2
  test_max_steps: 50
  seed: 7
  checkpoint_every: 0
  bindings: {reward: sum}
)";
}  // namespace

TEST_CASE("loader: a good architecture loads with every key", "[loader]") {
  const std::string dir = scratch_dir("basic");
  const std::string file = write_file(dir, "basic.yaml", kBasic);
  const mindgraph::Architecture arch = mindgraph::load_architecture(file);
  CHECK(arch.file == file);
  CHECK(arch.name == "BASIC");
  CHECK(arch.model == "M0");
  REQUIRE(arch.run.IsMap());
  CHECK(arch.run["episodes"].as<int>() == 10);
  CHECK(arch.files == std::vector<std::string>{file});
  CHECK(mindgraph::validate_architecture(file).empty());

  auto mind = mindgraph::build_mind(arch, 3);
  REQUIRE(mind);
  // Declaration order.
  std::vector<std::string> names;
  for (const auto& n : mind->nodes()) names.push_back(n.codelet->name());
  CHECK(names == std::vector<std::string>{"src", "adder", "sink", "vsink", "probe", "p1", "p2",
                                          "pool_reader", "ext_reader", "logger"});
  std::vector<std::string> memories;
  for (const auto& m : mind->memories()) memories.push_back(m->name());
  CHECK(memories == std::vector<std::string>{"a", "b", "sum", "vec", "size", "pool", "ext"});

  // Initial values, containers, groups, scheduling keys.
  CHECK(mind->memory("a").get<double>() == 2.0);
  CHECK(mind->memory("vec").get<mindgraph::Vector>().size() == 3);
  CHECK(mind->memory("pool").is_container());
  CHECK(mind->codelet_group("math").size() == 1);
  CHECK(mind->codelet_group("core").size() == 1);
  CHECK(mind->codelet_group("readers").size() == 1);
  CHECK(mind->memory_group("results").size() == 2);
  CHECK(mind->memory_group("pools").size() == 1);
  const mindgraph::Codelet& reader = mind->codelet("pool_reader");
  CHECK(reader.threshold() == 0.5);
  CHECK_FALSE(reader.enabled());
  CHECK(reader.run_mode() == mindgraph::RunMode::OnChange);
  CHECK(reader.time_step() == std::chrono::microseconds(2500));
  CHECK(mind->codelet("sink").broadcast().size() == 2);

  mind->step();
  CHECK(mind->memory("b").get<double>() == 3.0);
  CHECK(mind->memory("sum").get<double>() == 0.25 * 2.0 + 3.0);
  CHECK(mind->memory("size").get<std::int64_t>() == 7);  // from the world section
  CHECK(mind->memory("pool").get<double>() ==
        1.0);  // max policy; equal evaluations: the first member

  // A second build (e.g. another seed) works on the same Architecture.
  auto again = mindgraph::build_mind(arch, 4);
  CHECK(again->nodes().size() == mind->nodes().size());
}

TEST_CASE("loader: locate names the line and column of each value", "[loader]") {
  const std::string dir = scratch_dir("locate");
  const std::string file = write_file(dir, "basic.yaml", kBasic);
  const auto arch = mindgraph::load_architecture(file);
  auto where = arch.locate("codelets.adder.params.alpha");
  CHECK(where.file == file);
  CHECK(where.line == line_of(kBasic, "alpha: 0.25"));
  CHECK(where.column == 14);
  CHECK(where.yaml_path == "codelets.adder.params.alpha");
  CHECK(arch.locate("codelets.adder").line == line_of(kBasic, "  adder:"));
  CHECK(arch.locate("codelets.adder.params.weights[1]").line == line_of(kBasic, "weights:"));
  CHECK(arch.locate("world.size").line == line_of(kBasic, "world:"));
  // Unknown paths fall back to their nearest known ancestor.
  auto fallback = arch.locate("codelets.adder.params.nothing_here");
  CHECK(fallback.line == line_of(kBasic, "    params:"));
  CHECK(fallback.yaml_path == "codelets.adder.params.nothing_here");
  CHECK(arch.locate("no.such.path").file == file);
}

TEST_CASE("loader: name defaults to the file stem, absent sections are fine", "[loader]") {
  const std::string dir = scratch_dir("minimal");
  const std::string file = write_file(dir, "exp99.yaml", "memories: {x: double}\n");
  const auto arch = mindgraph::load_architecture(file);
  CHECK(arch.name == "exp99");
  CHECK(arch.model.empty());
  CHECK(arch.run.IsNull());
  auto mind = mindgraph::build_mind(arch, 1);
  CHECK(mind->nodes().empty());
  CHECK(mind->find_service<int>() == nullptr);
}

TEST_CASE("loader: a previous-cycle read breaks a dependency cycle", "[loader]") {
  const std::string dir = scratch_dir("feedback");
  const std::string text = R"(memories:
  k: double
  x: double
  y: double
codelets:
  first:
    type: test.add
    inputs: {a: {memory: y, previous: true}, b: k}
    outputs: {sum: x}
  second:
    type: test.add
    inputs: {a: x, b: k}
    outputs: {sum: y}
  source: {type: test.source, outputs: {out: k}}
)";
  const std::string file = write_file(dir, "feedback.yaml", text);
  auto mind = mindgraph::build_mind(mindgraph::load_architecture(file), 1);
  std::vector<std::string> order;
  for (auto* c : mind->order()) order.push_back(c->name());
  CHECK(order == std::vector<std::string>{"source", "first", "second"});
  // The same graph without `previous` is a cycle, reported at the first codelet's line.
  const std::string cyclic = replace_first(text, "{memory: y, previous: true}", "y");
  const std::string bad = write_file(dir, "cycle.yaml", cyclic);
  const auto problems = mindgraph::validate_architecture(bad);
  INFO(all_text(problems));
  CHECK(find_problem(problems, bad, line_of(cyclic, "  first:"), {"dependency cycle", "previous"}));
  CHECK_THROWS_AS(mindgraph::build_mind(mindgraph::load_architecture(bad), 1),
                  mindgraph::InputError);
}

TEST_CASE("loader: one pass reports every problem of a file", "[loader]") {
  const std::string dir = scratch_dir("many");
  const std::string text = R"(memories:
  a: doubel
  b: {type: double, intial: 0}
codelets:
  one: {type: test.sourse, outputs: {out: b}}
  two: {type: test.add, params: {alpha: 7}, inputs: {a: b, b: b}, outputs: {sum: nowhere}}
  three: {type: test.sink, inputs: {inn: b}}
run: {protocol: test_episodic, episods: 3}
)";
  const std::string file = write_file(dir, "many.yaml", text);
  try {
    (void)mindgraph::build_mind(mindgraph::load_architecture(file), 1);
    FAIL("expected an InputError");
  } catch (const mindgraph::InputError& e) {
    const auto& ds = e.diagnostics();
    INFO(e.what());
    CHECK(find_problem(ds, file, 2, {"unknown memory type 'doubel'", "did you mean 'double'"}));
    CHECK(find_problem(ds, file, 3, {"unknown key 'intial'", "did you mean 'initial'"}));
    CHECK(find_problem(ds, file, 5, {"unknown codelet type 'test.sourse'", "test.source"}));
    CHECK(find_problem(ds, file, 8, {"episods", "did you mean 'episodes'"}));
  }
  // validate goes on to the build and finds the rest in the same pass.
  const auto all = mindgraph::validate_architecture(file);
  INFO(all_text(all));
  CHECK(find_problem(all, file, 6, {"alpha", "[0, 1]", "found 7"}));
  CHECK(find_problem(all, file, 6, {"unknown memory 'nowhere'"}));
  CHECK(find_problem(all, file, 7, {"no input port 'inn'", "did you mean 'in'"}));
  // Ordered by line.
  for (std::size_t i = 1; i < all.size(); ++i) CHECK(all[i - 1].where.line <= all[i].where.line);
}

TEST_CASE("loader: DOT export of a loaded architecture", "[loader]") {
  const std::string dir = scratch_dir("dot");
  const std::string file = write_file(dir, "basic.yaml", kBasic);
  const auto arch = mindgraph::load_architecture(file);
  const auto mind = mindgraph::build_mind(arch, 1);
  const std::string dot = mindgraph::to_dot(*mind, arch.name);
  CHECK(dot.find("digraph \"BASIC\"") != std::string::npos);
  CHECK(dot.find("\"c:adder\"") != std::string::npos);
  CHECK(dot.find("\"m:pool\"") != std::string::npos);
}

TEST_CASE("loader: a world that fails to install reports its own problems only", "[loader]") {
  const std::string dir = scratch_dir("world_fails");
  const std::string text = R"(world: {type: test_world, sise: 3}
memories: {size: int}
codelets:
  probe: {type: test.world_probe, outputs: {size: size}}
)";
  const std::string file = write_file(dir, "w.yaml", text);
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  REQUIRE(ds.size() == 1);  // not also "probe needs a service the mind does not provide"
  CHECK(find_problem(ds, file, 1, {"unknown key 'sise'", "did you mean 'size'"}));
  // Fixed, the world provides its service to the codelet.
  const auto ok = write_file(
      dir, "ok.yaml",
      text.substr(0, text.find("sise")) + "size: 3}\n" + text.substr(text.find('\n') + 1));
  auto mind = mindgraph::build_mind(mindgraph::load_architecture(ok), 1);
  mind->step();
  CHECK(mind->memory("size").get<std::int64_t>() == 3);
}
