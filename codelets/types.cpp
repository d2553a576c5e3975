// Registers the memory types of the grid codelets ("grid_position", "station_distances",
// "station_percept", "feature_support") and anchors the library.
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/registry.hpp"

namespace mindgraph::codelets {

MINDGRAPH_REGISTER_TYPE(GridPosition, "grid_position");
MINDGRAPH_REGISTER_TYPE(StationDistances, "station_distances");
MINDGRAPH_REGISTER_TYPE(StationPercept, "station_percept");
MINDGRAPH_REGISTER_TYPE(FeatureSupport, "feature_support");

int builtin_codelet_count() {
  int n = 0;
  for (const auto* type : CodeletRegistry::global().all())
    if (type->origin == "builtin") ++n;
  return n;
}

}  // namespace mindgraph::codelets
