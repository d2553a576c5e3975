// The synchronous dispatch list (Mind::run_cycle): plain codelets that are enabled and
// above their threshold are called directly and their run counters are kept for the
// whole list at once. Everything a codelet or its owner can observe must stay as with the
// general path: counts, the effect of enabling, disabling and thresholds (also when a run
// changes them mid-cycle), profiling, codelet observers, exceptions, checkpoints and the
// threaded mode after synchronous cycles.
#include <catch2/catch.hpp>
#include <sstream>
#include <thread>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {
/// Plain (proc only); in cycle `at` it calls `action` on `target` (a later codelet).
class Switcher final : public Codelet {
 public:
  enum Action { Disable, Enable, RaiseThreshold };
  static Manifest manifest() { return Manifest("test.switcher", "changes another codelet"); }
  explicit Switcher(const CodeletConfig&) {}
  void proc() override {
    if (target == nullptr || context().cycle != at) return;
    if (action == Disable) target->set_enabled(false);
    if (action == Enable) target->set_enabled(true);
    if (action == RaiseThreshold) target->set_threshold(0.5);
  }
  Codelet* target = nullptr;
  std::uint64_t at = 0;
  Action action = Disable;
};

struct Chain {
  Mind mind;
  std::vector<Codelet*> counters;
  explicit Chain(int n) {
    for (int i = 0; i < n; ++i) {
      mind.create_memory<double>(rt::numbered("m", i));
      counters.push_back(
          &mind.add<rt::Counter>(rt::numbered("c", i), Wiring{}.out("out", rt::numbered("m", i))));
    }
  }
  double value(int i) const { return mind.memory(rt::numbered("m", i)).get<double>(); }
};
}  // namespace

TEST_CASE("dispatched codelets count every run and every proc", "[dispatch]") {
  Chain chain(4);
  chain.mind.run(7);
  for (Codelet* c : chain.counters) {
    CHECK(c->run_count() == 7);
    CHECK(c->proc_count() == 7);
  }
  CHECK(chain.value(3) == 7.0);
}

TEST_CASE("disabling, enabling and thresholds between cycles take effect at the next cycle",
          "[dispatch]") {
  Chain chain(3);
  Codelet& middle = *chain.counters[1];
  chain.mind.run(2);
  middle.set_enabled(false);
  chain.mind.run(3);
  CHECK(middle.run_count() == 2);  // a disabled codelet does not run
  CHECK(chain.value(1) == 2.0);
  middle.set_enabled(true);
  middle.set_threshold(0.5);  // activation stays 0: it runs, but proc() does not
  chain.mind.run(2);
  CHECK(middle.run_count() == 4);
  CHECK(middle.proc_count() == 2);
  middle.set_threshold(0.0);
  chain.mind.run(1);
  CHECK(middle.run_count() == 5);
  CHECK(middle.proc_count() == 3);
  CHECK(chain.value(1) == 3.0);
  CHECK(chain.counters[0]->run_count() == 8);
  CHECK(chain.counters[2]->proc_count() == 8);
}

TEST_CASE("a run that disables a later codelet stops it in the same cycle", "[dispatch]") {
  Mind mind;
  auto& sw = mind.add<Switcher>("switch", Wiring{});
  mind.create_memory<double>("m");
  auto& later = mind.add<rt::Counter>("later", Wiring{}.out("out", "m"));
  sw.target = &later;
  sw.at = 2;
  mind.run(5);
  CHECK(later.run_count() == 2);  // cycles 0 and 1; from cycle 2 on it is disabled
  CHECK(sw.run_count() == 5);
  CHECK(mind.memory("m").get<double>() == 2.0);

  sw.action = Switcher::Enable;
  sw.at = 6;
  mind.run(3);  // cycles 5, 6, 7: enabled in cycle 6 before it comes up
  CHECK(later.run_count() == 4);
  CHECK(later.proc_count() == 4);

  sw.action = Switcher::RaiseThreshold;
  sw.at = 9;
  mind.run(3);  // cycles 8, 9, 10: from cycle 9 its proc() no longer runs
  CHECK(later.run_count() == 7);
  CHECK(later.proc_count() == 5);
  CHECK(sw.proc_count() == 11);
}

TEST_CASE("profiling and codelet observers switched on mid-run see every codelet", "[dispatch]") {
  Chain chain(3);
  chain.mind.run(4);
  chain.mind.set_profiling(true);
  chain.mind.run(2);
  CHECK(chain.counters[0]->proc_time_ns() > 0);
  chain.mind.set_profiling(false);
  int seen = 0;
  chain.mind.observers().on_codelet_ran([&](const Codelet&) { ++seen; });
  chain.mind.run(3);
  CHECK(seen == 9);
  for (Codelet* c : chain.counters) CHECK(c->proc_count() == 9);
}

TEST_CASE("a failing dispatched codelet: the error names it, the counts stay right", "[dispatch]") {
  Mind mind;
  mind.create_memory<double>("a");
  mind.create_memory<double>("b");
  auto& first = mind.add<rt::Counter>("first", Wiring{}.out("out", "a"));
  auto& thrower = mind.add<rt::Thrower>("thrower", Wiring{}.param("at", std::int64_t{3}));
  auto& last = mind.add<rt::Counter>("last", Wiring{}.out("out", "b"));
  mind.run(3);
  CHECK_THROWS_WITH(mind.step(), Contains("codelet 'thrower'") && Contains("boom at 3"));
  CHECK(first.run_count() == 4);
  CHECK(first.proc_count() == 4);
  CHECK(thrower.run_count() == 4);
  CHECK(thrower.proc_count() == 3);  // its proc() did not finish
  CHECK(last.run_count() == 3);
  CHECK(mind.memory("b").get<double>() == 3.0);
}

TEST_CASE("checkpointed counters include the dispatched runs and load back whole", "[dispatch]") {
  Chain chain(2);
  chain.mind.run(5);
  std::stringstream state;
  chain.mind.save_runtime_state(state);
  chain.mind.run(4);
  CHECK(chain.counters[0]->run_count() == 9);
  chain.mind.load_runtime_state(state);
  CHECK(chain.counters[0]->run_count() == 5);
  CHECK(chain.counters[1]->proc_count() == 5);
  chain.mind.run(1);
  CHECK(chain.counters[1]->run_count() == 6);
}

TEST_CASE("the threaded mode after synchronous cycles continues the counts",
          "[dispatch][threaded]") {
  Chain chain(2);
  chain.mind.run(3);
  chain.mind.start();
  while (chain.counters[0]->run_count() < 6) std::this_thread::yield();
  chain.mind.stop();
  const std::uint64_t threaded = chain.counters[0]->run_count();
  CHECK(threaded >= 6);
  chain.mind.run(2);
  CHECK(chain.counters[0]->run_count() == threaded + 2);
  CHECK(chain.counters[0]->proc_count() == threaded + 2);
}

TEST_CASE("codelets added after cycles join the list", "[dispatch]") {
  Chain chain(1);
  chain.mind.run(2);
  chain.mind.create_memory<double>("late_out");
  auto& late = chain.mind.add<rt::Counter>("late", Wiring{}.out("out", "late_out"));
  chain.mind.run(3);
  CHECK(late.run_count() == 3);
  CHECK(chain.counters[0]->run_count() == 5);
}
