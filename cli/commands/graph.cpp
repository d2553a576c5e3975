// `mindgraph graph FILE [--set path=value]... [--format dot|svg|png] [-o OUT]`: the
// architecture's data flow as a picture a reader can follow on one page.
//
//  - codelets are boxes numbered in run order ("3. battery_sensor"), clustered by group;
//  - memories are ellipses (containers: double octagons), drawn inside the cluster of
//    their only writer, so each group reads as "these codelets and what they produce";
//  - every edge is labelled with the codelet's port (the memory's name is on its node);
//  - a previous-cycle read is dashed and does not constrain the layout, so the picture
//    runs top to bottom in run order and the feedback edges point back up;
//  - an output no codelet reads is flagged: orange when the run protocol reads it
//    (run.bindings), red when nothing does (often a leftover).
// Top to bottom fits a portrait page: the cycle is a long chain, and left to right it
// made a 4495 x 564 picture. svg and png are rendered by Graphviz's `dot` (a pipe to it);
// dot is the DOT text itself.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "command.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/schedule.hpp"
#include "plugin_options.hpp"

namespace {
using namespace mindgraph;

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
  const YAML::Node bindings = arch.run["bindings"];
  if (!bindings.IsMap()) return names;
  for (const auto& kv : bindings)
    if (kv.second.IsScalar()) names.insert(kv.second.as<std::string>());
  return names;
}

struct MemoryInfo {
  const Memory* memory = nullptr;
  std::vector<std::size_t> writers;  // node indices
  bool read = false;                 // by a codelet: current, previous-cycle or broadcast
};

/// `heading` names the graph in its title (default: the architecture's name).
std::string to_readable_dot(const Mind& mind, const Architecture& arch,
                            const std::string& heading) {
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
  }
  const std::set<std::string> by_protocol = protocol_reads(arch);

  // Clusters in the order their first codelet runs; codelets without a group and memories
  // with no single writer stay outside.
  std::vector<std::string> groups;
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t i : order) {
    const auto& g = nodes[i].wiring.groups;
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
      "value; dotted, broadcast\n"
      "edge labels: the codelet's port. Memories: orange, read only by the run protocol; "
      "red, read by nothing";
  out += fmt::format(
      "  graph [rankdir=TB, newrank=true, nodesep=0.25, ranksep=0.35, fontname=\"Helvetica\", "
      "fontsize=12, labelloc=t, labeljust=l, label={}];\n",
      dot_string(title + "\n" + legend));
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
      const auto& g = nodes[i].wiring.groups;
      for (std::size_t k = 1; k < g.size(); ++k) label += "\nalso in " + g[k];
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
  }
  out += "}\n";
  return out;
}

/// Runs `dot -T<format> [-o out]` with the DOT text on its standard input.
int render(const std::string& dot_text, const std::string& format, const std::string& out) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    dup2(fds[0], STDIN_FILENO);
    close(fds[0]);
    close(fds[1]);
    const std::string type = "-T" + format;
    if (out.empty() || out == "-")
      execlp("dot", "dot", type.c_str(), static_cast<char*>(nullptr));
    else
      execlp("dot", "dot", type.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[0]);
  std::size_t done = 0;
  while (done < dot_text.size()) {
    const ssize_t n = write(fds[1], dot_text.data() + done, dot_text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // dot exited early; its status says why
    done += static_cast<std::size_t>(n);
  }
  close(fds[1]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw InputError(Diagnostic{{},
                                "Graphviz's `dot` was not found on PATH",
                                "apt-get install graphviz, or use --format dot",
                                {}});
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("dot -T" + format + " failed");
  return 0;
}

/// --format, or the output file's extension, or dot.
std::string pick_format(const std::string& format, const std::string& out) {
  if (!format.empty()) return format;
  for (const char* ext : {"svg", "png"})
    if (out.size() > 4 && out.compare(out.size() - 4, 4, std::string(".") + ext) == 0) return ext;
  return "dot";
}

const mindgraph::cli::CommandSetup graph_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "graph", "Draw an architecture's codelets and memories (Graphviz: dot, svg or png)");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto plugins = std::make_shared<std::vector<std::string>>();
  auto allow = std::make_shared<bool>(false);
  auto heading = std::make_shared<std::string>();
  sub->add_option("FILE", *file, "Architecture file (YAML)")->required();
  sub->add_option("-o,--output", *out, "Write here (default: standard output)");
  sub->add_option("--format", *format,
                  "dot (the text), svg or png (rendered by Graphviz's dot); default: from the "
                  "output's extension, else dot")
      ->check(CLI::IsMember({"dot", "svg", "png"}));
  sub->add_option("--set", *sets, "Override a value: path=value, value as YAML; repeatable")
      ->allow_extra_args(false);
  sub->add_option("--plugin", *plugins, "Load this plugin library first (repeatable)")
      ->allow_extra_args(false);
  // Any text, unlike the architecture's name, which must be a safe file name (the report
  // titles a graph shared by several experiments "FIRST to LAST (N experiments)").
  sub->add_option("--title", *heading,
                  "Name the graph in its title by this text (default: the architecture's name)");
  cli::add_allow_plugins(*sub, *allow);
  return cli::Action{sub, [file, out, format, sets, plugins, allow, heading] {
                       for (const auto& p : *plugins) load_plugin(p, {"--plugin", 0, 0, ""});
                       const Architecture arch =
                           load_architecture(*file, *sets, cli::load_options(*allow));
                       const auto mind = build_mind(arch, 42);
                       const std::string dot = to_readable_dot(*mind, arch, *heading);
                       const std::string fmt_name = pick_format(*format, *out);
                       if (fmt_name != "dot") return render(dot, fmt_name, *out);
                       if (out->empty() || *out == "-") {
                         std::cout << dot;
                         return 0;
                       }
                       std::ofstream os(*out, std::ios::binary);
                       if (!os)
                         throw InputError(Diagnostic{
                             {*out, 0, 0, ""}, "cannot write the DOT file", "a writable path", {}});
                       os << dot;
                       if (!os.flush()) throw std::runtime_error("writing " + *out + " failed");
                       return 0;
                     }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_graph_command(CLI::App& app) {
  return graph_command(app);
}
