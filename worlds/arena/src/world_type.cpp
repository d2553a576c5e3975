// The arena library's registration (builtins.hpp): the world type `arena`, provided to the
// Mind both as the World interface (the episodic protocol, motor.world, sensing.observation,
// sensing.need) and as ArenaWorld (the arena's own codelets), and its codelets.
#include <memory>

#include "mindgraph/arena/builtins.hpp"
#include "mindgraph/arena/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::arena {

void add_rays_sensor(Registry& registry);
void add_resource_sensor(Registry& registry);
void add_arena_liking(Registry& registry);
void add_pose_sensor(Registry& registry);

void register_builtins(Registry& registry) {
  registry.add_world_type(
      WorldType{"arena",
                "A differential-drive robot in a continuous 2D arena: walls, obstacles, resource "
                "patches, several needs (docs/arena.md)",
                [](Mind& mind, const WorldSection& section) {
                  ArenaConfig config = build_arena(section.values, section.problems);
                  if (!section.problems.empty()) return;  // no world when any key is wrong
                  auto world = std::make_shared<ArenaWorld>(std::move(config));
                  mind.provide<World>(world);
                  mind.provide<ArenaWorld>(world);
                },
                [](const Mind& mind) {
                  const auto* world = mind.find_service<ArenaWorld>();
                  return world != nullptr ? to_yaml(world->config()) : YAML::Node();
                },
                std::make_shared<const WorldManifest>(arena_manifest())});
  add_rays_sensor(registry);
  add_resource_sensor(registry);
  add_arena_liking(registry);
  add_pose_sensor(registry);
}

}  // namespace mindgraph::arena
