// `mindgraph graph`'s picture (moved here from cli/commands/graph.cpp so that the live page
// draws the same one): the DOT text, and its layout by Graphviz's `dot` read back as JSON.
//
//  - codelets are boxes numbered in run order ("3. battery_sensor"), clustered by group;
//  - memories are ellipses (containers: double octagons), drawn inside the cluster of
//    their only writer, so each group reads as "these codelets and what they produce";
//  - every edge is labelled with the codelet's port (the memory's name is on its node);
//  - a previous-cycle read is dashed and does not constrain the layout, so the picture
//    runs top to bottom in run order and the feedback edges point back up;
//  - a parameter fed by a memory is a purple edge labelled "PARAM (parameter)";
//  - an output no codelet reads is flagged: orange when the run protocol reads it
//    (run.bindings), red when nothing does (often a leftover).
#include "mindgraph/live/graph_dot.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "mindgraph/architecture.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/schedule.hpp"

namespace mindgraph::live {
namespace {
/// A DOT string literal; a newline in `s` becomes a line break of the label.
std::string dot_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string codelet_id(const Codelet& c) { return dot_string("c:" + c.name()); }
std::string memory_id(const std::string& name) { return dot_string("m:" + name); }

/// Memories the run protocol reads (the values of run.bindings): their being unread by
/// codelets is by design.
std::set<std::string> protocol_reads(const Architecture& arch) {
  std::set<std::string> names;
  if (!arch.run.IsMap()) return names;
  // By iteration: a const node's operator[] gives an invalid node for a missing key (a
  // multi-agent file's run: has no bindings; `graph` failed on it with "invalid node").
  for (const auto& kv : arch.run) {
    if (!kv.first.IsScalar() || kv.first.Scalar() != "bindings" || !kv.second.IsMap()) continue;
    for (const auto& b : kv.second)
      if (b.second.IsScalar()) names.insert(b.second.Scalar());
  }
  return names;
}

struct MemoryInfo {
  const Memory* memory = nullptr;
  std::vector<std::size_t> writers;  // node indices
  bool read = false;                 // by a codelet: current, previous-cycle or broadcast
};

/// Runs `dot -Tjson0` with `input` on its standard input; its standard output, or nullopt
/// (why says why).
std::optional<std::string> run_dot_json(const std::string& input, std::string& why) {
  int in[2], out[2];
  if (pipe(in) != 0) {
    why = std::string("pipe: ") + std::strerror(errno);
    return std::nullopt;
  }
  if (pipe(out) != 0) {
    why = std::string("pipe: ") + std::strerror(errno);
    close(in[0]);
    close(in[1]);
    return std::nullopt;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    why = std::string("fork: ") + std::strerror(errno);
    for (int fd : {in[0], in[1], out[0], out[1]}) close(fd);
    return std::nullopt;
  }
  if (pid == 0) {
    dup2(in[0], STDIN_FILENO);
    dup2(out[1], STDOUT_FILENO);
    for (int fd : {in[0], in[1], out[0], out[1]}) close(fd);
    execlp("dot", "dot", "-Tjson0", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  // dot reads its whole input before it writes: write all, then read all.
  std::size_t done = 0;
  while (done < input.size()) {
    const ssize_t n = write(in[1], input.data() + done, input.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  close(in[1]);
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = read(out[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  close(out[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      why = std::string("waitpid: ") + std::strerror(errno);
      return std::nullopt;
    }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    why = "Graphviz's `dot` was not found on PATH (apt-get install graphviz)";
    return std::nullopt;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    why = "dot -Tjson0 failed";
    return std::nullopt;
  }
  return text;
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::string t = text;
  for (char& c : t)
    if (c == ',') c = ' ';
  std::istringstream in(t);
  for (double x; in >> x;) v.push_back(x);
  return v;
}
}  // namespace

std::vector<std::string> display_groups(const Architecture& arch, const CodeletNode& node) {
  if (!node.wiring.groups.empty()) return node.wiring.groups;
  const std::string& name = node.codelet->name();
  for (std::size_t i = 1; i < arch.files.size(); ++i) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(arch.files[i], ec)) continue;
    // The loader has read these files already: they parse.
    const YAML::Node doc = YAML::LoadFile(arch.files[i]);
    // By iteration: a const node's operator[] gives an invalid node for a missing key.
    const auto child = [](const YAML::Node& map, const std::string& key) {
      if (map.IsMap())
        for (const auto& kv : map)
          if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;
      return YAML::Node();
    };
    const YAML::Node c = child(child(doc, "codelets"), name);
    std::vector<std::string> out;
    if (const YAML::Node g = child(c, "group"); g.IsScalar()) out.push_back(g.Scalar());
    if (const YAML::Node gs = child(c, "groups"); gs.IsSequence())
      for (const auto& g : gs)
        if (g.IsScalar()) out.push_back(g.Scalar());
    if (!out.empty()) return out;
  }
  return {};
}

/// `heading` names the graph in its title (default: the architecture's name).
std::string readable_dot(const Mind& mind, const Architecture& arch, const std::string& heading,
                         bool for_page) {
  // The page writes a live value under each node: room for a third line of that width.
  const std::string value_room = for_page ? "\n" + std::string(24, '0') : std::string();
  const auto& nodes = mind.nodes();
  const std::vector<std::size_t> order = run_order(nodes);
  std::vector<std::size_t> rank(nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = i + 1;

  std::map<std::string, MemoryInfo> memories;
  for (const auto& m : mind.memories()) memories[m->name()].memory = m.get();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (const auto& b : nodes[i].wiring.outputs) memories[b.memory].writers.push_back(i);
    for (const auto& b : nodes[i].wiring.inputs) memories[b.memory].read = true;
    for (const auto& b : nodes[i].wiring.broadcast) memories[b.memory].read = true;
    for (const auto& b : nodes[i].wiring.param_memories) memories[b.memory].read = true;
  }
  const std::set<std::string> by_protocol = protocol_reads(arch);

  // Clusters in the order their first codelet runs; codelets without a group and memories
  // with no single writer stay outside.
  std::vector<std::string> groups;
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t i : order) {
    const std::vector<std::string> g = display_groups(arch, nodes[i]);
    const std::string group = g.empty() ? std::string() : g.front();
    if (!members.count(group)) groups.push_back(group);
    members[group].push_back(i);
  }

  const auto memory_node = [&](const std::string& name, const MemoryInfo& info) {
    const Memory* m = info.memory;
    std::string label = name + "\n" + (m ? m->type().name : "?");
    std::string style = "filled";
    std::string colour = "#555555";
    std::string fill = "#FFFFFF";
    if (!info.read && by_protocol.count(name)) {
      label += "\n(read by the run protocol only)";
      colour = "#E69F00";
      fill = "#FFF4E0";
    } else if (!info.read) {
      label += "\n(unread output)";
      colour = "#D55E00";
      fill = "#FDE6DA";
      style = "filled,bold";
    }
    if (info.writers.empty()) label += "\n(written from outside)";
    label += value_room;
    const char* shape = m && m->is_container() ? "doubleoctagon" : "ellipse";
    return fmt::format("{} [label={}, shape={}, style=\"{}\", color={}, fillcolor={}];\n",
                       memory_id(name), dot_string(label), shape, style, dot_string(colour),
                       dot_string(fill));
  };

  const std::string& shown = heading.empty() ? arch.name : heading;
  std::string out = fmt::format("digraph {} {{\n", dot_string(shown));
  const std::string title = shown + (arch.model.empty() ? "" : " (" + arch.model + ")") +
                            ": codelets numbered in run order, clustered by group";
  const std::string legend =
      "edges: solid, read or written in the same cycle; dashed, reads the previous cycle's "
      "value; dotted, broadcast; purple, a parameter fed by a memory\n"
      "edge labels: the codelet's port. Memories: orange, read only by the run protocol; "
      "red, read by nothing";
  // The page has its own title and legend: the picture without them.
  out += fmt::format(
      "  graph [rankdir=TB, newrank=true, nodesep=0.25, ranksep=0.35, fontname=\"Helvetica\", "
      "fontsize=12, labelloc=t, labeljust=l, label={}];\n",
      dot_string(for_page ? std::string() : title + "\n" + legend));
  out += "  node [fontname=\"Helvetica\", fontsize=10, margin=\"0.08,0.03\"];\n";
  out += "  edge [fontname=\"Helvetica\", fontsize=8, color=\"#444444\", arrowsize=0.6];\n";

  std::set<std::string> placed;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const std::string& group = groups[gi];
    const std::string indent = group.empty() ? "  " : "    ";
    if (!group.empty())
      out += fmt::format(
          "  subgraph {} {{\n    label={}; style=\"rounded,filled\"; color=\"#9DB7D5\"; "
          "fillcolor=\"#F4F8FC\"; fontsize=11;\n",
          dot_string("cluster_" + group), dot_string("group: " + group));
    for (std::size_t i : members[group]) {
      const Codelet& c = *nodes[i].codelet;
      std::string label = fmt::format("{}. {}\n{}", rank[i], c.name(), c.type_name());
      const std::vector<std::string> g = display_groups(arch, nodes[i]);
      for (std::size_t k = 1; k < g.size(); ++k) label += "\nalso in " + g[k];
      label += value_room;
      out += indent + fmt::format(
                          "{} [label={}, shape=box, style=\"rounded,filled\", "
                          "fillcolor=\"#E8F1FA\"];\n",
                          codelet_id(c), dot_string(label));
      // The memories this codelet alone writes sit with it.
      for (const auto& b : nodes[i].wiring.outputs) {
        const MemoryInfo& info = memories[b.memory];
        if (group.empty() || info.writers.size() != 1 || placed.count(b.memory)) continue;
        out += indent + memory_node(b.memory, info);
        placed.insert(b.memory);
      }
    }
    if (!group.empty()) out += "  }\n";
  }
  for (const auto& [name, info] : memories)
    if (!placed.count(name)) out += "  " + memory_node(name, info);

  for (std::size_t i : order) {
    const CodeletNode& n = nodes[i];
    const std::string c = codelet_id(*n.codelet);
    for (const auto& b : n.wiring.inputs) {
      if (b.previous)
        out += fmt::format(
            "  {} -> {} [label={}, style=dashed, color=\"#D55E00\", "
            "fontcolor=\"#D55E00\", constraint=false];\n",
            memory_id(b.memory), c, dot_string(b.port + " (previous)"));
      else
        out += fmt::format("  {} -> {} [label={}];\n", memory_id(b.memory), c, dot_string(b.port));
    }
    for (const auto& b : n.wiring.outputs)
      out += fmt::format("  {} -> {} [label={}];\n", c, memory_id(b.memory), dot_string(b.port));
    for (const auto& b : n.wiring.broadcast)
      out += fmt::format("  {} -> {} [style=dotted, label=\"broadcast\", constraint=false];\n",
                         memory_id(b.memory), c);
    // A parameter fed by a memory (`alpha: {memory: learning_rate}`): read each cycle.
    for (const auto& b : n.wiring.param_memories)
      out += fmt::format(
          "  {} -> {} [label={}, color=\"#8E24AA\", fontcolor=\"#8E24AA\", style=bold];\n",
          memory_id(b.memory), c, dot_string(b.port + " (parameter)"));
  }
  out += "}\n";
  return out;
}

nlohmann::ordered_json dot_layout(const std::string& dot_text, std::string& why) {
  using json = nlohmann::ordered_json;
  const auto text = run_dot_json(dot_text, why);
  if (!text) return nullptr;
  const json g = json::parse(*text, nullptr, false);
  if (g.is_discarded() || !g.is_object() || !g.contains("bb")) {
    why = "dot -Tjson0 gave no layout";
    return nullptr;
  }
  const std::vector<double> bb = numbers(g["bb"].get<std::string>());
  if (bb.size() != 4) {
    why = "dot -Tjson0 gave no bounding box";
    return nullptr;
  }
  const double height = bb[3];
  json out;
  out["width"] = bb[2];
  out["height"] = bb[3];
  json nodes = json::object(), clusters = json::array();
  std::map<long, std::string> names;  // _gvid -> node name
  for (const auto& o : g.value("objects", json::array())) {
    if (o.contains("bb")) {  // a cluster
      const auto b = numbers(o["bb"].get<std::string>());
      if (b.size() == 4)
        clusters.push_back({{"label", o.value("label", "")},
                            {"x", b[0]},
                            {"y", height - b[3]},
                            {"w", b[2] - b[0]},
                            {"h", b[3] - b[1]}});
      continue;
    }
    if (!o.contains("pos") || !o.contains("name")) continue;
    const auto p = numbers(o["pos"].get<std::string>());
    const double w = std::stod(o.value("width", "1")) * 72,
                 h = std::stod(o.value("height", "0.5")) * 72;
    if (p.size() != 2) continue;
    const std::string name = o["name"].get<std::string>();
    names[o.value("_gvid", -1L)] = name;
    nodes[name] = {{"x", p[0] - w / 2}, {"y", height - p[1] - h / 2}, {"w", w}, {"h", h}};
  }
  json edges = json::array();
  for (const auto& e : g.value("edges", json::array())) {
    if (!e.contains("pos")) continue;
    // "e,X,Y x0,y0 x1,y1 ...": a B-spline (points in threes after the first), then the
    // arrow's tip.
    std::string pos = e["pos"].get<std::string>();
    std::istringstream in(pos);
    std::vector<std::pair<double, double>> pts;
    std::optional<std::pair<double, double>> tip;
    for (std::string tok; in >> tok;) {
      const bool end = tok.rfind("e,", 0) == 0, start = tok.rfind("s,", 0) == 0;
      const auto v = numbers(end || start ? tok.substr(2) : tok);
      if (v.size() != 2) continue;
      const std::pair<double, double> q{v[0], height - v[1]};
      if (end)
        tip = q;
      else if (!start)
        pts.push_back(q);
    }
    if (pts.empty()) continue;
    std::string path = fmt::format("M{:.1f},{:.1f}", pts[0].first, pts[0].second);
    for (std::size_t i = 1; i + 2 < pts.size(); i += 3)
      path +=
          fmt::format(" C{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}", pts[i].first, pts[i].second,
                      pts[i + 1].first, pts[i + 1].second, pts[i + 2].first, pts[i + 2].second);
    if (tip) path += fmt::format(" L{:.1f},{:.1f}", tip->first, tip->second);
    json edge = {{"from", names[e.value("tail", -1L)]},
                 {"to", names[e.value("head", -1L)]},
                 {"label", e.value("label", "")},
                 {"path", path}};
    if (e.contains("lp")) {
      const auto l = numbers(e["lp"].get<std::string>());
      if (l.size() == 2) {
        edge["lx"] = l[0];
        edge["ly"] = height - l[1];
      }
    }
    edges.push_back(std::move(edge));
  }
  out["nodes"] = std::move(nodes);
  out["clusters"] = std::move(clusters);
  out["edges"] = std::move(edges);
  return out;
}

}  // namespace mindgraph::live
