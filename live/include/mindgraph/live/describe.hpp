#pragma once
// GET /api/architecture: what the page draws, from the built mind (the same facts
// `mindgraph graph` uses): codelets grouped by role, in run order, memories, labelled
// edges, the world's layout, the recorded values, and the layout of a frame's `values`.
#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mindgraph {
class Memory;
class Mind;
struct Architecture;
}  // namespace mindgraph
namespace mindgraph::experiment {
class Experiment;
}

namespace mindgraph::live {

/// A memory whose value a frame carries: double, int, bool (one number) or a vector (its
/// elements, sized when the layout is made).
struct ValueSlot {
  enum class Kind { Double, Int, Bool, Vector } kind;
  const Memory* memory;
  std::size_t offset, size;
};
/// The memories a frame carries, in the mind's order.
std::vector<ValueSlot> value_layout(const Mind& mind);

/// The JSON of /api/architecture for a built mind; `world` is the protocol's
/// (Protocol::describe_world: null when none).
nlohmann::ordered_json describe(const Architecture& arch, const Mind& mind,
                                const nlohmann::ordered_json& world,
                                const std::vector<std::string>& recorded,
                                const std::map<std::string, std::string>& bindings);
/// The same for an experiment (its protocol's world, bindings and recorder), with
/// `layout`: `mindgraph graph`'s picture laid out by Graphviz's dot (graph_dot.hpp; null
/// and `layout_error` when dot cannot be run).
nlohmann::ordered_json describe(const experiment::Experiment& exp, bool with_layout = true);

}  // namespace mindgraph::live
