// The grid library's registration: the grid world as a mindgraph world type ("grid") and
// its state as a memory type ("grid_state"). `world: {type: grid, ...}` in an
// architecture is checked against the grid's manifest (world_yaml.cpp), built into a
// GridWorldConfig and provided to the Mind, where the sensing and motor codelets find it.
#include <yaml-cpp/yaml.h>

#include <memory>

#include "mindgraph/grid/builtins.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/grid/world_yaml.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::grid {

void register_builtins(Registry& registry) {
  registry.add_memory_type<GridState>("grid_state");
  registry.add_world_type(WorldType{
      "grid", "The motivational model's grid world: stations, needs, metabolism (docs/worlds.md)",
      [](Mind& mind, const WorldSection& section) {
        GridWorldConfig cfg = build_grid_world(section.values, section.problems);
        // A world with problems is not provided: its codelets would fail on it too.
        if (section.problems.empty())
          mind.provide(std::make_shared<GridWorldConfig>(std::move(cfg)));
      },
      [](const Mind& mind) {
        const auto* cfg = mind.find_service<GridWorldConfig>();
        return cfg ? to_yaml(*cfg) : YAML::Node();
      },
      std::make_shared<const WorldManifest>(grid_world_manifest())});
}

}  // namespace mindgraph::grid
