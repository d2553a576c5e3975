#pragma once
// The arena library's registration: the world type `arena` (its manifest, install, describe)
// and its codelets: sensing.arena_rays, sensing.arena_resources, liking.arena_pleasure.
#include <yaml-cpp/yaml.h>

#include "mindgraph/arena/config.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/world_manifest.hpp"

namespace mindgraph::arena {

void register_builtins(Registry& registry);

/// The `world: {type: arena}` section's keys (docs/worlds.md).
WorldManifest arena_manifest();
/// The checked section as a config; the rules between keys add their problems.
ArenaConfig build_arena(const WorldRecord& values, Diagnostics& problems);
/// The resolved config as YAML, for run.json.
YAML::Node to_yaml(const ArenaConfig& c);

}  // namespace mindgraph::arena
