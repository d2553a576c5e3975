#include "mindgraph/codelets/builtins.hpp"

#include "builtin_codelets.inc"  // MINDGRAPH_BUILTIN_CODELETS (codelets/CMakeLists.txt)
#include "mindgraph/codelets/percepts.hpp"

namespace mindgraph::codelets {

// Defined in the codelet files, one each.
#define MINDGRAPH_DECLARE_ADD(fn) void fn(Registry& registry);
MINDGRAPH_BUILTIN_CODELETS(MINDGRAPH_DECLARE_ADD)
#undef MINDGRAPH_DECLARE_ADD

void register_builtins(Registry& registry) {
  // Memory types first: the codelets' manifests name them.
  registry.add_memory_type<GridPosition>("grid_position");
  registry.add_memory_type<StationDistances>("station_distances");
  registry.add_memory_type<StationPercept>("station_percept");
  registry.add_memory_type<FeatureSupport>("feature_support");
#define MINDGRAPH_CALL_ADD(fn) fn(registry);
  MINDGRAPH_BUILTIN_CODELETS(MINDGRAPH_CALL_ADD)
#undef MINDGRAPH_CALL_ADD
}

}  // namespace mindgraph::codelets
