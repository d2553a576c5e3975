// Activation and threshold: both in [0, 1]; a value outside (or NaN) is an error, never
// clamped. A run is access -> calculate activation -> proc() when activation >= threshold.
// Enabled/disabled; run counts, proc counts, proc time.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {
// Records the order of CST's three steps.
class Steps final : public Codelet {
 public:
  static Manifest manifest() { return Manifest("test.steps", "records its steps"); }
  explicit Steps(const CodeletConfig&) {}
  void access_memory_objects() override { trace += 'a'; }
  void calculate_activation() override {
    trace += 'c';
    set_activation(next);
  }
  void proc() override { trace += 'p'; }
  std::string trace;
  double next = 1.0;
};
}  // namespace

TEST_CASE("a run is access, calculate activation, then proc", "[activation]") {
  Mind mind;
  auto& c = mind.add<Steps>("s", Wiring{});
  c.set_threshold(0.5);
  mind.step();
  CHECK(c.trace == "acp");
  c.next = 0.2;  // below the threshold: the first two steps only
  mind.step();
  CHECK(c.trace == "acpac");
  CHECK(c.run_count() == 2);
  CHECK(c.proc_count() == 1);
}

TEST_CASE("proc runs when activation >= threshold (equality included)", "[activation]") {
  Mind mind;
  auto& act = mind.create_memory<double>("act", 0.5);
  auto& g = mind.add<rt::Gated>("g", [] {
    Wiring w;
    w.in("activation", "act");
    w.threshold = 0.5;
    return w;
  }());
  mind.step();
  CHECK(g.procs == 1);  // 0.5 >= 0.5
  act.set(0.49);
  mind.step();
  CHECK(g.procs == 1);
  act.set(1.0);
  mind.step();
  CHECK(g.procs == 2);
  CHECK(g.activation() == 1.0);
  CHECK(g.threshold() == 0.5);
  // Default: activation 0 and threshold 0, so a codelet that never sets its activation
  // always runs.
  mind.create_memory<double>("count");
  auto& plain = mind.add<rt::Counter>("plain", Wiring{}.out("out", "count"));
  mind.step();
  CHECK(plain.activation() == 0.0);
  CHECK(plain.proc_count() == 1);
}

TEST_CASE("activation and threshold outside [0, 1] are errors, not clamped", "[activation]") {
  Mind mind;
  auto& c = mind.add<Steps>("steps", Wiring{});
  for (double bad : {-0.01, 1.01, 2.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    INFO(bad);
    CHECK_THROWS_AS(c.set_activation(bad), std::out_of_range);
    CHECK_THROWS_WITH(c.set_threshold(bad), Contains("codelet 'steps'") &&
                                                Contains("threshold must be in [0, 1]"));
  }
  CHECK(c.activation() == 0.0);  // unchanged, not clamped
  CHECK(c.threshold() == 0.0);
  c.set_activation(0.0);
  c.set_activation(1.0);
  c.set_threshold(1.0);
  CHECK(c.threshold() == 1.0);
}

TEST_CASE("an out-of-range activation inside a run fails that run, naming the codelet",
          "[activation]") {
  Mind mind;
  auto& act = mind.create_memory<double>("act", 0.3);
  mind.add<rt::Gated>("gate", Wiring{}.in("activation", "act"));
  mind.step();
  act.set(1.5);
  try {
    mind.step();
    FAIL("no exception");
  } catch (const CodeletError& e) {
    CHECK(e.codelet() == "gate");
    CHECK(e.cycle() == 1);
    CHECK_THROWS_AS(std::rethrow_if_nested(e), std::out_of_range);
  }
}

TEST_CASE("a threshold outside [0, 1] in the wiring is an input error", "[activation]") {
  Mind mind;
  Wiring w;
  w.threshold = 1.5;
  CHECK_THROWS_WITH(mind.add<Steps>("s", w), Contains("threshold") && Contains("outside [0, 1]"));
  w.threshold = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(mind.add<Steps>("s", w), InputError);
  CHECK(mind.nodes().empty());
}

TEST_CASE("disabled codelets do not run, and count nothing", "[activation]") {
  Mind mind;
  mind.create_memory<double>("out");
  Wiring w;
  w.out("out", "out");
  w.enabled = false;
  auto& c = mind.add<rt::Counter>("count", w);
  CHECK_FALSE(c.enabled());
  mind.run(3);
  CHECK(c.run_count() == 0);
  CHECK(mind.memory("out").version() == 0);
  c.set_enabled(true);
  mind.run(2);
  CHECK(c.run_count() == 2);
  CHECK(mind.memory("out").get<double>() == 2.0);
}

TEST_CASE("profiling measures proc time per codelet", "[activation]") {
  Mind mind;
  mind.create_memory<double>("x");
  auto& c = mind.add<rt::Counter>("count", Wiring{}.out("out", "x"));
  mind.run(10);
  CHECK(c.proc_time_ns() == 0);  // off by default
  mind.set_profiling(true);
  mind.run(10);
  CHECK(c.proc_time_ns() > 0);
  CHECK(c.run_count() == 20);
  CHECK(c.proc_count() == 20);
}
