// learning.tile_features (tile coding, CMAC): which tiles are active for given values, the
// shifted tilings, the blocks of vector2.., the separate entries and the bias, the support
// (ascending, the active features only), values outside the box in the edge tiles, and the
// parameter errors.
#include <catch2/catch.hpp>
#include <string>

#include "../loader/loader_helpers.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/mind.hpp"

namespace {

std::string tile_file(const std::string& params, const std::string& inputs) {
  return "name: tiles\nmemories:\n"
         "  x: {type: vector, external: true, initial: [0.5, 0.5]}\n"
         "  y: {type: vector, external: true, initial: [0.5, 0.5]}\n"
         "  rays: {type: vector, external: true, initial: [0, 0, 0]}\n"
         "  features: vector\n  support: feature_support\n"
         "codelets:\n  tiles:\n    type: learning.tile_features\n    params: " +
         params + "\n    inputs: " + inputs +
         "\n    outputs: {features: features, support: support}\n";
}

void set_vector(mindgraph::Mind& mind, const char* name, std::vector<double> v) {
  auto& m = static_cast<mindgraph::MemoryOf<mindgraph::Vector>&>(mind.memory(name));
  for (std::size_t i = 0; i < v.size(); ++i) m.value[static_cast<Eigen::Index>(i)] = v[i];
  m.touch();
}

/// The active features after one cycle with these values.
std::vector<int> tiles_active(mindgraph::Mind& mind) {
  mind.step();
  const auto& f = static_cast<mindgraph::MemoryOf<mindgraph::Vector>&>(mind.memory("features"));
  const auto& s = static_cast<mindgraph::MemoryOf<mindgraph::codelets::FeatureSupport>&>(
      mind.memory("support"));
  std::vector<int> active;
  for (Eigen::Index i = 0; i < f.value.size(); ++i)
    if (f.value[i] != 0.0) {
      CHECK(f.value[i] == 1.0);
      active.push_back(static_cast<int>(i));
    }
  CHECK(std::vector<int>(s.value.index.begin(), s.value.index.begin() + s.value.count) == active);
  return active;
}

}  // namespace

TEST_CASE("tile features: one tiling, the tile of each value, the bias last", "[learning][tiles]") {
  const std::string dir = loader_test::scratch_dir("tiles_one");
  const auto arch = mindgraph::load_architecture(loader_test::write_file(
      dir, "tiles.yaml", tile_file("{tiles: [4, 2], tilings: 1, bias: true}", "{vector: x}")));
  auto mind = mindgraph::build_mind(arch, 1);
  // 4 x 2 tiles, x first (stride 1), then the bias: 9 features.
  set_vector(*mind, "x", {0.6, 0.2});  // tile 2 of 4, tile 0 of 2
  CHECK(tiles_active(*mind) == std::vector<int>{2, 8});
  set_vector(*mind, "x", {1.0, 0.9});  // the upper edge counts in the last tile
  CHECK(tiles_active(*mind) == std::vector<int>{3 + 4 * 1, 8});
  set_vector(*mind, "x", {-5.0, 7.0});  // outside the box: the edge tiles
  CHECK(tiles_active(*mind) == std::vector<int>{0 + 4 * 1, 8});
}

TEST_CASE("tile features: shifted tilings, blocks per vector, separate entries",
          "[learning][tiles]") {
  const std::string dir = loader_test::scratch_dir("tiles_two");
  const auto arch = mindgraph::load_architecture(
      loader_test::write_file(dir, "tiles.yaml",
                              tile_file("{tiles: [2], tilings: 2, separate_tiles: 4, bias: false}",
                                        "{vector: x, vector2: y, separate: rays}")));
  auto mind = mindgraph::build_mind(arch, 1);
  // Each tiling has (2 + 1) x (2 + 1) = 9 cells; two tilings a block (18), two blocks (36);
  // then 3 rays x 4 bands (12): 48 features, 2 + 2 + 3 active.
  set_vector(*mind, "x", {0.3, 0.8});  // tiling 0: cells 0, 1 -> 0 + 3; tiling 1 (+0.5): 1, 2
  set_vector(*mind, "y", {0.0, 0.0});  // tiling 0: 0; tiling 1: cell 0 + 0.5 -> 0
  set_vector(*mind, "rays", {0.0, 0.5, 1.0});
  CHECK(tiles_active(*mind) ==
        std::vector<int>{3, 9 + 1 + 3 * 2, 18 + 0, 18 + 9 + 0, 36 + 0, 36 + 4 + 2, 36 + 8 + 3});
  const auto& f = static_cast<mindgraph::MemoryOf<mindgraph::Vector>&>(mind->memory("features"));
  CHECK(f.value.size() == 48);
}

TEST_CASE("tile features: wrong parameter lengths and bounds are load errors",
          "[learning][tiles]") {
  const std::string dir = loader_test::scratch_dir("tiles_bad");
  const auto file = loader_test::write_file(
      dir, "tiles.yaml",
      tile_file("{low: [0, 0, 0], high: [1, 0], tiles: [4, 99]}", "{vector: x}"));
  std::string all;
  for (const auto& d : mindgraph::validate_architecture(file)) all += d.str() + "\n";
  INFO(all);
  CHECK_THAT(all, Catch::Contains("3 values for a vector of 2 entries; expected 1 or 2 values "
                                  "(one per entry of 'x')"));
}
