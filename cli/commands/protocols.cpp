// `mindgraph protocols [NAME] [--json|--markdown] [-o OUT]`: the registered run protocols'
// manifests: their `run:` keys (type, default, range, doc) and roles (memory types).
// --markdown writes the catalogue docs/protocols.md is generated from.
#include "catalogue_command.hpp"
#include "mindgraph/experiment/protocol_catalogue.hpp"

mindgraph::cli::Action mindgraph::cli::add_protocols_command(CLI::App& app) {
  namespace ex = mindgraph::experiment;
  return add_catalogue_command(
      app, {"protocols", "List the run protocols: their run: keys and roles", "PROTOCOL",
            "only this protocol", "JSON: one object per protocol, for tools",
            "Markdown: the protocol catalogue (docs/protocols.md)",
            [](const std::string& name) { return ex::protocol_catalogue_text(name); },
            [](const std::string& name) { return ex::protocol_catalogue_json(name); },
            [] { return ex::protocol_catalogue_markdown(); }});
}
