#pragma once
// The experiment library's registration: the protocol `episodic`, which drives any world
// (docs/protocols.md), and the sections it owns (record, run: docs/yaml-reference.md). The
// grid's protocols (grid_episodic, multi_agent) are the grid protocols library's
// (mindgraph/experiment/standard_library.hpp); this library knows no world.
#include "mindgraph/program_registry.hpp"

namespace mindgraph::experiment {

void register_builtins(Registry& registry);

}  // namespace mindgraph::experiment
