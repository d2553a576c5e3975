// Threaded cycles in dataflow order (Mind::set_threaded_cycles(..., ThreadedOrder::Dataflow);
// YAML `run: {mind: threaded, cycle_order: dataflow}`): the threads of a cycle keep the
// order of codelets that share a memory, so every reader sees what the synchronous cycle
// would show it (values equal to a synchronous mind's, cycle by cycle), a run with random
// draws repeats to the bit, and M2 so trains reproducibly; a bad or misplaced cycle_order
// is a load error with file:line:col. Tagged [threaded]: test.sh runs these under TSan.
#include <catch2/catch.hpp>
#include <string>

#include "../loader/loader_helpers.hpp"
#include "../runtime/runtime_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/mind.hpp"

namespace {
using mindgraph::Mind;
using mindgraph::ThreadedOrder;
using mindgraph::Wiring;

std::string dataflow_source(const std::string& relative) {
  return std::string(MINDGRAPH_SOURCE_DIR) + "/" + relative;
}

// count -> total (a running sum: its own previous value fed back) -> plus; `lag` reads
// plus of the previous cycle; `noise` draws random numbers from its stream.
void build_chain(Mind& mind) {
  for (const char* m : {"count", "total", "plus", "lag", "noise"}) mind.create_memory<double>(m);
  mind.add<rt::AddDelta>("lagger", Wiring{}.in("in", "plus", true).out("out", "lag"));
  mind.add<rt::Counter>("counter", Wiring{}.out("out", "count"));
  mind.add<rt::Sum>("summer", Wiring{}.in("a", "count").in("b", "total", true).out("out", "total"));
  mind.add<rt::AddDelta>("adder", Wiring{}.in("in", "total").out("out", "plus"));
  mind.add<rt::RandomSource>("noise", Wiring{}.in("in", "count").out("out", "noise"));
}

double value(Mind& mind, const char* memory) { return mind.memory(memory).get<double>(); }

// out = the cycle number; throws in cycle `at` before writing.
class CycleOrThrow final : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("test.cycle_or_throw", "writes the cycle, throws in one")
        .output<double>("out", "the cycle")
        .param_int("at", 0, "the cycle that throws");
  }
  explicit CycleOrThrow(const mindgraph::CodeletConfig& c)
      : out_(c.output<double>("out")), at_(c.param<int>("at")) {}
  void proc() override {
    if (context().cycle == static_cast<std::uint64_t>(at_)) throw std::runtime_error("boom");
    out_.set(static_cast<double>(context().cycle));
  }

 private:
  mindgraph::Output<double> out_;
  int at_;
};
}  // namespace

TEST_CASE("dataflow cycles: each reader sees what the synchronous cycle shows it",
          "[threaded][cst]") {
  Mind sync(9);
  Mind threaded(9);
  build_chain(sync);
  build_chain(threaded);
  threaded.set_threaded_cycles(true, std::chrono::microseconds(0), ThreadedOrder::Dataflow);
  CHECK(threaded.threaded_order() == ThreadedOrder::Dataflow);
  for (int i = 1; i <= 200; ++i) {
    sync.step();
    threaded.step();
    INFO("cycle " << i);
    for (const char* m : {"count", "total", "plus", "lag"}) {
      INFO(m);
      REQUIRE(value(threaded, m) == value(sync, m));
    }
  }
  CHECK(value(threaded, "total") == 200.0 * 201.0 / 2.0);
  CHECK(value(threaded, "lag") == 199.0 * 200.0 / 2.0 + 2.0);  // plus of cycle 199, + 1
}

TEST_CASE("dataflow cycles: a run with random draws repeats to the bit", "[threaded][cst]") {
  Mind a(5);
  Mind b(5);
  build_chain(a);
  build_chain(b);
  for (Mind* m : {&a, &b})
    m->set_threaded_cycles(true, std::chrono::microseconds(0), ThreadedOrder::Dataflow);
  for (int i = 0; i < 100; ++i) {
    a.step();
    b.step();
    REQUIRE(value(a, "noise") == value(b, "noise"));
    REQUIRE(a.memory("noise").evaluation() == b.memory("noise").evaluation());
  }
  // Switching the order rebuilds the threads; free order still runs every codelet once.
  a.set_threaded_cycles(true, std::chrono::microseconds(0), ThreadedOrder::Free);
  a.step();
  CHECK(value(a, "count") == 101.0);
}

TEST_CASE("dataflow cycles: a codelet's exception fails the cycle, later codelets do not run",
          "[threaded][cst]") {
  Mind mind;
  mind.create_memory<double>("gate");
  mind.create_memory<double>("after");
  mind.add<CycleOrThrow>("thrower", Wiring{}.param("at", std::int64_t{1}).out("out", "gate"));
  mind.add<rt::AddDelta>("reader", Wiring{}.in("in", "gate").out("out", "after"));
  mind.set_threaded_cycles(true, std::chrono::microseconds(0), ThreadedOrder::Dataflow);
  mind.step();
  const double after_first = value(mind, "after");
  CHECK_THROWS_AS(mind.step(), mindgraph::CodeletError);
  CHECK(value(mind, "after") == after_first);  // the reader waited, then gave up
  CHECK(mind.context().cycle == 1);
}

TEST_CASE("dataflow cycles from YAML: threaded M2 trains to the same bits twice",
          "[threaded][cst][m2]") {
  const auto train = [] {
    mindgraph::experiment::ExperimentOptions o;
    o.run_values = {
        {"episodes", "3"}, {"max_steps", "150"}, {"test_episodes", "1"}, {"test_max_steps", "60"}};
    mindgraph::experiment::Experiment e(dataflow_source("architectures/cst/m2_dataflow.yaml"), o);
    CHECK(e.mind().threaded_cycles());
    CHECK(e.mind().threaded_order() == ThreadedOrder::Dataflow);
    const mindgraph::Matrix before =
        dynamic_cast<mindgraph::experiment::GridProtocol&>(e.protocol()).bindings().weights->value;
    CHECK(e.run());
    const mindgraph::Matrix after =
        dynamic_cast<mindgraph::experiment::GridProtocol&>(e.protocol()).bindings().weights->value;
    CHECK((after - before).cwiseAbs().maxCoeff() > 0.0);  // it learned
    return after;
  };
  const mindgraph::Matrix first = train();
  const mindgraph::Matrix second = train();
  CHECK(first == second);
}

TEST_CASE("dataflow cycles: an unknown cycle_order, or one without threads, is a load error",
          "[threaded][cst][loader]") {
  const std::string dir = loader_test::scratch_dir("cst_dataflow");
  const std::string typo =
      loader_test::write_file(dir, "typo.yaml",
                              "extends: " + dataflow_source("architectures/m2.yaml") +
                                  "\nname: typo\nrun:\n  mind: threaded\n  cycle_order: dataflw\n");
  const auto problems = mindgraph::validate_architecture(typo);
  INFO(loader_test::all_text(problems));
  const auto* p = loader_test::find_problem(problems, typo, 5,
                                            {"unknown cycle order 'dataflw'", "free", "dataflow"});
  REQUIRE(p != nullptr);
  CHECK_THAT(p->str(), Catch::Contains("did you mean 'dataflow'"));
  CHECK(p->where.column > 0);

  const std::string sync =
      loader_test::write_file(dir, "sync.yaml",
                              "extends: " + dataflow_source("architectures/m2.yaml") +
                                  "\nname: sync\nrun:\n  cycle_order: dataflow\n");
  const auto problems2 = mindgraph::validate_architecture(sync);
  INFO(loader_test::all_text(problems2));
  CHECK(loader_test::find_problem(problems2, sync, 4,
                                  {"run.cycle_order is given", "mind is synchronous"}) != nullptr);
}
