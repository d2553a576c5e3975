#pragma once
// Hull's drive (docs/model.md section 5): the drive D that a need gives rise to, and the need
// it is computed for. Written once: drive.homeostatic, drive.need and the fused benchmark
// loop call these. The homeostatic level is the world's (its need's `homeostasis`), never a
// second copy, so `--set world.energy.homeostasis=25` moves the drive, the features and the
// test phase's start together.
#include <string>
#include <string_view>

#include "mindgraph/grid/world.hpp"

namespace mindgraph::motivation {

/// D = level - homeostasis: negative below the homeostatic level, positive above (docs/model.md's
/// survival drive D1 = S_b - 30).
inline double drive(double level, double homeostasis) { return level - homeostasis; }

/// The index of the need called `name` in world.needs; an empty name is the first need.
/// Throws std::invalid_argument naming the world's needs when there is none of that name.
int need_index(const grid::GridWorldConfig& world, std::string_view name);

}  // namespace mindgraph::motivation
