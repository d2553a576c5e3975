// The grid library's registration: the grid world as a mindgraph world type ("grid") and
// its state as a memory type ("grid_state"). `world: {type: grid, ...}` in an
// architecture is checked against the grid's manifest (world_yaml.cpp), built into a
// GridWorldConfig and provided to the Mind, where the sensing and motor codelets find it.
#include <yaml-cpp/yaml.h>

#include <memory>

#include "mindgraph/grid/builtins.hpp"
#include "mindgraph/grid/grid_as_world.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/grid/world_yaml.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::grid {

void register_builtins(Registry& registry) {
  // grid_state's YAML form, field by field: what the live inspector and Python show.
  TypeInfo state = type_info_of<GridState>("grid_state");
  state.to_yaml = [](const Memory& m) {
    const GridState& g = m.get<GridState>();
    YAML::Node n(YAML::NodeType::Map);
    n["x"] = g.x;
    n["y"] = g.y;
    n["levels"] = yaml_first(g.level, g.need_count);
    n["station"] = g.station;
    n["step"] = g.step;
    n["dead"] = g.dead;
    n["last_action"] = g.last_action;
    return n;
  };
  registry.add_memory_type_info(std::move(state));
  registry.add_world_type(WorldType{
      "grid", "The motivational model's grid world: stations, needs, metabolism (docs/worlds.md)",
      [](Mind& mind, const WorldSection& section) {
        GridWorldConfig cfg = build_grid_world(section.values, section.problems);
        // A world with problems is not provided: its codelets would fail on it too.
        if (section.problems.empty()) {
          auto world = std::make_shared<GridWorldConfig>(std::move(cfg));
          // The same grid through the World interface, for the generic protocol and codelets
          // (architectures/generic/m1_grid.yaml); the grid's own codelets never touch it.
          mind.provide<World>(std::make_shared<GridAsWorld>(*world));
          mind.provide(std::move(world));
        }
      },
      [](const Mind& mind) {
        const auto* cfg = mind.find_service<GridWorldConfig>();
        return cfg ? to_yaml(*cfg) : YAML::Node();
      },
      std::make_shared<const WorldManifest>(grid_world_manifest())});
}

}  // namespace mindgraph::grid
