// Threaded cycles (Mind::set_threaded_cycles; YAML `run: {mind: threaded}`): every enabled
// codelet runs once per step() on its own thread and step() returns when all are done;
// on-change codelets run only after a change; a codelet's exception stops the cycle as a
// CodeletError; switching off gives the synchronous mode back. From YAML, M2 with a threaded
// mind (architectures/cst/m2_threaded.yaml) trains and tests; a world-interface codelet (not
// thread-safe by its manifest) and an unknown mode are load errors with file:line:col.
// Tagged [threaded]: test.sh runs these under ThreadSanitizer.
#include <catch2/catch.hpp>
#include <chrono>
#include <string>

#include "../loader/loader_helpers.hpp"
#include "../runtime/runtime_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/mind.hpp"

namespace {
using mindgraph::Mind;
using mindgraph::Wiring;

std::string source_file(const std::string& relative) {
  return std::string(MINDGRAPH_SOURCE_DIR) + "/" + relative;
}
}  // namespace

TEST_CASE("threaded cycles: each codelet once per step, on its own thread, done at return",
          "[threaded][cst]") {
  Mind mind(3);
  mind.create_memory<double>("count");
  mind.create_memory<double>("copy");
  mind.create_memory<double>("watch");
  auto& counter = mind.add<rt::Counter>("counter", Wiring{}.out("out", "count"));
  auto& copy = mind.add<rt::AddDelta>("copy", Wiring{}.in("in", "count").out("out", "copy"));
  Wiring w;
  w.in("in", "watch").out("out", "count2");
  mind.create_memory<double>("count2");
  w.run_mode = mindgraph::RunMode::OnChange;
  auto& on_change = mind.add<rt::AddDelta>("on_change", w);
  mind.set_threaded_cycles(true, std::chrono::microseconds(200));
  CHECK(mind.threaded_cycles());
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 50; ++i) {
    mind.step();
    // Between two steps nothing runs: the memories are read without locks.
    CHECK(mind.memory("count").get<double>() == i + 1.0);
    CHECK(counter.run_count() == static_cast<std::uint64_t>(i) + 1);
    CHECK(copy.run_count() == static_cast<std::uint64_t>(i) + 1);
    // copy read this cycle's count or the previous one's: the order is the threads'.
    const double c = mind.memory("copy").get<double>();
    CHECK((c == i + 2.0 || c == i + 1.0));
  }
  // Paced: 49 periods of 200 us at least between the first and the last start.
  CHECK(std::chrono::steady_clock::now() - t0 >= std::chrono::microseconds(49 * 200));
  CHECK(mind.context().cycle == 50);
  CHECK(on_change.run_count() == 1);  // its first chance, then nothing changed
  mind.memory("watch").set<double>(5.0);
  mind.step();
  CHECK(on_change.run_count() == 2);
  CHECK(mind.memory("count2").get<double>() == 6.0);
  mind.step();
  CHECK(on_change.run_count() == 2);
  // settle() and episode changes between two cycles.
  mind.begin_episode();
  mind.settle(mind.memory("count"));
  CHECK(mind.memory("copy").get<double>() == mind.memory("count").get<double>() + 1.0);
  CHECK_THROWS_WITH(mind.start(), Catch::Contains("threaded cycles are on"));
  // Off: the synchronous cycle again, in dependency order.
  mind.set_threaded_cycles(false);
  mind.step();
  CHECK(mind.memory("copy").get<double>() == mind.memory("count").get<double>() + 1.0);
  CHECK(counter.run_count() == 53);
}

TEST_CASE("threaded cycles: a codelet's exception fails the cycle as a CodeletError",
          "[threaded][cst]") {
  Mind mind;
  mind.create_memory<double>("count");
  mind.add<rt::Counter>("counter", Wiring{}.out("out", "count"));
  mind.add<rt::Thrower>("thrower", Wiring{}.param("at", std::int64_t{2}));
  mind.set_threaded_cycles(true);
  mind.step();
  mind.step();
  try {
    mind.step();
    FAIL("no error");
  } catch (const mindgraph::CodeletError& e) {
    CHECK(e.codelet() == "thrower");
    CHECK(e.threaded());
    CHECK_THAT(e.what(), Catch::Contains("boom at 2"));
  }
  CHECK(mind.context().cycle == 2);  // the failed cycle did not complete
  CHECK_THROWS_WITH(mind.set_threaded_cycles(true, std::chrono::microseconds(-1)),
                    Catch::Contains("negative"));
}

TEST_CASE("threaded cycles from YAML: M2 with a threaded mind trains and tests",
          "[threaded][cst][m2]") {
  mindgraph::experiment::ExperimentOptions o;
  o.run_values = {
      {"episodes", "4"}, {"max_steps", "120"}, {"test_episodes", "2"}, {"test_max_steps", "80"}};
  mindgraph::experiment::Experiment e(source_file("architectures/cst/m2_threaded.yaml"), o);
  CHECK(e.mind().threaded_cycles());
  const mindgraph::Matrix before =
      dynamic_cast<mindgraph::experiment::GridProtocol&>(e.protocol()).bindings().weights->value;
  int train = 0, test = 0;
  e.on_episode_end([&](const mindgraph::experiment::EpisodeStats& s) {
    (s.phase == mindgraph::experiment::Phase::Train ? train : test) += 1;
    CHECK(s.steps > 0);
  });
  CHECK(e.run());
  CHECK(train == 4);
  CHECK(test == 2);
  const mindgraph::Matrix& after =
      dynamic_cast<mindgraph::experiment::GridProtocol&>(e.protocol()).bindings().weights->value;
  CHECK((after - before).cwiseAbs().maxCoeff() > 0.0);  // it learned
  // The same file, synchronous (a `--set`), keeps the synchronous cycle.
  o.overrides = {"run.mind=synchronous"};
  mindgraph::experiment::Experiment s(source_file("architectures/cst/m2_threaded.yaml"), o);
  CHECK_FALSE(s.mind().threaded_cycles());
}

TEST_CASE("threaded mind: a codelet that is not thread-safe, or an unknown mode, is a load error",
          "[threaded][cst][loader]") {
  const std::string dir = loader_test::scratch_dir("cst_threaded");
  const std::string generic = source_file("architectures/generic/m1_vector.yaml");
  const std::string text =
      "extends: " + generic + "\nname: threaded_generic\nrun:\n  mind: threaded\n";
  const std::string file = loader_test::write_file(dir, "threaded_generic.yaml", text);
  const auto problems = mindgraph::validate_architecture(file);
  INFO(loader_test::all_text(problems));
  // motor.world is declared in the parent, at its type: line there.
  const auto* p = loader_test::find_problem(problems, generic, -1,
                                            {"codelet 'motor'", "motor.world", "not thread-safe",
                                             "World object", "run.mind is threaded"});
  REQUIRE(p != nullptr);
  CHECK(p->where.line > 0);
  CHECK(p->where.column > 0);
  // Synchronous, the same codelets are no problem (the world is the program's to provide).
  const auto sync = mindgraph::validate_architecture(generic);
  CHECK(loader_test::all_text(sync).find("thread-safe") == std::string::npos);
  CHECK_FALSE(sync.empty());  // "needs a world": the file is Python's (docs/python.md)

  const std::string typo =
      loader_test::write_file(dir, "typo.yaml",
                              "extends: " + source_file("architectures/m2.yaml") +
                                  "\nname: typo\nrun:\n  mind: threadded\n");
  const auto problems2 = mindgraph::validate_architecture(typo);
  INFO(loader_test::all_text(problems2));
  const auto* q =
      loader_test::find_problem(problems2, typo, 4, {"unknown mind mode 'threadded'", "threaded"});
  REQUIRE(q != nullptr);
  CHECK_THAT(q->str(), Catch::Contains("did you mean 'threaded'"));
  CHECK(q->where.column > 0);

  const std::string period =
      loader_test::write_file(dir, "period.yaml",
                              "extends: " + source_file("architectures/m2.yaml") +
                                  "\nname: period\nrun:\n  cycle_period_ms: 2\n");
  const auto problems3 = mindgraph::validate_architecture(period);
  INFO(loader_test::all_text(problems3));
  CHECK(loader_test::find_problem(problems3, period, 4, {"mind is synchronous"}) != nullptr);
}
