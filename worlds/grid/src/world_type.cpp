// The grid world as a mindgraph world type ("grid") and its state as a memory type
// ("grid_state"): `world: {type: grid, ...}` in an architecture parses the section and
// provides the GridWorldConfig to the Mind, where the sensing and motor codelets find it.
#include <yaml-cpp/yaml.h>

#include "mindgraph/grid/world.hpp"
#include "mindgraph/grid/world_yaml.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph::grid {
namespace {

MINDGRAPH_REGISTER_TYPE(GridState, "grid_state");

const bool registered = [] {
  WorldRegistry::global().add(WorldType{
      "grid",
      "The motivational model's grid world: stations, needs, metabolism (docs/worlds.md)",
      [](Mind& mind, const YAML::Node& section, const std::string& file) {
        mind.provide(std::make_shared<GridWorldConfig>(parse_grid_world(section, file)));
      },
      [](const Mind& mind) {
        const auto* cfg = mind.find_service<GridWorldConfig>();
        return cfg ? to_yaml(*cfg) : YAML::Node();
      }});
  return true;
}();

}  // namespace
}  // namespace mindgraph::grid
