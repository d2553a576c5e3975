#include "mindgraph/schedule.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <queue>
#include <set>

namespace mindgraph {
namespace {
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS>;

/// A memory read through a container member counts as a read of the container.
std::string describe_cycle(const std::vector<CodeletNode>& nodes,
                           const std::vector<DependencyEdge>& edges,
                           const std::vector<std::size_t>& members) {
  const std::set<std::size_t> in(members.begin(), members.end());
  std::string text;
  for (const auto& e : edges) {
    if (!in.count(e.from) || !in.count(e.to)) continue;
    if (!text.empty()) text += ", ";
    text += fmt::format("'{}' writes '{}' read by '{}'", nodes[e.from].codelet->name(),
                        e.memory->name(), nodes[e.to].codelet->name());
  }
  return text;
}
}  // namespace

std::vector<DependencyEdge> dependency_edges(const std::vector<CodeletNode>& nodes) {
  // Who reads each memory, in codelet order (a current read before a previous-cycle read
  // of the same codelet, each once): the edges come out in the order of a pass over every
  // (writer, memory, reader), without its cost (quadratic in the codelets).
  struct Reader {
    std::size_t node;
    bool previous;
  };
  std::map<const Memory*, std::vector<Reader>> readers;
  const auto add = [&](const Memory* m, std::size_t r, bool previous) {
    auto& list = readers[m];
    for (auto it = list.rbegin(); it != list.rend() && it->node == r; ++it)
      if (it->previous == previous) return;  // the codelet reads it through two ports
    list.push_back({r, previous});
  };
  for (std::size_t r = 0; r < nodes.size(); ++r) {
    for (const Memory* m : nodes[r].reads) add(m, r, false);
    for (const Memory* m : nodes[r].previous_reads) add(m, r, true);
  }
  std::vector<DependencyEdge> edges;
  for (std::size_t w = 0; w < nodes.size(); ++w) {
    for (const Memory* m : nodes[w].writes) {
      const auto it = readers.find(m);
      if (it == readers.end()) continue;
      for (const Reader& reader : it->second) {
        if (reader.node == w) continue;  // a codelet reading what it writes: in place, no order
        if (reader.previous)
          edges.push_back({reader.node, w, m, true});
        else
          edges.push_back({w, reader.node, m, false});
      }
    }
  }
  return edges;
}

std::vector<std::size_t> run_order(const std::vector<CodeletNode>& nodes) {
  const auto edges = dependency_edges(nodes);
  Graph graph(nodes.size());
  for (const auto& e : edges) boost::add_edge(e.from, e.to, graph);

  // Kahn's algorithm, lowest declaration index first: a stable, readable order.
  std::vector<std::size_t> indegree(nodes.size());
  for (std::size_t v = 0; v < nodes.size(); ++v) indegree[v] = boost::in_degree(v, graph);
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
  for (std::size_t v = 0; v < nodes.size(); ++v)
    if (indegree[v] == 0) ready.push(v);
  std::vector<std::size_t> order;
  while (!ready.empty()) {
    const std::size_t v = ready.top();
    ready.pop();
    order.push_back(v);
    for (auto [it, end] = boost::out_edges(v, graph); it != end; ++it) {
      const std::size_t t = boost::target(*it, graph);
      if (--indegree[t] == 0) ready.push(t);
    }
  }
  if (order.size() == nodes.size()) return order;

  // A cycle: report each strongly connected component with more than one codelet.
  std::vector<int> component(nodes.size());
  const int count = boost::strong_components(graph, component.data());
  std::vector<std::vector<std::size_t>> members_of(static_cast<std::size_t>(count));
  for (std::size_t v = 0; v < nodes.size(); ++v)
    members_of[static_cast<std::size_t>(component[v])].push_back(v);
  std::vector<Diagnostic> problems;
  for (const auto& members : members_of) {
    if (members.size() < 2) continue;
    std::string names;
    for (std::size_t v : members) names += (names.empty() ? "'" : ", '") + nodes[v].codelet->name() + "'";
    problems.push_back(Diagnostic{
        nodes[members.front()].wiring.where,
        "dependency cycle between codelets " + names + ": " +
            describe_cycle(nodes, edges, members),
        {},
        "mark one of these reads as a previous-cycle read ({memory: NAME, previous: true})"});
  }
  throw InputError(std::move(problems));
}

std::string to_dot(const Mind& mind, const std::string& title) {
  const auto& nodes = mind.nodes();
  std::string out = fmt::format("digraph \"{}\" {{\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n", title);
  for (const auto& m : mind.memories())
    out += fmt::format("  \"m:{0}\" [label=\"{0}\\n{1}\", shape={2}];\n", m->name(),
                       m->type().name, m->is_container() ? "doubleoctagon" : "ellipse");
  for (const auto& n : nodes) {
    const Codelet& c = *n.codelet;
    out += fmt::format("  \"c:{0}\" [label=\"{0}\\n{1}\", shape=box, style=filled, fillcolor=\"#E8F1FA\"];\n",
                       c.name(), c.type_name());
    for (const Memory* m : n.reads) out += fmt::format("  \"m:{}\" -> \"c:{}\";\n", m->name(), c.name());
    for (const Memory* m : n.previous_reads)
      out += fmt::format("  \"m:{}\" -> \"c:{}\" [style=dashed, color=\"#D55E00\", label=\"previous\"];\n",
                         m->name(), c.name());
    for (const Memory* m : n.writes) out += fmt::format("  \"c:{}\" -> \"m:{}\";\n", c.name(), m->name());
    for (const Memory* m : n.broadcast)
      out += fmt::format("  \"m:{}\" -> \"c:{}\" [style=dotted, label=\"broadcast\"];\n", m->name(), c.name());
  }
  out += "}\n";
  return out;
}

}  // namespace mindgraph
