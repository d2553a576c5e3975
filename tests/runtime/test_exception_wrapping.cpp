// An exception thrown inside a codelet leaves step() (or settle(), or stop() in the
// threaded mode) as a CodeletError naming the codelet, its type and the cycle, with the
// original exception nested. Nothing is swallowed.
#include <catch2/catch.hpp>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {
// A codelet that runs a mind of its own, whose codelet fails.
class Nested final : public Codelet {
 public:
  static Manifest manifest() { return Manifest("test.nested", "runs an inner mind"); }
  explicit Nested(const CodeletConfig&) {
    inner_.add<rt::Thrower>("inner_thrower", Wiring{}.param("at", std::int64_t{1}));
  }
  void proc() override { inner_.step(); }

 private:
  Mind inner_;
};

class BadConstructor final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.bad_constructor", "throws when created").output<double>("out", "x");
  }
  explicit BadConstructor(const CodeletConfig&) { throw std::runtime_error("no world service"); }
  void proc() override {}
};
}  // namespace

TEST_CASE("a codelet's exception is rethrown naming codelet, type and cycle", "[exceptions]") {
  Mind mind;
  mind.create_memory<double>("count");
  auto& counter = mind.add<rt::Counter>("counter", Wiring{}.out("out", "count"));
  mind.add<rt::Thrower>("thrower", Wiring{}.param("at", std::int64_t{3}));
  mind.run(3);
  try {
    mind.step();
    FAIL("no exception");
  } catch (const CodeletError& e) {
    CHECK(std::string(e.what()) ==
          "codelet 'thrower' (type test.thrower) failed in cycle 3: boom at 3");
    CHECK(e.codelet() == "thrower");
    CHECK(e.type() == "test.thrower");
    CHECK(e.cycle() == 3);
    CHECK_FALSE(e.threaded());
    // The original is nested, untouched.
    CHECK_THROWS_MATCHES(std::rethrow_if_nested(e), std::runtime_error,
                         Catch::Matchers::Message("boom at 3"));
  }
  // The failed cycle did not complete: the clock did not advance; codelets before the
  // failing one ran.
  CHECK(mind.context().cycle == 3);
  CHECK(counter.run_count() == 4);
  // Running on repeats the failed cycle (here: it fails again).
  CHECK_THROWS_AS(mind.step(), CodeletError);
}

TEST_CASE("a non-std exception is wrapped too", "[exceptions]") {
  Mind mind;
  mind.add<rt::Thrower>("t", Wiring{}.param("at", std::int64_t{0}).param("non_std", true));
  try {
    mind.step();
    FAIL("no exception");
  } catch (const CodeletError& e) {
    CHECK_THAT(e.what(), Contains("'t'") && Contains("unknown exception"));
    CHECK_THROWS_AS(std::rethrow_if_nested(e), int);
  }
}

TEST_CASE("a CodeletError from a nested mind keeps its inner codelet's name", "[exceptions]") {
  Mind mind;
  mind.add<Nested>("outer", Wiring{});
  mind.step();
  try {
    mind.step();
    FAIL("no exception");
  } catch (const CodeletError& e) {
    CHECK(e.codelet() == "inner_thrower");
    CHECK(e.cycle() == 1);
  }
}

TEST_CASE("settle() wraps exceptions and restores the settling flag", "[exceptions]") {
  Mind mind;
  auto& in = mind.create_memory<double>("in");
  mind.create_memory<double>("out");
  mind.add<rt::AddDelta>("add", Wiring{}.in("in", "in").out("out", "out"));
  mind.add<rt::Thrower>("boom", Wiring{});  // reads nothing: not settled
  CHECK_NOTHROW(mind.settle(in));
  // A thrower downstream of `in`:
  Mind other;
  auto& x = other.create_memory<double>("x");
  struct ReadAndThrow final : Codelet {
    static Manifest manifest() { return Manifest("test.read_throw", "").input<double>("in", ""); }
    explicit ReadAndThrow(const CodeletConfig& c) : in(c.input<double>("in")) {}
    void proc() override { throw std::logic_error("bad state " + std::to_string(*in)); }
    Input<double> in;
  };
  other.add<ReadAndThrow>("reader", Wiring{}.in("in", "x"));
  CHECK_THROWS_WITH(other.settle(x), Contains("'reader'") && Contains("bad state"));
  CHECK_FALSE(other.context().settling);
}

TEST_CASE("an observer's exception is the observer's, not wrapped as the codelet's",
          "[exceptions]") {
  Mind mind;
  mind.create_memory<double>("x");
  mind.add<rt::Counter>("c", Wiring{}.out("out", "x"));
  mind.observers().on_codelet_ran([](const Codelet&) { throw std::invalid_argument("viewer"); });
  CHECK_THROWS_AS(mind.step(), std::invalid_argument);
}

TEST_CASE("a codelet that fails to construct is an input error and leaves no trace",
          "[exceptions]") {
  Mind mind;
  auto& box = mind.create_container("box", TypeRegistry::current().get<double>());
  Wiring w = Wiring{}.out("out", "box");
  w.where = SourceLocation{"a.yaml", 4, 5, "codelets.bad"};
  CHECK_THROWS_WITH(mind.add<BadConstructor>("bad", w), Contains("a.yaml:4:5") &&
                                                            Contains("codelet 'bad'") &&
                                                            Contains("no world service"));
  CHECK(box.size() == 0);  // its container member was taken back
  CHECK(mind.find_codelet("bad") == nullptr);
  CHECK(mind.nodes().empty());
}
