#pragma once
// Building a mind over a world the program provides (Python's mg.GymWorld) rather than
// one its file's `world:` section installs.
#include <cstdint>
#include <memory>

#include "mindgraph/architecture.hpp"

namespace mindgraph {

class World;

/// build_mind with a world the program provides: `world` is given to the Mind
/// (`provide<World>`) before the file's world section is read and before any codelet is
/// built. The file then has no `world:` section or `world: {type: external}` (the
/// registered world type that stands for it); a file that names another world type is an
/// error at its `world.type`. A null `world` is build_mind(arch, seed).
std::unique_ptr<Mind> build_mind(const Architecture& arch, std::uint64_t seed,
                                 std::shared_ptr<World> world);

}  // namespace mindgraph
