// A modulable parameter fed by a memory (`alpha: {memory: rate}`): the codelet reads the
// memory's value each cycle, clamped into the parameter's range; the loader checks the
// binding in the same pass as the rest (the memory exists, is a plain double, something
// writes it, the parameter is modulable, the mapping is well formed) and the schedule
// orders the codelet after the memory's writer unless `previous: true`.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "loader_helpers.hpp"
#include "mindgraph/architecture.hpp"

using namespace loader_test;
using Catch::Matchers::Contains;

namespace {
std::vector<std::string> order_of(mindgraph::Mind& mind) {
  std::vector<std::string> out;
  for (const mindgraph::Codelet* c : mind.order()) out.push_back(c->name());
  return out;
}

// sum = alpha * a + b with a = 2, b = 1: the sum tells which alpha the adder used.
const std::string kBound = R"(memories:
  a: {type: double, initial: 2}
  b: {type: double, initial: 1}
  rate: {type: double, external: true, initial: 0.25}
  sum: double
codelets:
  adder:
    type: test.add
    params: {alpha: {memory: rate}}
    inputs: {a: a, b: b}
    outputs: {sum: sum}
)";
}  // namespace

TEST_CASE("a parameter bound to a memory reads the memory each cycle", "[loader][params]") {
  const std::string dir = scratch_dir("param_bound");
  const auto arch = mindgraph::load_architecture(write_file(dir, "a.yaml", kBound));
  auto mind = mindgraph::build_mind(arch, 1);
  auto& rate = static_cast<mindgraph::MemoryOf<double>&>(mind->memory("rate"));
  const auto& sum = mind->memory("sum");
  mind->step();
  CHECK(sum.get<double>() == 0.25 * 2 + 1);
  rate.value = 0.75;  // no rebuild, no lookup: the next cycle reads the new value
  mind->step();
  CHECK(sum.get<double>() == 0.75 * 2 + 1);
  // The parameter is read as a port is: the dependency graph knows the memory.
  const auto& node = mind->nodes().front();
  CHECK(std::find(node.reads.begin(), node.reads.end(), &rate) != node.reads.end());
}

TEST_CASE("a memory value outside the parameter's range is clamped, NaN fails the cycle",
          "[loader][params]") {
  const std::string dir = scratch_dir("param_clamp");
  auto mind =
      mindgraph::build_mind(mindgraph::load_architecture(write_file(dir, "a.yaml", kBound)), 1);
  auto& rate = static_cast<mindgraph::MemoryOf<double>&>(mind->memory("rate"));
  const auto& sum = mind->memory("sum");
  rate.value = 3.0;  // alpha is declared in [0, 1]
  mind->step();
  CHECK(sum.get<double>() == 1.0 * 2 + 1);
  rate.value = -0.5;
  mind->step();
  CHECK(sum.get<double>() == 0.0 * 2 + 1);
  rate.value = std::numeric_limits<double>::infinity();
  mind->step();
  CHECK(sum.get<double>() == 1.0 * 2 + 1);
  rate.value = std::nan("");
  try {
    mind->step();
    FAIL("a NaN parameter did not fail the cycle");
  } catch (const mindgraph::CodeletError& e) {
    CHECK(e.codelet() == "adder");
    try {
      std::rethrow_if_nested(e);
    } catch (const std::domain_error& inner) {
      CHECK_THAT(inner.what(), Contains("parameter 'alpha' read NaN from memory 'rate'"));
    }
  }
}

TEST_CASE(
    "the codelet runs after the writer of its parameter's memory, or before it with "
    "previous: true",
    "[loader][params][order]") {
  const std::string dir = scratch_dir("param_order");
  const std::string base = R"(memories:
  a: {type: double, initial: 2}
  b: {type: double, initial: 1}
  rate: double
  sum: double
codelets:
  adder:
    type: test.add
    params: {alpha: ALPHA}
    inputs: {a: a, b: b}
    outputs: {sum: sum}
  rate_writer: {type: test.source, params: {value: 0.5}, outputs: {out: rate}}
)";
  const auto with = [&](const std::string& alpha) {
    std::string text = base;
    text.replace(text.find("ALPHA"), 5, alpha);
    return write_file(dir, "a.yaml", text);
  };
  SECTION("current cycle: the writer first, whatever the declaration order") {
    auto mind = mindgraph::build_mind(mindgraph::load_architecture(with("{memory: rate}")), 1);
    CHECK(order_of(*mind) == std::vector<std::string>{"rate_writer", "adder"});
    mind->step();
    CHECK(mind->memory("sum").get<double>() == 0.5 * 2 + 1);
  }
  SECTION("previous: true: the reader first, it sees last cycle's value") {
    auto mind = mindgraph::build_mind(
        mindgraph::load_architecture(with("{memory: rate, previous: true}")), 1);
    CHECK(order_of(*mind) == std::vector<std::string>{"adder", "rate_writer"});
    mind->step();
    CHECK(mind->memory("sum").get<double>() == 0.0 * 2 + 1);  // rate was still 0
    mind->step();
    CHECK(mind->memory("sum").get<double>() == 0.5 * 2 + 1);
  }
}

TEST_CASE("a feedback loop through a parameter needs previous: true", "[loader][params][order]") {
  const std::string dir = scratch_dir("param_loop");
  const std::string text = R"(memories:
  a: {type: double, initial: 2}
  rate: double
  sum: double
codelets:
  adder:
    type: test.add
    params: {alpha: {memory: rate}}
    inputs: {a: a, b: rate}
    outputs: {sum: sum}
  rate_writer: {type: test.add, inputs: {a: sum, b: a}, outputs: {sum: rate}}
)";
  const auto ds = mindgraph::validate_architecture(write_file(dir, "a.yaml", text));
  INFO(all_text(ds));
  CHECK(find_problem(ds, "a.yaml", -1, {"cycle", "'rate_writer' writes 'rate' read by 'adder'"}));
}

TEST_CASE("every problem of a parameter binding is reported in one pass, at its line",
          "[loader][params][errors]") {
  const std::string dir = scratch_dir("param_errors");
  const std::string text = R"(memories:
  a: {type: double, initial: 2}
  rate: {type: double, initial: 0.5}
  lonely: double
  size: int
  pool: {type: double, container: max}
  s1: double
  s2: double
  s3: double
  s4: double
  s5: double
  s6: double
  s7: double
  s8: double
  s9: double
codelets:
  p1: {type: test.source, outputs: {out: pool}}
  probe: {type: test.world_probe, outputs: {size: size}}
  unknown: {type: test.add, params: {alpha: {memory: rat}}, inputs: {a: a, b: a}, outputs: {sum: s1}}
  wrong_type: {type: test.add, params: {alpha: {memory: size}}, inputs: {a: a, b: a}, outputs: {sum: s2}}
  container: {type: test.add, params: {alpha: {memory: pool}}, inputs: {a: a, b: a}, outputs: {sum: s3}}
  unwritten: {type: test.add, params: {alpha: {memory: lonely}}, inputs: {a: a, b: a}, outputs: {sum: s4}}
  fixed: {type: test.add, params: {count: {memory: rate}}, inputs: {a: a, b: a}, outputs: {sum: s5}}
  no_memory: {type: test.add, params: {alpha: {memroy: rate}}, inputs: {a: a, b: a}, outputs: {sum: s6}}
  list_memory: {type: test.add, params: {alpha: {memory: [rate]}}, inputs: {a: a, b: a}, outputs: {sum: s7}}
  bad_previous: {type: test.add, params: {alpha: {memory: rate, previous: maybe}}, inputs: {a: a, b: a}, outputs: {sum: s8}}
  a_list: {type: test.add, params: {alpha: [rate]}, inputs: {a: a, b: a}, outputs: {sum: s9}}
world: {type: test_world}
)";
  const std::string file = write_file(dir, "bad.yaml", text);
  const auto ds = mindgraph::validate_architecture(file);
  INFO(all_text(ds));
  const auto line = [&](const std::string& codelet) { return line_of(text, "  " + codelet + ":"); };
  CHECK(find_problem(ds, file, line("unknown"),
                     {"codelet 'unknown'", "parameter 'alpha' reads unknown memory 'rat'",
                      "did you mean 'rate'"}));
  CHECK(find_problem(
      ds, file, line("wrong_type"),
      {"parameter 'alpha' reads memory 'size', which holds int", "a plain memory of type double"}));
  CHECK(find_problem(ds, file, line("container"),
                     {"parameter 'alpha' reads memory 'pool', which is a container"}));
  CHECK(find_problem(ds, file, line("unwritten"),
                     {"codelet 'unwritten' reads memory 'lonely' for its parameter 'alpha', "
                      "which nothing writes"}));
  CHECK(find_problem(ds, file, line("fixed"),
                     {"parameter 'count' is not modulable: it cannot be fed by a memory",
                      "modulable parameters of test.add: alpha"}));
  CHECK(
      find_problem(ds, file, line("no_memory"), {"unknown key 'memroy'", "did you mean 'memory'"}));
  CHECK(find_problem(ds, file, line("no_memory"), {"parameter 'alpha' names no memory"}));
  CHECK(find_problem(ds, file, line("list_memory"), {"parameter 'alpha': memory is a list"}));
  CHECK(find_problem(ds, file, line("bad_previous"),
                     {"parameter 'alpha': previous is 'maybe'", "true or false"}));
  CHECK(find_problem(
      ds, file, line("a_list"),
      {"parameter 'alpha': expected a number in [0, 1], found a list", "or {memory: NAME}"}));
  // Each error names its column too (the value of the binding).
  const auto* d = find_problem(ds, file, line("unknown"), {"unknown memory 'rat'"});
  REQUIRE(d);
  CHECK(d->where.column == static_cast<int>(text.substr(text.find("  unknown:")).find("rat}")) + 1);
  CHECK(d->where.yaml_path == "codelets.unknown.params.alpha.memory");
  // Nothing else: the good codelets and the good bindings pass.
  CHECK(ds.size() == 10);
}

TEST_CASE("a parameter binding inherited through extends or set with --set", "[loader][params]") {
  const std::string dir = scratch_dir("param_extends");
  write_file(dir, "parent.yaml", R"(memories:
  a: {type: double, initial: 2}
  b: {type: double, initial: 1}
  sum: double
codelets:
  adder:
    type: test.add
    params: {alpha: 0.5}
    inputs: {a: a, b: b}
    outputs: {sum: sum}
)");
  const std::string child = write_file(dir, "child.yaml", R"(extends: parent.yaml
memories:
  rate: {type: double, initial: 0.125}
codelets:
  adder:
    params: {alpha: {memory: rate}}
)");
  auto mind = mindgraph::build_mind(mindgraph::load_architecture(child), 1);
  mind->step();
  CHECK(mind->memory("sum").get<double>() == 0.125 * 2 + 1);
  // Back to a constant from the command line.
  mind = mindgraph::build_mind(
      mindgraph::load_architecture(child, {"codelets.adder.params.alpha=0.25"}), 1);
  mind->step();
  CHECK(mind->memory("sum").get<double>() == 0.25 * 2 + 1);
  // And to a memory from the command line.
  mind = mindgraph::build_mind(
      mindgraph::load_architecture(dir + "/parent.yaml",
                                   {"memories.rate={type: double, initial: 1}",
                                    "codelets.adder.params.alpha={memory: rate}"}),
      1);
  mind->step();
  CHECK(mind->memory("sum").get<double>() == 1.0 * 2 + 1);
}

TEST_CASE("programs bind parameters with Wiring::param_from, checked by the Mind",
          "[loader][params][errors]") {
  using namespace mindgraph;
  Mind mind;
  mind.create_memory<double>("a", 2.0);
  mind.create_memory<double>("rate", 0.5);
  mind.create_memory<std::int64_t>("n", 1);
  mind.create_memory<double>("sum");
  mind.create_memory<double>("sum2");
  const auto base = [] { return Wiring{}.in("a", "a").in("b", "a"); };
  mind.add_codelet("ok", "test.add", base().out("sum", "sum").param_from("alpha", "rate"));
  mind.step();
  CHECK(mind.memory("sum").get<double>() == 0.5 * 2 + 2);
  const auto problems_of = [&](const Wiring& w) {
    try {
      mind.add_codelet("bad", "test.add", w);
    } catch (const InputError& e) {
      std::string text;
      for (const auto& d : e.diagnostics()) text += d.str() + "\n";
      return text;
    }
    return std::string("no error");
  };
  CHECK_THAT(problems_of(base().out("sum", "sum2").param("alpha", 0.5).param_from("alpha", "rate")),
             Contains("parameter 'alpha' has both a value and a memory"));
  CHECK_THAT(problems_of(base().out("sum", "sum2").param_from("alpha", "n")),
             Contains("parameter 'alpha' reads memory 'n', which holds int"));
  CHECK_THAT(problems_of(base().out("sum", "sum2").param_from("count", "rate")),
             Contains("parameter 'count' is not modulable"));
  CHECK_THAT(problems_of(base().out("sum", "sum2").param_from("alpa", "rate")),
             Contains("unknown parameter 'alpa'") && Contains("did you mean 'alpha'"));
  CHECK_THAT(problems_of(base().out("sum", "sum2").param_from("alpha", "rte")),
             Contains("parameter 'alpha' reads unknown memory 'rte'"));
}

TEST_CASE("manifests mark modulable parameters, only numbers can be", "[loader][params]") {
  using namespace mindgraph;
  Manifest m("t.x", "doc");
  m.param_double("rate", 0.1, "a rate", 0.0, 1.0).modulable().param_int("n", 1, "a count");
  CHECK(m.param("rate")->modulable);
  CHECK_FALSE(m.param("n")->modulable);
  CHECK(m.modulable_param_names() == std::vector<std::string>{"rate"});
  CHECK_THROWS_WITH(m.modulable(), Contains("only number parameters can be modulable"));
  CHECK_THROWS_WITH(Manifest("t.y", "doc").modulable(), Contains("before any parameter"));
  // The built-in parameters the issue names are modulable.
  const auto modulable = [](const char* type, const char* param) {
    const CodeletType* t = CodeletRegistry::current().find(type);
    return t != nullptr && t->manifest.param(param) != nullptr &&
           t->manifest.param(param)->modulable;
  };
  CHECK(modulable("learning.linear_q", "alpha"));
  CHECK_FALSE(modulable("learning.linear_q", "gamma"));
  CHECK(modulable("action.epsilon_greedy", "epsilon_scale"));
  CHECK(modulable("reward.drive_plus_liking", "want_weight"));
  CHECK(modulable("reward.drive_plus_liking", "like_weight"));
  CHECK(modulable("reward.emotion_modulated", "want_gain"));
  CHECK(modulable("reward.multi_drive", "like_weight"));
}
