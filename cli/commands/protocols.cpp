// `mindgraph protocols [NAME] [--json|--markdown] [-o OUT]`: the registered run protocols'
// manifests: their `run:` keys (type, default, range, doc) and roles (memory types).
// --markdown writes the catalogue docs/protocols.md is generated from.
#include <fstream>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/protocol_catalogue.hpp"

namespace {

const mindgraph::cli::CommandSetup protocols_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand("protocols", "List the run protocols: their run: keys and roles");
  auto name = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto markdown = std::make_shared<bool>(false);
  auto out = std::make_shared<std::string>();
  sub->add_option("PROTOCOL", *name, "only this protocol");
  auto* j = sub->add_flag("--json", *json, "JSON: one object per protocol, for tools");
  auto* md = sub->add_flag("--markdown", *markdown,
                           "Markdown: the protocol catalogue (docs/protocols.md)");
  j->excludes(md);
  sub->add_option("-o,--output", *out, "Write here (default: standard output)");
  return mindgraph::cli::Action{sub, [name, json, markdown, out] {
                                  namespace ex = mindgraph::experiment;
                                  const std::string text =
                                      *json       ? ex::protocol_catalogue_json(*name)
                                      : *markdown ? ex::protocol_catalogue_markdown()
                                                  : ex::protocol_catalogue_text(*name);
                                  if (out->empty() || *out == "-") {
                                    std::cout << text;
                                    return 0;
                                  }
                                  std::ofstream os(*out, std::ios::binary);
                                  if (!os) {
                                    // Member by member: GCC 12 warns (-Wmaybe-uninitialized, a
                                    // false positive) on a braced Diagnostic temporary thrown from
                                    // this lambda.
                                    mindgraph::Diagnostic d;
                                    d.where.file = *out;
                                    d.message = "cannot write the output file";
                                    d.expected = "a writable path";
                                    throw mindgraph::InputError(std::move(d));
                                  }
                                  os << text;
                                  if (!os.flush())
                                    throw std::runtime_error("writing " + *out + " failed");
                                  return 0;
                                }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_protocols_command(CLI::App& app) {
  return protocols_command(app);
}
