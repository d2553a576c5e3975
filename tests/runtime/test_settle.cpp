// Mind::settle(): after an outside change of a memory (a world reset), run the codelets
// downstream of it, in cycle order, without advancing time, with context().settling set.
#include <catch2/catch.hpp>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;

namespace {
struct Setup {
  Mind mind;
  std::shared_ptr<rt::RunLog> log = std::make_shared<rt::RunLog>();
  Setup() {
    mind.provide(log);
    for (const char* n : {"world", "percept", "feature", "other", "action", "fb"})
      mind.create_memory<double>(n);
    mind.add<rt::Logger>("sensor", Wiring{}.in("in", "action", true).out("out", "world"));
    mind.add<rt::Logger>("perceive", Wiring{}.in("in", "world").out("out", "percept"));
    mind.add<rt::Logger>("features", Wiring{}.in("in", "percept").out("out", "feature"));
    mind.add<rt::Logger>("unrelated", Wiring{}.out("out", "other"));
    mind.add<rt::Logger>("act",
                         Wiring{}.in("in", "feature").in("in2", "other").out("out", "action"));
    mind.add<rt::Logger>("feedback", Wiring{}.in("in", "feature", true).out("out", "fb"));
  }
};
}  // namespace

TEST_CASE("settle runs what derives from the changed memory, in order", "[settle]") {
  Setup s;
  s.mind.step();
  s.log->names.clear();
  const auto cycle = s.mind.context().cycle;
  s.mind.memory("world").set(100.0);  // the outside change (the sensor is not re-run)
  s.mind.settle(s.mind.memory("world"));
  CHECK(s.log->names == std::vector<std::string>{"perceive", "features", "act"});
  CHECK(s.mind.memory("world").get<double>() == 100.0);
  CHECK(s.mind.memory("feature").get<double>() == 102.0);
  CHECK(s.mind.context().cycle == cycle);  // no time passed
  CHECK(s.mind.memory("feature").timestamp() == cycle);
  // Cached: the same list again.
  s.log->names.clear();
  s.mind.settle(s.mind.memory("world"));
  CHECK(s.log->names.size() == 3);
}

TEST_CASE("codelets see that they are settling", "[settle]") {
  struct Probe final : Codelet {
    static Manifest manifest() { return Manifest("test.probe", "").input<double>("in", ""); }
    explicit Probe(const CodeletConfig& c) : in(c.input<double>("in")) {}
    void proc() override { flags.push_back(context().settling); }
    Input<double> in;
    std::vector<bool> flags;
  };
  Mind mind;
  auto& x = mind.create_memory<double>("x");
  auto& p = mind.add<Probe>("probe", Wiring{}.in("in", "x"));
  mind.step();
  mind.settle(x);
  mind.step();
  CHECK(p.flags == std::vector<bool>{false, true, false});
  CHECK_FALSE(mind.context().settling);
}

TEST_CASE("settling a container member runs its readers, not its writer", "[settle]") {
  Mind mind;
  auto& box = mind.create_container("box", TypeRegistry::current().get<double>());
  mind.create_memory<double>("out");
  auto& writer = mind.add<rt::Counter>("writer", Wiring{}.out("out", "box"));
  auto& reader = mind.add<rt::AddDelta>("reader", Wiring{}.in("in", "box").out("out", "out"));
  mind.step();
  box.member(0).set(41.0);
  mind.settle(box.member(0));
  CHECK(writer.run_count() == 1);
  CHECK(reader.run_count() == 2);
  CHECK(mind.memory("out").get<double>() == 42.0);
}
