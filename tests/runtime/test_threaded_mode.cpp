// The threaded, asynchronous mode (CST's): one thread per codelet, each on its own time
// step; memories shared under locks; clean start/stop; publish-subscribe wake-ups; a
// codelet's exception reported by stop(). Tagged [threaded]: CI runs these under TSan
// (mindgraph_tests "[threaded]" in a MINDGRAPH_SANITIZE=thread build).
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;
using namespace std::chrono_literals;
using Catch::Matchers::Contains;

namespace {
struct Pair {
  std::int64_t a = 0, b = 0;  // the writer keeps a == b; a torn read would see a != b
};

class PairWriter final : public Codelet {
 public:
  static Manifest manifest() { return Manifest("test.pair_writer", "").output<Pair>("out", ""); }
  explicit PairWriter(const CodeletConfig& c) : out_(c.output<Pair>("out")) {}
  void proc() override {
    Pair& p = out_.ref();
    ++p.a;
    std::this_thread::yield();  // widen the window a missing lock would leave
    ++p.b;
    out_.commit();
  }

 private:
  Output<Pair> out_;
};

class PairReader final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.pair_reader", "").input<Pair>("in", "").output<double>("torn", "");
  }
  explicit PairReader(const CodeletConfig& c)
      : in_(c.input<Pair>("in")), torn_(c.output<double>("torn")) {}
  void proc() override {
    if (in_->a != in_->b) torn_.set(torn_.get() + 1);
  }

 private:
  Input<Pair> in_;
  Output<double> torn_;
};

Wiring every(std::chrono::microseconds step, Wiring w = {}) {
  w.time_step = step;
  return w;
}

template <class Pred>
bool eventually(Pred pred, std::chrono::milliseconds limit = 5000ms) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(1ms);
  }
  return pred();
}
}  // namespace

TEST_CASE("start() runs every codelet on its own thread, stop() joins them", "[threaded]") {
  Mind mind;
  mind.create_memory<double>("count");
  mind.create_memory<double>("copy");
  auto& counter = mind.add<rt::Counter>("counter", every(200us, Wiring{}.out("out", "count")));
  auto& copy =
      mind.add<rt::AddDelta>("copy", every(500us, Wiring{}.in("in", "count").out("out", "copy")));
  CHECK_FALSE(mind.running());
  mind.start();
  CHECK(mind.running());
  CHECK(eventually([&] { return counter.run_count() >= 20 && copy.run_count() >= 5; }));
  {
    // Outside code reads a memory under its lock while the mind runs.
    std::lock_guard lock(mind.memory("count").mutex());
    CHECK(mind.memory("count").get<double>() >= 1.0);
  }
  CHECK_THROWS_WITH(mind.step(), Contains("threaded mode runs"));
  CHECK_THROWS_AS(mind.start(), std::logic_error);
  CHECK_THROWS_AS(mind.settle(mind.memory("count")), std::logic_error);
  CHECK_THROWS_AS(mind.create_memory<double>("late"), std::logic_error);
  mind.stop();
  CHECK_FALSE(mind.running());
  const auto runs = counter.run_count();
  std::this_thread::sleep_for(5ms);
  CHECK(counter.run_count() == runs);  // really stopped
  CHECK(mind.memory("count").get<double>() == static_cast<double>(runs));
  mind.stop();  // a second stop() is harmless
  // Back to the synchronous mode afterwards.
  mind.step();
  CHECK(counter.run_count() == runs + 1);
}

TEST_CASE("start and stop, again and again", "[threaded]") {
  Mind mind;
  mind.create_memory<double>("x");
  mind.create_memory<double>("y");
  mind.add<rt::Counter>("c", every(0us, Wiring{}.out("out", "x")));
  mind.add<rt::AddDelta>("a", every(0us, Wiring{}.in("in", "x").out("out", "y")));
  for (int i = 0; i < 20; ++i) {
    mind.start();
    if (i % 2 == 0) std::this_thread::sleep_for(1ms);
    mind.stop();
  }
  CHECK_FALSE(mind.running());
}

TEST_CASE("memories are shared safely: a run holds its memories' locks", "[threaded]") {
  rt::OwnRegistry registry([](Registry& r) { r.add_memory_type<Pair>("test_pair"); });
  Mind mind;
  mind.create_memory<Pair>("pair");
  mind.create_memory<double>("torn1");
  mind.create_memory<double>("torn2");
  auto& writer = mind.add<PairWriter>("writer", every(0us, Wiring{}.out("out", "pair")));
  auto& r1 = mind.add<PairReader>("r1", every(0us, Wiring{}.in("in", "pair").out("torn", "torn1")));
  mind.add<PairReader>("r2", every(0us, Wiring{}.in("in", "pair").out("torn", "torn2")));
  mind.start();
  CHECK(eventually([&] { return writer.run_count() > 2000 && r1.run_count() > 2000; }));
  mind.stop();
  CHECK(mind.memory("torn1").get<double>() == 0.0);
  CHECK(mind.memory("torn2").get<double>() == 0.0);
  const Pair& p = mind.memory("pair").get<Pair>();
  CHECK(p.a == p.b);
  CHECK(static_cast<std::uint64_t>(p.a) == writer.run_count());
}

TEST_CASE("containers with writers on several threads", "[threaded]") {
  Mind mind;
  mind.create_container("box", TypeRegistry::current().get<double>(), ReadPolicy::RandomFlat);
  mind.create_memory<double>("out");
  for (int w = 0; w < 3; ++w)
    mind.add<rt::RandomSource>(rt::numbered("w", w), every(50us, Wiring{}.out("out", "box")));
  auto& reader =
      mind.add<rt::AddDelta>("reader", every(50us, Wiring{}.in("in", "box").out("out", "out")));
  mind.start();
  CHECK(eventually([&] { return reader.run_count() > 200; }));
  mind.stop();
  CHECK(mind.memory("out").get<double>() >= 1.0);
}

TEST_CASE("publish-subscribe codelets wake when an input changes", "[threaded]") {
  Mind mind;
  auto& in = mind.create_memory<double>("in", 1.0);
  mind.create_memory<double>("out");
  Wiring w = Wiring{}.in("in", "in").out("out", "out");
  w.run_mode = RunMode::OnChange;
  auto& lazy = mind.add<rt::AddDelta>("lazy", w);
  mind.start();
  CHECK(eventually([&] { return lazy.run_count() == 1; }));  // first chance
  std::this_thread::sleep_for(20ms);
  CHECK(lazy.run_count() == 1);  // nothing changed: it sleeps
  {
    std::lock_guard lock(in.mutex());
    in.set(41.0);  // an outside write wakes it
  }
  CHECK(eventually([&] { return lazy.run_count() == 2; }));
  mind.stop();
  CHECK(mind.memory("out").get<double>() == 42.0);
}

TEST_CASE("a publish-subscribe codelet follows a writer on another thread", "[threaded]") {
  Mind mind;
  mind.create_memory<double>("count");
  mind.create_memory<double>("seen");
  auto& source = mind.add<rt::Counter>("source", every(300us, Wiring{}.out("out", "count")));
  Wiring w = Wiring{}.in("in", "count").out("out", "seen");
  w.run_mode = RunMode::OnChange;
  auto& lazy = mind.add<rt::AddDelta>("lazy", w);
  mind.start();
  CHECK(eventually([&] { return lazy.run_count() >= 10; }));
  source.set_enabled(false);  // safe while running
  std::this_thread::sleep_for(10ms);
  const auto runs = lazy.run_count();
  std::this_thread::sleep_for(20ms);
  mind.stop();
  CHECK(lazy.run_count() == runs);  // no writes, no wake-ups
  CHECK(lazy.run_count() <= source.run_count() + 1);
}

TEST_CASE("a codelet's exception stops the threads and comes out of stop()", "[threaded]") {
  Mind mind;
  mind.create_memory<double>("x");
  auto& counter = mind.add<rt::Counter>("counter", every(100us, Wiring{}.out("out", "x")));
  mind.add<rt::Thrower>("thrower",
                        every(100us, Wiring{}.param("at", std::int64_t{5}).param("by_run", true)));
  mind.start();
  CHECK(eventually([&] { return mind.failed(); }));
  std::this_thread::sleep_for(5ms);  // a run that had begun finishes
  const auto runs = counter.run_count();
  std::this_thread::sleep_for(5ms);
  CHECK(counter.run_count() == runs);  // the others stopped by themselves
  try {
    mind.stop();
    FAIL("no exception");
  } catch (const CodeletError& e) {
    CHECK(e.codelet() == "thrower");
    CHECK(e.threaded());
    CHECK(e.cycle() == 5);  // its 6th run
    CHECK_THAT(e.what(), Contains("run 5") && Contains("threaded mode") && Contains("boom at 5"));
    CHECK_THROWS_WITH(std::rethrow_if_nested(e), "boom at 5");
  }
  CHECK_FALSE(mind.running());
  CHECK_FALSE(mind.failed());
  CHECK_NOTHROW(mind.stop());  // reported once
}

TEST_CASE("destroying a running mind stops it", "[threaded]") {
  auto mind = std::make_unique<Mind>();
  mind->create_memory<double>("x");
  auto& c = mind->add<rt::Counter>("c", every(100us, Wiring{}.out("out", "x")));
  mind->start();
  CHECK(eventually([&] { return c.run_count() > 3; }));
  mind.reset();  // joins; must not hang or crash
  SUCCEED();
}

TEST_CASE("observers fire on the codelets' threads", "[threaded]") {
  Mind mind;
  mind.create_memory<double>("x");
  mind.add<rt::Counter>("c", every(100us, Wiring{}.out("out", "x")));
  std::atomic<int> ran{0}, changed{0};
  std::atomic<bool> other_thread{true};
  const auto main_id = std::this_thread::get_id();
  mind.observers().on_codelet_ran([&](const Codelet&) {
    if (std::this_thread::get_id() == main_id) other_thread = false;
    ++ran;
  });
  mind.observers().on_memory_changed([&](const Memory&) { ++changed; });
  mind.start();
  CHECK(eventually([&] { return ran > 10 && changed > 10; }));
  mind.stop();
  CHECK(other_thread);
  // Writes in the threaded mode are stamped with the time of the write.
  CHECK(mind.memory("x").wall_timestamp_ns() > 0);
}

TEST_CASE("each thread draws from its own stream, seeded from the Mind's", "[threaded]") {
  Mind mind(77);
  mind.create_memory<double>("a");
  mind.create_memory<double>("b");
  auto& ra = mind.add<rt::RandomSource>("ra", every(50us, Wiring{}.out("out", "a")));
  auto& rb = mind.add<rt::RandomSource>("rb", every(50us, Wiring{}.out("out", "b")));
  const Rng before = mind.rng();
  mind.start();
  CHECK(eventually([&] { return ra.run_count() > 100 && rb.run_count() > 100; }));
  mind.stop();
  // The Mind's stream gave one seed per thread, and nothing else.
  Rng expected = before;
  expected();
  expected();
  CHECK(mind.rng() == expected);
  CHECK(mind.memory("a").get<double>() != mind.memory("b").get<double>());
}
