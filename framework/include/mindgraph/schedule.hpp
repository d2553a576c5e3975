#pragma once
// The data-dependency graph of a Mind (Boost.Graph) and the run order derived from it.
// A writer runs before the current-cycle readers of its memory; a previous-cycle reader
// runs before the writer (so it still sees last cycle's value). Among codelets the graph
// leaves unordered, the order of declaration decides, so the order is stable and readable.
#include <string>
#include <vector>

#include "mindgraph/mind.hpp"

namespace mindgraph {

struct DependencyEdge {
  std::size_t from, to;  // indices into Mind::nodes()
  const Memory* memory;
  bool feedback;  // from a previous-cycle read
};

/// All ordering edges of the mind's codelets.
std::vector<DependencyEdge> dependency_edges(const std::vector<CodeletNode>& nodes);

/// Indices into nodes, in run order. Throws InputError naming the codelets and memories of
/// a cycle (and the file/line of the first codelet in it) when there is one.
std::vector<std::size_t> run_order(const std::vector<CodeletNode>& nodes);

/// Graphviz DOT: codelets (boxes), memories (ellipses; containers double), read and
/// write edges, previous-cycle reads dashed and labelled "previous".
std::string to_dot(const Mind& mind, const std::string& title);

}  // namespace mindgraph
