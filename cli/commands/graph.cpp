// `mindgraph graph FILE [--set path=value]... [--format dot|svg|png] [-o OUT]`: the
// architecture's data flow as a picture a reader can follow on one page.
//
//  - codelets are boxes numbered in run order ("3. battery_sensor"), clustered by group;
//  - memories are ellipses (containers: double octagons), drawn inside the cluster of
//    their only writer, so each group reads as "these codelets and what they produce";
//  - every edge is labelled with the codelet's port (the memory's name is on its node);
//  - a previous-cycle read is dashed and does not constrain the layout, so the picture
//    runs top to bottom in run order and the feedback edges point back up;
//  - a parameter fed by a memory (`alpha: {memory: learning_rate}`) is a purple edge;
//  - a codelet whose type a child file swapped stays in its parent's group;
//  - an output no codelet reads is flagged: orange when the run protocol reads it
//    (run.bindings), red when nothing does (often a leftover).
// Top to bottom fits a portrait page: the cycle is a long chain, and left to right it
// made a 4495 x 564 picture. svg and png are rendered by Graphviz's `dot` (a pipe to it);
// dot is the DOT text itself. The DOT text is live::readable_dot (live/src/graph_dot.cpp):
// the live page draws the same picture, laid out by dot.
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
#include "mindgraph/live/graph_dot.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/schedule.hpp"
#include "plugin_options.hpp"

namespace {
using namespace mindgraph;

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
                       const std::string dot = live::readable_dot(*mind, arch, *heading);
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
