#pragma once
// The grid library's registration: the world type `grid` and the memory type `grid_state`.
#include "mindgraph/program_registry.hpp"

namespace mindgraph::grid {

void register_builtins(Registry& registry);

}  // namespace mindgraph::grid
