#pragma once
// The architecture's data flow as Graphviz DOT (`mindgraph graph`), and its layout by
// Graphviz's `dot` for the live page (the same picture: the page draws dot's positions).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mindgraph {
class Mind;
struct Architecture;
struct CodeletNode;
}  // namespace mindgraph

namespace mindgraph::live {

/// A codelet's groups as the pictures show them: its own, or, when it has none, those a
/// parent file gave the codelet of that name. A type swap in `extends` replaces a codelet
/// whole (docs/yaml-reference.md), its `group:` with it (M2's reward codelet); the
/// pictures keep it in its parent's group. Only the pictures: the mind is as loaded.
std::vector<std::string> display_groups(const Architecture& arch, const CodeletNode& node);

/// DOT text: codelets numbered in run order, clustered by group, memories with their only
/// writer, edges labelled with the codelet's port (dashed: previous cycle; dotted:
/// broadcast; purple: a parameter fed by a memory). `heading`: the title (default: the
/// architecture's name). Node ids are "c:NAME" and "m:NAME". `for_page`: the live page's
/// variant, the same graph without the title and legend (the page has its own) and with
/// room on each node for a line of live values.
std::string readable_dot(const Mind& mind, const Architecture& arch, const std::string& heading,
                         bool for_page = false);

/// `dot -Tjson0` run over `dot_text` and read back as the page's layout (points, y down):
/// {"width", "height", "nodes": {"c:NAME": {"x", "y", "w", "h"}}, "clusters": [{"label",
/// "x", "y", "w", "h"}], "edges": [{"from", "to", "label", "path", "lx", "ly"}]}; null when
/// `dot` cannot be run (not installed: the page lays the graph out itself), and `why` says
/// why.
nlohmann::ordered_json dot_layout(const std::string& dot_text, std::string& why);

}  // namespace mindgraph::live
