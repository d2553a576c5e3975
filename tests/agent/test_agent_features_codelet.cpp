// The features codelet, fed by the sensing, perception and drive codelets, writes exactly
// learning::features_of() of the world state (the definition the weight files follow, whose
// values tests/learning/test_learning_features.cpp checks against docs/model.md section 7),
// cell after cell (the one-hot 1s moving), in both layouts of docs/model.md (50 features; 46
// without See bits) and both distance readings.
#include <catch2/catch.hpp>

#include "agent_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/learning/features.hpp"

using namespace mindgraph;

namespace {
void check_layout(const std::vector<std::string>& overrides, learning::FeatureLayout layout,
                  int expected_size) {
  const Architecture arch =
      load_architecture(testing::source_path("architectures/m2.yaml"), overrides);
  auto mind = build_mind(arch, 1);
  const auto& world = *mind->find_service<grid::GridWorldConfig>();
  auto& state = mind->memory("world").mutable_ref<grid::GridState>();
  const auto& features = mind->memory("features").get<Vector>();
  REQUIRE(layout.size(world) == expected_size);
  REQUIRE(features.size() == expected_size);
  for (int x = 0; x < world.width; ++x) {
    for (int y = 0; y < world.height; ++y) {
      grid::place(world, state, x, y, {static_cast<double>((x * 7 + y) % 51), 0, 0, 0});
      mind->memory("world").touch();
      mind->settle(mind->memory("world"));
      const std::vector<double> expected = learning::features_of(layout, world, state);
      for (int i = 0; i < expected_size; ++i) {
        INFO("cell (" << x << ", " << y << ") feature " << i);
        REQUIRE(features[i] == expected[static_cast<std::size_t>(i)]);
      }
    }
  }
}
}  // namespace

TEST_CASE("features codelet matches learning::features_of with 50 features", "[agent]") {
  check_layout({}, learning::FeatureLayout{}, 50);
}

TEST_CASE("features codelet matches learning::features_of without See bits (46)", "[agent]") {
  learning::FeatureLayout layout;
  layout.see = false;
  check_layout({"codelets.features.params.see=false"}, layout, 46);
}

TEST_CASE("features codelet matches learning::features_of with Manhattan distance and |D|",
          "[agent]") {
  learning::FeatureLayout layout;
  layout.absolute_drive = true;
  check_layout({"world.distance=manhattan", "codelets.features.params.drive_mode=absolute"},
               layout, 50);
}
