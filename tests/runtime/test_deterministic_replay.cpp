// Deterministic replay: the synchronous mode with the same architecture and seed gives the
// same bits, run after run (random codelets, random container policies, feedback loops,
// publish-subscribe codelets included).
#include <catch2/catch.hpp>
#include <cstring>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;

namespace {
void build(Mind& mind) {
  const TypeInfo& dbl = TypeRegistry::current().get<double>();
  mind.create_memory<double>("noise");
  mind.create_memory<double>("loop");
  mind.create_memory<double>("sum");
  const ReadPolicy policies[] = {ReadPolicy::RandomFlat,       ReadPolicy::RandomProportional,
                                 ReadPolicy::RandomFlatStable, ReadPolicy::RandomProportionalStable,
                                 ReadPolicy::MaxStable,        ReadPolicy::Iterate};
  int k = 0;
  for (ReadPolicy p : policies) {
    const std::string box = rt::numbered("box", k);
    const std::string out = rt::numbered("out", k);
    mind.create_container(box, dbl, p);
    mind.create_memory<double>(out);
    for (int w = 0; w < 3; ++w)
      mind.add<rt::RandomSource>(rt::numbered(box + "_w", w),
                                 Wiring{}.in("in", "loop", true).out("out", box));
    mind.add<rt::Sum>(rt::joined(box, "_read"),
                      Wiring{}.in("a", box).in("b", "noise").out("out", out));
    ++k;
  }
  mind.add<rt::RandomSource>("noise_source", Wiring{}.out("out", "noise"));
  mind.add<rt::Sum>("sum", Wiring{}.in("a", "out0").in("b", "out3").out("out", "sum"));
  Wiring lazy = Wiring{}.in("in", "box2").out("out", "loop");
  lazy.run_mode = RunMode::OnChange;
  mind.add<rt::RandomSource>("loop_source", lazy);
}

// Every memory's value and evaluation, and the stream's state, as raw bits.
std::vector<std::uint64_t> fingerprint(const Mind& mind) {
  std::vector<std::uint64_t> bits;
  const auto add = [&](double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    bits.push_back(u);
  };
  for (const auto& m : mind.memories()) {
    if (m->is_container()) {
      const auto& c = static_cast<const MemoryContainer&>(*m);
      for (std::size_t i = 0; i < c.size(); ++i) {
        add(c.member(i).get<double>());
        add(c.member(i).evaluation());
      }
    } else {
      add(m->get<double>());
      add(m->evaluation());
      bits.push_back(m->version());
    }
  }
  for (auto word : mind.rng().state()) bits.push_back(word);
  return bits;
}

std::vector<std::vector<std::uint64_t>> run(std::uint64_t seed, int cycles) {
  Mind mind(seed);
  build(mind);
  mind.set_wall_clock(false);
  std::vector<std::vector<std::uint64_t>> trace;
  for (int i = 0; i < cycles; ++i) {
    mind.step();
    trace.push_back(fingerprint(mind));
  }
  return trace;
}
}  // namespace

TEST_CASE("two runs with the same seed give the same bits", "[determinism]") {
  const auto a = run(2024, 300);
  const auto b = run(2024, 300);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("cycle " << i);
    REQUIRE(a[i] == b[i]);
  }
}

TEST_CASE("another seed gives another run", "[determinism]") {
  CHECK(run(1, 20).back() != run(2, 20).back());
}

TEST_CASE("same seed and same history: the same state at every cycle", "[determinism]") {
  Mind mind(5);
  build(mind);
  mind.set_wall_clock(false);
  mind.run(10);
  const auto state = mind.rng().state();
  const auto at10 = fingerprint(mind);
  mind.run(10);
  const auto at20 = fingerprint(mind);
  // Same architecture, same seed, same history: the same state at cycle 10 and 20.
  Mind again(5);
  build(again);
  again.set_wall_clock(false);
  again.run(10);
  CHECK(again.rng().state() == state);
  CHECK(fingerprint(again) == at10);
  again.run(10);
  CHECK(fingerprint(again) == at20);
  // The stream's state is small and can be saved and restored.
  Rng r(9);
  r.uniform();
  const auto saved = r.state();
  const double x = r.uniform();
  r.set_state(saved);
  CHECK(r.uniform() == x);
}
