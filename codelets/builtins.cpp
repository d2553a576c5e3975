#include "mindgraph/codelets/builtins.hpp"

#include <yaml-cpp/yaml.h>

#include <string>

#include "builtin_codelets.inc"  // MINDGRAPH_BUILTIN_CODELETS (codelets/CMakeLists.txt)
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/world_yaml.hpp"

namespace mindgraph::codelets {

// Defined in the codelet files, one each.
#define MINDGRAPH_DECLARE_ADD(fn) void fn(Registry& registry);
MINDGRAPH_BUILTIN_CODELETS(MINDGRAPH_DECLARE_ADD)
#undef MINDGRAPH_DECLARE_ADD

namespace {
// A memory type whose value shows as the YAML mapping `form` makes (the live inspector's
// tables, Python's dicts).
template <class T, class Form>
void add_shown_type(Registry& registry, std::string name, Form form) {
  TypeInfo info = type_info_of<T>(std::move(name));
  info.to_yaml = [form](const Memory& m) { return form(m.get<T>()); };
  registry.add_memory_type_info(std::move(info));
}
}  // namespace

void register_builtins(Registry& registry) {
  // Memory types first: the codelets' manifests name them.
  add_shown_type<GridPosition>(registry, "grid_position", [](const GridPosition& p) {
    YAML::Node n(YAML::NodeType::Map);
    n["x"] = p.x;
    n["y"] = p.y;
    return n;
  });
  add_shown_type<StationDistances>(registry, "station_distances", [](const StationDistances& d) {
    YAML::Node n(YAML::NodeType::Map);
    n["distance"] = grid::yaml_first(d.distance, d.count);
    return n;
  });
  add_shown_type<StationPercept>(registry, "station_percept", [](const StationPercept& p) {
    YAML::Node n(YAML::NodeType::Map);
    n["inside"] = p.inside;
    n["nearest"] = p.nearest;
    n["min_dist"] = p.min_dist;
    n["up"] = p.up;
    n["down"] = p.down;
    n["left"] = p.left;
    n["right"] = p.right;
    n["sees"] = grid::yaml_first(p.sees, p.count);
    return n;
  });
  add_shown_type<FeatureSupport>(registry, "feature_support", [](const FeatureSupport& f) {
    YAML::Node n(YAML::NodeType::Map);
    n["count"] = f.count;
    n["index"] = grid::yaml_first(f.index, f.count);
    return n;
  });
#define MINDGRAPH_CALL_ADD(fn) fn(registry);
  MINDGRAPH_BUILTIN_CODELETS(MINDGRAPH_CALL_ADD)
#undef MINDGRAPH_CALL_ADD
}

}  // namespace mindgraph::codelets
