// The features codelet, fed by the sensing and perception codelets, writes exactly
// grid::fill() of the world state (the definition the weight files follow), in both
// layouts of docs/model.md (50 features; 46 without See bits) and both distance readings.
#include <catch2/catch.hpp>

#include "agent_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/grid/features.hpp"

using namespace mindgraph;

namespace {
void check_layout(const std::vector<std::string>& overrides, grid::FeatureLayout layout,
                  int expected_size) {
  const Architecture arch =
      load_architecture(testing::source_path("architectures/m2.yaml"), overrides);
  auto mind = build_mind(arch, 1);
  const auto& world = *mind->find_service<grid::GridWorldConfig>();
  auto& state = mind->memory("world").mutable_ref<grid::GridState>();
  const auto& features = mind->memory("features").get<Vector>();
  REQUIRE(layout.size(world) == expected_size);
  REQUIRE(features.size() == expected_size);
  std::vector<double> expected(static_cast<std::size_t>(expected_size));
  for (int x = 0; x < world.width; ++x) {
    for (int y = 0; y < world.height; ++y) {
      grid::place(world, state, x, y, {static_cast<double>((x * 7 + y) % 51), 0, 0, 0});
      mind->memory("world").touch();
      mind->settle(mind->memory("world"));
      grid::fill(layout, world, state, expected.data());
      for (int i = 0; i < expected_size; ++i) {
        INFO("cell (" << x << ", " << y << ") feature " << i);
        REQUIRE(features[i] == expected[static_cast<std::size_t>(i)]);
      }
    }
  }
}
}  // namespace

TEST_CASE("features codelet matches grid::fill with 50 features", "[agent]") {
  check_layout({}, grid::FeatureLayout{}, 50);
}

TEST_CASE("features codelet matches grid::fill without See bits (46)", "[agent]") {
  grid::FeatureLayout layout;
  layout.see = false;
  check_layout({"codelets.features.params.see=false"}, layout, 46);
}

TEST_CASE("features codelet matches grid::fill with Manhattan distance and |D|", "[agent]") {
  grid::FeatureLayout layout;
  layout.absolute_drive = true;
  check_layout({"world.distance=manhattan", "codelets.features.params.drive_mode=absolute"},
               layout, 50);
}
