#pragma once
// The codelet library's registration: its codelet types (docs/codelets.md) and the memory
// types of the grid codelets (grid_position, station_distances, station_percept,
// feature_support). The grid world's types are the grid library's
// (mindgraph::grid::register_builtins).
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

void register_builtins(Registry& registry);

}  // namespace mindgraph::codelets
