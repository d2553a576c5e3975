#pragma once
// Hull's drive (docs/model.md section 5) and the grid need it is computed for. The drive's maths
// (motivation.hpp: D = level - homeostasis, with priority, urgency and distortion) are written
// once: drive.homeostatic, drive.need, drive.world_need, drive.motivational and the fused
// benchmark loop call them. The homeostatic level is the world's (its need's `homeostasis`), never
// a second copy, so `--set world.energy.homeostasis=25` moves the drive, the features and the test
// phase's start together.
#include <string>
#include <string_view>

#include "mindgraph/codelets/drive/motivation.hpp"
#include "mindgraph/grid/world.hpp"

namespace mindgraph::motivation {

/// The index of the need called `name` in world.needs; an empty name is the first need.
/// Throws std::invalid_argument naming the world's needs when there is none of that name.
int need_index(const grid::GridWorldConfig& world, std::string_view name);

}  // namespace mindgraph::motivation
