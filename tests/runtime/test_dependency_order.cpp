// The run order of step(): a topological order of the data-dependency graph (Boost.Graph).
// A writer runs before the current-cycle readers of its memory; a previous-cycle reader
// runs before the writer, so feedback loops have a defined order. Unrelated codelets keep
// their declaration order. A loop with no previous-cycle read is an input error.
#include <catch2/catch.hpp>

#include "mindgraph/mind.hpp"
#include "mindgraph/schedule.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {
std::vector<std::string> names(const std::vector<Codelet*>& order) {
  std::vector<std::string> out;
  for (const Codelet* c : order) out.push_back(c->name());
  return out;
}
struct LoggedMind {
  Mind mind;
  std::shared_ptr<rt::RunLog> log = std::make_shared<rt::RunLog>();
  LoggedMind() { mind.provide(log); }
};
}  // namespace

TEST_CASE("writers run before readers, whatever the declaration order", "[order]") {
  LoggedMind m;
  for (const char* name : {"m1", "m2", "m3"}) m.mind.create_memory<double>(name);
  m.mind.add<rt::Logger>("third", Wiring{}.in("in", "m2").out("out", "m3"));
  m.mind.add<rt::Logger>("second", Wiring{}.in("in", "m1").out("out", "m2"));
  m.mind.add<rt::Logger>("first", Wiring{}.out("out", "m1"));
  CHECK(names(m.mind.order()) == std::vector<std::string>{"first", "second", "third"});
  m.mind.step();
  CHECK(m.log->names == std::vector<std::string>{"first", "second", "third"});
  // Each reader saw this cycle's value: 1, 2, 3.
  CHECK(m.mind.memory("m3").get<double>() == 3.0);
}

TEST_CASE("codelets the graph leaves unordered keep their declaration order", "[order]") {
  LoggedMind m;
  m.mind.create_memory<double>("a");
  m.mind.create_memory<double>("b");
  m.mind.add<rt::Logger>("z", Wiring{});
  m.mind.add<rt::Logger>("read_b", Wiring{}.in("in", "b"));
  m.mind.add<rt::Logger>("y", Wiring{});
  m.mind.add<rt::Logger>("write_b", Wiring{}.out("out", "b"));
  m.mind.add<rt::Logger>("x", Wiring{}.out("out", "a"));
  CHECK(names(m.mind.order()) == std::vector<std::string>{"z", "y", "write_b", "read_b", "x"});
}

TEST_CASE("a previous-cycle read runs before the writer and sees last cycle's value", "[order]") {
  Mind mind;
  mind.create_memory<double>("count");
  mind.create_memory<double>("lagged");
  mind.add<rt::Counter>("counter", Wiring{}.out("out", "count"));
  mind.add<rt::AddDelta>("lag",
                         Wiring{}.in("in", "count", true).out("out", "lagged").param("delta", 0.0));
  CHECK(names(mind.order()) == std::vector<std::string>{"lag", "counter"});
  for (int cycle = 1; cycle <= 5; ++cycle) {
    mind.step();
    CHECK(mind.memory("count").get<double>() == cycle);
    CHECK(mind.memory("lagged").get<double>() == cycle - 1);
  }
}

TEST_CASE("a feedback loop is well defined with one previous-cycle read", "[order]") {
  Mind mind;
  mind.create_memory<double>("one", 1.0);
  mind.create_memory<double>("sum");
  mind.create_memory<double>("acc");
  // acc(t) = sum(t) = 1 + acc(t - 1)
  mind.add<rt::AddDelta>("copy", Wiring{}.in("in", "sum").out("out", "acc").param("delta", 0.0));
  mind.add<rt::Sum>("add", Wiring{}.in("a", "one").in("b", "acc", true).out("out", "sum"));
  CHECK(names(mind.order()) == std::vector<std::string>{"add", "copy"});
  mind.run(10);
  CHECK(mind.memory("acc").get<double>() == 10.0);

  const auto edges = dependency_edges(mind.nodes());
  REQUIRE(edges.size() == 2);
  int feedback = 0;
  for (const auto& e : edges) feedback += e.feedback ? 1 : 0;
  CHECK(feedback == 1);
  CHECK_THAT(to_dot(mind, "loop"), Contains("previous") && Contains("\"c:add\""));
}

TEST_CASE("a loop without a previous-cycle read is an error naming its codelets", "[order]") {
  Mind mind;
  mind.create_memory<double>("one", 1.0);
  mind.create_memory<double>("sum");
  mind.create_memory<double>("acc");
  Wiring copy = Wiring{}.in("in", "sum").out("out", "acc");
  copy.where = SourceLocation{"loop.yaml", 12, 3, "codelets.copy"};
  mind.add<rt::AddDelta>("copy", copy);
  mind.add<rt::Sum>("add", Wiring{}.in("a", "one").in("b", "acc").out("out", "sum"));
  try {
    mind.step();
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Contains("dependency cycle between codelets") && Contains("'copy'") &&
                         Contains("'add'") && Contains("loop.yaml:12:3") &&
                         Contains("previous: true"));
  }
  CHECK_THROWS_AS(mind.order(), InputError);
}

TEST_CASE("a container's readers run after all of its writers", "[order]") {
  LoggedMind m;
  m.mind.create_container("votes", TypeRegistry::current().get<double>());
  m.mind.add<rt::Logger>("tally", Wiring{}.in("in", "votes"));
  m.mind.add<rt::Logger>("voter_a", Wiring{}.out("out", "votes"));
  m.mind.add<rt::Logger>("voter_b", Wiring{}.out("out", "votes"));
  CHECK(names(m.mind.order()) == std::vector<std::string>{"voter_a", "voter_b", "tally"});
}

TEST_CASE("adding a codelet recomputes the order", "[order]") {
  LoggedMind m;
  m.mind.create_memory<double>("a");
  m.mind.add<rt::Logger>("reader", Wiring{}.in("in", "a"));
  m.mind.step();
  m.mind.add<rt::Logger>("writer", Wiring{}.out("out", "a"));
  m.mind.step();
  CHECK(m.log->names == std::vector<std::string>{"reader", "writer", "reader"});
}
