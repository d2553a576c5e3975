// Memory containers and CST's read policies: MAX (default), MIN, RANDOM_FLAT,
// RANDOM_PROPORTIONAL, their STABLE variants, ITERATE. Every random pick comes from the
// seeded stream, so a seed fixes the picks.
#include <array>
#include <catch2/catch.hpp>
#include <vector>

#include "mindgraph/mind.hpp"
#include "runtime_helpers.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {
// A container of doubles whose member i holds the value i, with the given evaluations.
struct Box {
  Clock clock;
  Rng rng;
  MemoryContainer c;
  Box(ReadPolicy policy, const std::vector<double>& evaluations, std::uint64_t seed = 7)
      : rng(seed), c("box", 0, TypeRegistry::current().get<double>(), &clock, policy, &rng) {
    for (std::size_t i = 0; i < evaluations.size(); ++i) {
      Memory& m =
          c.add_member(rt::numbered("w", static_cast<int>(i)), static_cast<std::uint32_t>(i + 1));
      m.set(static_cast<double>(i));
      m.set_evaluation(evaluations[i]);
    }
  }
  std::size_t read() { return static_cast<std::size_t>(c.read<double>()); }
  void eval(std::size_t i, double e) { c.member(i).set_evaluation(e); }
  std::vector<std::size_t> reads(int n) {
    std::vector<std::size_t> out;
    for (int k = 0; k < n; ++k) out.push_back(read());
    return out;
  }
};

std::array<double, 4> frequencies(Box& box, int n, bool touch_between) {
  std::array<double, 4> f{};
  for (int k = 0; k < n; ++k) {
    if (touch_between) box.c.member(0).touch();
    f[box.read()] += 1.0 / n;
  }
  return f;
}
}  // namespace

TEST_CASE("policy names round-trip", "[container]") {
  for (const auto& name : policy_names()) {
    ReadPolicy p{};
    REQUIRE(parse_policy(name, p));
    CHECK(policy_name(p) == name);
  }
  ReadPolicy p{};
  CHECK_FALSE(parse_policy("maximum", p));
  CHECK(policy_names().size() == 9);
}

TEST_CASE("MAX picks the highest evaluation, the first on ties", "[container]") {
  Box box(ReadPolicy::Max, {0.2, 0.9, 0.5, 0.9});
  CHECK(box.read() == 1);
  CHECK(box.read() == 1);
  box.eval(2, 1.0);
  CHECK(box.read() == 2);
  CHECK(box.c.evaluation() == 1.0);
  box.eval(2, 0.9);  // three-way tie: the first member of the tie
  CHECK(box.read() == 1);
  CHECK(box.c.policy() == ReadPolicy::Max);
}

TEST_CASE("MIN picks the lowest evaluation, the first on ties", "[container]") {
  Box box(ReadPolicy::Min, {0.4, 0.1, 0.1, 0.3});
  CHECK(box.read() == 1);
  box.eval(3, -1.0);
  CHECK(box.read() == 3);
  CHECK(box.c.evaluation() == -1.0);
}

TEST_CASE("MAX_STABLE keeps its pick while it still ties with the best", "[container]") {
  Box stable(ReadPolicy::MaxStable, {0.5, 0.9, 0.9});
  Box plain(ReadPolicy::Max, {0.5, 0.9, 0.9});
  CHECK(stable.read() == 1);  // first of the tie, like MAX
  CHECK(plain.read() == 1);
  for (Box* b : {&stable, &plain}) b->eval(2, 0.95);
  CHECK(stable.read() == 2);
  CHECK(plain.read() == 2);
  // Member 1 catches up: a tie again. MAX flips back to the first member; MAX_STABLE
  // keeps member 2, since it still ties with the best.
  for (Box* b : {&stable, &plain}) b->eval(1, 0.95);
  CHECK(plain.read() == 1);
  CHECK(stable.read() == 2);
  for (Box* b : {&stable, &plain}) b->eval(0, 0.95);  // three-way tie
  CHECK(stable.read() == 2);
  // The pick falls behind: the best (first of the remaining tie) takes over.
  for (Box* b : {&stable, &plain}) b->eval(2, 0.1);
  CHECK(stable.read() == 0);
  CHECK(plain.read() == 0);
  // Repeated reads without a change keep it, too.
  CHECK(stable.reads(5) == std::vector<std::size_t>(5, 0));
}

TEST_CASE("MIN_STABLE keeps its pick while it still ties with the best", "[container]") {
  Box box(ReadPolicy::MinStable, {0.3, 0.3, 0.8});
  CHECK(box.read() == 0);
  box.eval(1, 0.1);
  CHECK(box.read() == 1);
  box.eval(0, 0.1);  // tie: keep 1 (MIN would take 0)
  CHECK(box.read() == 1);
  box.eval(1, 0.5);
  CHECK(box.read() == 0);
}

TEST_CASE("RANDOM_FLAT draws uniformly from the seeded stream", "[container]") {
  Box box(ReadPolicy::RandomFlat, {0.0, 5.0, -1.0}, 11);
  // Exactly the stream's draws: member = uniform_int(0, size - 1) of Rng(seed).
  Rng expected(11);
  for (int k = 0; k < 100; ++k)
    REQUIRE(box.read() == static_cast<std::size_t>(expected.uniform_int(0, 2)));
  CHECK(box.rng == expected);
  const auto f = frequencies(box, 30000, false);
  for (int i = 0; i < 3; ++i) CHECK(f[i] == Approx(1.0 / 3).margin(0.02));
  // Same seed, same picks; another seed, other picks.
  Box a(ReadPolicy::RandomFlat, {1, 1, 1, 1}, 3), b(ReadPolicy::RandomFlat, {1, 1, 1, 1}, 3),
      c(ReadPolicy::RandomFlat, {1, 1, 1, 1}, 4);
  const auto ra = a.reads(50);
  CHECK(ra == b.reads(50));
  CHECK(ra != c.reads(50));
}

TEST_CASE("RANDOM_PROPORTIONAL is a roulette by evaluation", "[container]") {
  Box box(ReadPolicy::RandomProportional, {1.0, 3.0, 0.0, -2.0}, 5);
  const auto f = frequencies(box, 40000, false);
  CHECK(f[0] == Approx(0.25).margin(0.015));
  CHECK(f[1] == Approx(0.75).margin(0.015));
  CHECK(f[2] == 0.0);  // zero weight: never
  CHECK(f[3] == 0.0);  // negative counts as zero
  // All weights zero (or negative): flat.
  Box flat(ReadPolicy::RandomProportional, {0.0, -1.0, 0.0}, 5);
  const auto g = frequencies(flat, 30000, false);
  for (int i = 0; i < 3; ++i) CHECK(g[i] == Approx(1.0 / 3).margin(0.02));
}

TEST_CASE("RANDOM_*_STABLE re-draw only when the container changed", "[container]") {
  for (ReadPolicy policy : {ReadPolicy::RandomFlatStable, ReadPolicy::RandomProportionalStable}) {
    INFO(policy_name(policy));
    Box box(policy, {1.0, 1.0, 1.0, 1.0}, 9);
    const std::size_t first = box.read();
    const Rng after_first = box.rng;
    // No change: the same member, and no number drawn.
    CHECK(box.reads(20) == std::vector<std::size_t>(20, first));
    CHECK(box.rng == after_first);
    // A write to any member (even of the same value) is a change: one new draw.
    box.c.member(3).set(3.0);
    box.read();
    CHECK_FALSE(box.rng == after_first);
    const Rng after_second = box.rng;
    box.read();
    CHECK(box.rng == after_second);
    // Over many changes the draws follow the base policy's distribution.
    const auto f = frequencies(box, 20000, true);
    for (int i = 0; i < 4; ++i) CHECK(f[i] == Approx(0.25).margin(0.02));
  }
  Box weighted(ReadPolicy::RandomProportionalStable, {0.0, 1.0, 0.0, 3.0}, 9);
  const auto f = frequencies(weighted, 20000, true);
  CHECK(f[0] == 0.0);
  CHECK(f[1] == Approx(0.25).margin(0.02));
  CHECK(f[3] == Approx(0.75).margin(0.02));
}

TEST_CASE("ITERATE returns each member in turn", "[container]") {
  Box box(ReadPolicy::Iterate, {0.9, 0.1, 0.5});
  CHECK(box.reads(7) == std::vector<std::size_t>{0, 1, 2, 0, 1, 2, 0});
  // evaluation() reports the last read's member and does not advance.
  CHECK(box.c.evaluation() == 0.9);
  CHECK(box.read() == 1);
}

TEST_CASE("a container's evaluation is that of the member a read returns", "[container]") {
  Box box(ReadPolicy::Max, {0.2, 0.7});
  CHECK(box.c.last_picked() == nullptr);
  CHECK(box.c.evaluation() == 0.7);
  CHECK(box.c.last_picked() == &box.c.member(1));
  Box flat(ReadPolicy::RandomFlat, {0.1, 0.2, 0.3});
  const std::size_t i = flat.read();
  const Rng state = flat.rng;
  CHECK(flat.c.evaluation() == flat.c.member(i).evaluation());
  CHECK(flat.rng == state);  // no draw
}

TEST_CASE("member writes notify the container", "[container]") {
  Box box(ReadPolicy::Max, {0.1, 0.2});
  const auto v0 = box.c.version();
  int calls = 0;
  const Memory* from = nullptr;
  boost::signals2::scoped_connection conn = box.c.on_change([&](const Memory& m) {
    ++calls;
    from = &m;
  });
  box.clock.cycle = 12;
  box.c.member(0).set(5.0);
  CHECK(box.c.version() == v0 + 1);
  CHECK(calls == 1);
  CHECK(from == &box.c);
  CHECK(box.c.timestamp() == 12);
  box.c.member(1).set_evaluation(0.05);
  CHECK(calls == 2);
  CHECK(box.c.pick_index() == 0);
  CHECK(box.c.read<double>() == 5.0);
  CHECK(box.c.member(0).parent() == &box.c);
  CHECK(box.c.member(1).name() == "box.w1");
}

TEST_CASE("container errors are clear", "[container]") {
  Clock clock;
  Rng rng;
  const TypeInfo& dbl = TypeRegistry::current().get<double>();
  MemoryContainer empty("empty", 0, dbl, &clock, ReadPolicy::Max, &rng);
  CHECK_THROWS_WITH(empty.read<double>(), Contains("'empty'") && Contains("no members"));
  CHECK_THROWS_AS(MemoryContainer("r", 1, dbl, &clock, ReadPolicy::RandomFlat, nullptr),
                  std::invalid_argument);
  MemoryContainer c("c", 2, dbl, &clock, ReadPolicy::Max, nullptr);  // no stream needed
  c.add_member("a", 3);
  CHECK_THROWS_WITH(c.get<std::int64_t>(), Contains("'c.a'") && Contains("'int'"));
  CHECK_THROWS_WITH(c.set(1.0), Contains("container") && Contains("member"));
}

TEST_CASE("in a Mind, writers get members and picks come from the Mind's seed", "[container]") {
  const auto run = [](std::uint64_t seed) {
    Mind mind(seed);
    auto& box = mind.create_container("box", TypeRegistry::current().get<double>(),
                                      ReadPolicy::RandomProportional);
    mind.create_memory<double>("out");
    mind.add<rt::Counter>("low", Wiring{}.out("out", "box").param("eval", 0.25));
    // Writes in + uniform() with evaluation uniform(), both from the Mind's stream.
    mind.add<rt::RandomSource>("high", Wiring{}.in("in", "out", true).out("out", "box"));
    mind.add<rt::AddDelta>("reader", Wiring{}.in("in", "box").out("out", "out"));
    CHECK(box.size() == 2);
    CHECK(box.member(0).name() == "box.low");
    std::vector<double> seen;
    for (int k = 0; k < 40; ++k) {
      mind.step();
      seen.push_back(mind.memory("out").get<double>());
    }
    return seen;
  };
  CHECK(run(1) == run(1));
  CHECK(run(1) != run(2));
}
