// Publish-subscribe codelets (RunMode::OnChange) in the synchronous mode: a codelet runs
// when one of its inputs changed since its last run (its first chance always runs; its
// own writes do not count). The threaded mode's version is in test_threaded_mode.cpp.
#include <catch2/catch.hpp>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;

namespace {
Wiring on_change(Wiring w) {
  w.run_mode = RunMode::OnChange;
  return w;
}
}  // namespace

TEST_CASE("an OnChange codelet runs only when an input changed", "[pubsub]") {
  Mind mind;
  auto& in = mind.create_memory<double>("in", 1.0);
  mind.create_memory<double>("out");
  auto& c = mind.add<rt::AddDelta>("lazy", on_change(Wiring{}.in("in", "in").out("out", "out")));
  CHECK(c.run_mode() == RunMode::OnChange);
  mind.step();  // first chance: it has seen nothing yet
  CHECK(c.run_count() == 1);
  mind.run(5);  // nothing changed
  CHECK(c.run_count() == 1);
  in.set(5.0);
  mind.step();
  CHECK(c.run_count() == 2);
  CHECK(mind.memory("out").get<double>() == 6.0);
  in.set(5.0);  // a write of the same value is a change too (versions, not values)
  mind.run(3);
  CHECK(c.run_count() == 3);
}

TEST_CASE("an OnChange codelet follows a writer that runs every cycle, or sometimes", "[pubsub]") {
  Mind mind;
  mind.create_memory<double>("gate");
  mind.create_memory<double>("count");
  mind.create_memory<double>("seen");
  auto& source = mind.add<rt::Counter>("source", Wiring{}.out("out", "count"));
  auto& lazy =
      mind.add<rt::AddDelta>("lazy", on_change(Wiring{}.in("in", "count").out("out", "seen")));
  mind.run(4);
  CHECK(lazy.run_count() == 4);
  source.set_enabled(false);
  mind.run(4);
  CHECK(lazy.run_count() == 4);
  source.set_enabled(true);
  mind.step();
  CHECK(lazy.run_count() == 5);
  CHECK(mind.memory("seen").get<double>() == 6.0);
}

TEST_CASE("its own writes to what it reads do not wake it", "[pubsub]") {
  Mind mind;
  mind.create_memory<double>("x", 0.0);
  // Reads and writes x (in place): x += 1 when it runs.
  auto& c = mind.add<rt::AddDelta>("self", on_change(Wiring{}.in("in", "x").out("out", "x")));
  mind.run(5);
  CHECK(c.run_count() == 1);
  CHECK(mind.memory("x").get<double>() == 1.0);
}

TEST_CASE("previous-cycle and container inputs wake it too", "[pubsub]") {
  Mind mind;
  mind.create_container("box", TypeRegistry::current().get<double>());
  mind.create_memory<double>("fb");
  mind.create_memory<double>("out");
  auto& voter = mind.add<rt::Counter>("voter", Wiring{}.out("out", "box"));
  auto& reader =
      mind.add<rt::AddDelta>("reader", on_change(Wiring{}.in("in", "box").out("out", "out")));
  auto& late =
      mind.add<rt::AddDelta>("late", on_change(Wiring{}.in("in", "out", true).out("out", "fb")));
  mind.run(3);
  CHECK(reader.run_count() == 3);  // a member's write changes the container
  CHECK(late.run_count() == 3);    // saw cycle t-1's write in cycle t (and the first chance)
  voter.set_enabled(false);
  mind.run(3);
  CHECK(reader.run_count() == 3);
  CHECK(late.run_count() == 4);  // the last write of `out` (cycle 2) seen in cycle 3
}
