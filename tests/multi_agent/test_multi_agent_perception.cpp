// perception.agents' feature block and learning.concat_features (docs/multi-agent.md): the
// other agents within the field of view, the direction bits toward the nearest, a shared
// cell, the held stations in view; the block appended to the learner's features.
#include <catch2/catch.hpp>

#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/world.hpp"
#include "multi_agent_helpers.hpp"

using namespace mindgraph;
using namespace mindgraph::testing;

namespace {
// A mind with only the agent perception, fed by a world state the test writes.
struct Probe {
  std::unique_ptr<Mind> mind;
  MemoryOf<grid::GridState>* world = nullptr;
  const Vector* block = nullptr;
  explicit Probe(const std::filesystem::path& dir) {
    write_file(dir / "probe.yaml", R"(name: PROBE
world: {type: grid, preset: different, metabolism: regular, field_of_view: 6}
memories:
  world: {type: grid_state, external: true}
  block: vector
codelets:
  agents: {type: perception.agents, inputs: {world: world}, outputs: {block: block}}
)");
    mind = build_mind(load_architecture((dir / "probe.yaml").string()), 1);
    world = &static_cast<MemoryOf<grid::GridState>&>(mind->memory("world"));
    block = &static_cast<MemoryOf<Vector>&>(mind->memory("block")).value;
  }
  Vector see(int x, int y, std::initializer_list<std::pair<int, int>> others,
             std::uint32_t occupied = 0) {
    grid::GridState& s = world->value;
    s = grid::GridState{};
    s.x = x;
    s.y = y;
    s.occupied = occupied;
    for (const auto& [ox, oy] : others) {
      s.other_x[static_cast<std::size_t>(s.others)] = static_cast<std::int16_t>(ox);
      s.other_y[static_cast<std::size_t>(s.others)] = static_cast<std::int16_t>(oy);
      ++s.others;
    }
    world->touch();
    mind->step();
    return *block;
  }
};
Vector expect(std::initializer_list<double> v) {
  Vector out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) out[i++] = d;
  return out;
}
}  // namespace

TEST_CASE("perception.agents: nobody in view is an all-zero block", "[multi_agent]") {
  Probe p(ma_scratch("ma_perception_none"));
  CHECK(p.see(5, 5, {}).size() == 10);  // 6 + 4 stations
  CHECK(p.see(5, 5, {}) == Vector::Zero(10));
  CHECK(p.see(0, 0, {{19, 19}}) == Vector::Zero(10));  // beyond the field of view (6)
}

TEST_CASE("perception.agents: the nearest agent in view, its direction, a shared cell",
          "[multi_agent]") {
  Probe p(ma_scratch("ma_perception_dir"));
  // seen, up, down, left, right, same cell, then A, B, C, D held-and-seen.
  CHECK(p.see(5, 5, {{8, 9}}) == expect({1, 1, 0, 0, 1, 0, 0, 0, 0, 0}));
  CHECK(p.see(5, 5, {{2, 3}}) == expect({1, 0, 1, 1, 0, 0, 0, 0, 0, 0}));
  // Two in view: the nearer one (distance 1 at x 4) gives the direction.
  CHECK(p.see(5, 5, {{9, 5}, {4, 5}}) == expect({1, 0, 0, 1, 0, 0, 0, 0, 0, 0}));
  // On our cell: seen, no direction, same cell.
  CHECK(p.see(5, 5, {{5, 5}}) == expect({1, 0, 0, 0, 0, 1, 0, 0, 0, 0}));
}

TEST_CASE("perception.agents: held stations count only when in view", "[multi_agent]") {
  Probe p(ma_scratch("ma_perception_held"));
  // At (5, 3), next to A (x 4..5, y 2..3, distance 0); B's centre (13.5, 4.5) is 8.6 away.
  const std::uint32_t a_and_b = (1u << 0) | (1u << 1);
  CHECK(p.see(5, 3, {}, a_and_b) == expect({0, 0, 0, 0, 0, 0, 1, 0, 0, 0}));
  // From (12, 4), B is in view and A (distance 7.6) is not.
  CHECK(p.see(12, 4, {}, a_and_b) == expect({0, 0, 0, 0, 0, 0, 0, 1, 0, 0}));
}

TEST_CASE("learning.concat_features: the block follows the base features, with its support",
          "[multi_agent]") {
  const Architecture arch = load_architecture(std::string(MINDGRAPH_SOURCE_DIR) +
                                              "/architectures/multi_agent/m1_social.yaml");
  auto mind = build_mind(arch, 3);
  const auto& base = static_cast<MemoryOf<Vector>&>(mind->memory("base_features")).value;
  const auto& block = static_cast<MemoryOf<Vector>&>(mind->memory("agent_block")).value;
  const auto& all = static_cast<MemoryOf<Vector>&>(mind->memory("features")).value;
  const auto& support =
      static_cast<MemoryOf<codelets::FeatureSupport>&>(mind->memory("support")).value;
  const auto& weights = static_cast<MemoryOf<Matrix>&>(mind->memory("weights")).value;
  CHECK(base.size() == 50);
  CHECK(block.size() == 10);
  CHECK(all.size() == 60);
  CHECK(weights.cols() == 60);  // the learner sized its weights from the joined vector
  auto& world = static_cast<MemoryOf<grid::GridState>&>(mind->memory("world"));
  grid::place_at_homeostasis(*mind->find_service<grid::GridWorldConfig>(), world.value, 12, 4);
  world.value.others = 1;
  world.value.other_x[0] = 14;
  world.value.other_y[0] = 4;
  world.value.occupied = 1u << 1;  // B held by the other agent
  world.touch();
  mind->settle(world);
  CHECK(all.head(50) == base);
  CHECK(all.tail(10) == block);
  CHECK(block == expect({1, 0, 0, 0, 1, 0, 0, 1, 0, 0}));
  // The support lists exactly the non-zero entries, in order, the block's after the base's.
  std::vector<int> nonzero;
  for (int i = 0; i < 60; ++i)
    if (all[i] != 0) nonzero.push_back(i);
  CHECK(std::vector<int>(support.index.begin(), support.index.begin() + support.count) == nonzero);
  CHECK(nonzero.back() == 57);  // B's held bit: 50 + 6 + 1
}

TEST_CASE("learning.concat_features: built before its inputs exist is an error naming why",
          "[multi_agent]") {
  const auto dir = ma_scratch("ma_concat_order");
  write_file(dir / "bad.yaml", R"(name: BAD
memories:
  a: {type: vector, external: true}
  b: {type: vector, external: true}
  f: vector
codelets:
  join: {type: learning.concat_features, inputs: {base: a, block: b}, outputs: {features: f}}
)");
  const Architecture arch = load_architecture((dir / "bad.yaml").string());
  CHECK_THROWS_WITH(build_mind(arch, 1),
                    Catch::Contains("declare the codelets that write them before it"));
}
