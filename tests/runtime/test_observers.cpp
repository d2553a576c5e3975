// Observers (Boost.Signals2): cycle begin/end, codelet ran, memory changed, episodes.
// With nobody connected no signal is called (the cost is measured by the benchmark; the
// no-allocation test checks that a cycle allocates nothing).
#include <catch2/catch.hpp>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;

TEST_CASE("cycle begin and end frame every cycle", "[observers]") {
  Mind mind;
  mind.create_memory<double>("x");
  mind.add<rt::Counter>("c", Wiring{}.out("out", "x"));
  std::vector<std::string> events;
  mind.observers().on_cycle_begin([&](const Mind& m, std::uint64_t cycle) {
    CHECK(&m == &mind);
    events.push_back("begin " + std::to_string(cycle));
  });
  mind.observers().on_codelet_ran([&](const Codelet& c) { events.push_back("ran " + c.name()); });
  mind.observers().on_cycle_end(
      [&](const Mind&, std::uint64_t cycle) { events.push_back("end " + std::to_string(cycle)); });
  mind.run(2);
  CHECK(events ==
        std::vector<std::string>{"begin 0", "ran c", "end 0", "begin 1", "ran c", "end 1"});
}

TEST_CASE("codelet ran reports runs, not skipped codelets", "[observers]") {
  Mind mind;
  mind.create_memory<double>("x");
  mind.create_memory<double>("y");
  auto& off = mind.add<rt::Counter>("off", Wiring{}.out("out", "x"));
  auto& gated = mind.add<rt::Gated>("gated", [] {
    Wiring w;
    w.param("value", 0.1);
    w.threshold = 0.5;  // runs, but proc() does not
    return w;
  }());
  off.set_enabled(false);
  std::vector<std::pair<std::string, std::uint64_t>> ran;
  mind.observers().on_codelet_ran(
      [&](const Codelet& c) { ran.emplace_back(c.name(), c.proc_count()); });
  mind.step();
  REQUIRE(ran.size() == 1);
  CHECK(ran[0].first == "gated");
  CHECK(ran[0].second == 0);
  CHECK(gated.run_count() == 1);
}

TEST_CASE("memory changed reports every write, with the memory", "[observers]") {
  Mind mind;
  mind.create_memory<double>("in", 1.0);
  mind.create_memory<double>("out");
  mind.add<rt::AddDelta>("add", Wiring{}.in("in", "in").out("out", "out"));
  std::vector<std::pair<std::string, double>> changes;
  auto connection = mind.observers().on_memory_changed(
      [&](const Memory& m) { changes.emplace_back(m.name(), m.get<double>()); });
  // A memory created after the observer connected is reported as well.
  mind.create_container("box", TypeRegistry::current().get<double>());
  mind.add<rt::Counter>("voter", Wiring{}.out("out", "box"));
  mind.step();
  // The member's write is reported as a change of its container.
  CHECK(changes == std::vector<std::pair<std::string, double>>{{"out", 2.0}, {"box", 1.0}});
  connection.disconnect();
  mind.step();
  CHECK(changes.size() == 2);
}

TEST_CASE("several observers of one kind all fire, disconnecting one leaves the others",
          "[observers]") {
  Mind mind;
  mind.create_memory<double>("x");
  mind.add<rt::Counter>("c", Wiring{}.out("out", "x"));
  int a = 0, b = 0;
  auto ca = mind.observers().on_cycle_end([&](const Mind&, std::uint64_t) { ++a; });
  mind.observers().on_cycle_end([&](const Mind&, std::uint64_t) { ++b; });
  mind.run(2);
  ca.disconnect();
  mind.run(2);
  CHECK(a == 2);
  CHECK(b == 4);
}

TEST_CASE("episode observers and hooks", "[observers]") {
  struct Episodic final : Codelet {
    static Manifest manifest() { return Manifest("test.episodic", ""); }
    explicit Episodic(const CodeletConfig&) {}
    void on_episode_begin() override { ++begun; }
    void on_episode_end() override { ++ended; }
    void proc() override {}
    int begun = 0, ended = 0;
  };
  Mind mind;
  auto& e = mind.add<Episodic>("e", Wiring{});
  std::vector<std::int64_t> episodes;
  mind.observers().on_episode_begin([&](const Mind&, std::int64_t ep) { episodes.push_back(ep); });
  mind.observers().on_episode_end(
      [&](const Mind&, std::int64_t ep) { episodes.push_back(-ep - 10); });
  CHECK(mind.context().episode == -1);
  mind.begin_episode();
  mind.run(3);
  CHECK(mind.context().episode_step == 3);
  mind.end_episode();
  mind.begin_episode();
  CHECK(mind.context().episode_step == 0);
  CHECK(episodes == std::vector<std::int64_t>{0, -10, 1});
  CHECK(e.begun == 2);
  CHECK(e.ended == 1);
}
