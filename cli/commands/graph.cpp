// `mindgraph graph FILE [--set path=value]... [-o OUT.dot]`: the architecture's data-flow
// graph in Graphviz DOT (codelets as boxes, memories as ellipses, containers as double
// octagons, previous-cycle reads dashed). Render with `dot -Tsvg OUT.dot -o OUT.svg`.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/schedule.hpp"
#include "plugin_options.hpp"

namespace {

const mindgraph::cli::CommandRegistration graph_command{30, [](CLI::App& app) {
  auto* sub = app.add_subcommand("graph", "Write an architecture's graph as Graphviz DOT");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto plugins = std::make_shared<std::vector<std::string>>();
  auto allow = std::make_shared<bool>(false);
  sub->add_option("FILE", *file, "Architecture file (YAML)")->required();
  sub->add_option("-o,--output", *out, "Write the DOT here (default: standard output)");
  sub->add_option("--set", *sets, "Override a value: path=value, value as YAML; repeatable")
      ->allow_extra_args(false);
  sub->add_option("--plugin", *plugins, "Load this plugin library first (repeatable)")
      ->allow_extra_args(false);
  mindgraph::cli::add_allow_plugins(*sub, *allow);
  return mindgraph::cli::Action{sub, [file, out, sets, plugins, allow] {
    for (const auto& p : *plugins) mindgraph::load_plugin(p, {"--plugin", 0, 0, ""});
    const mindgraph::Architecture arch =
        mindgraph::load_architecture(*file, *sets, mindgraph::cli::load_options(*allow));
    const auto mind = mindgraph::build_mind(arch, 42);
    const std::string dot = mindgraph::to_dot(*mind, arch.name);
    if (out->empty() || *out == "-") {
      std::cout << dot;
      return 0;
    }
    std::ofstream os(*out, std::ios::binary);
    if (!os) throw mindgraph::InputError(mindgraph::Diagnostic{
        {*out, 0, 0, ""}, "cannot write the DOT file", "a writable path", {}});
    os << dot;
    if (!os.flush()) throw std::runtime_error("writing " + *out + " failed");
    return 0;
  }};
}};

}  // namespace
