#pragma once
// The shape `mindgraph protocols` and `mindgraph worlds` share: list a registry's entries
// as text, JSON (for tools) or Markdown (the generated docs page), all or one by name,
// to standard output or to a file (-o).
#include <CLI/CLI.hpp>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "command.hpp"
#include "mindgraph/diagnostics.hpp"

namespace mindgraph::cli {

struct CatalogueCommand {
  const char* name;          // the subcommand
  const char* description;   // its --help line
  const char* entry;         // the positional argument, e.g. "TYPE"
  const char* entry_doc;     // e.g. "only this world type"
  const char* json_doc;      // --json's help
  const char* markdown_doc;  // --markdown's help
  std::function<std::string(const std::string& name)> text;
  std::function<std::string(const std::string& name)> json;
  std::function<std::string()> markdown;
};

inline Action add_catalogue_command(CLI::App& app, CatalogueCommand spec) {
  auto* sub = app.add_subcommand(spec.name, spec.description);
  auto name = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto markdown = std::make_shared<bool>(false);
  auto out = std::make_shared<std::string>();
  sub->add_option(spec.entry, *name, spec.entry_doc);
  auto* j = sub->add_flag("--json", *json, spec.json_doc);
  auto* md = sub->add_flag("--markdown", *markdown, spec.markdown_doc);
  j->excludes(md);
  sub->add_option("-o,--output", *out, "Write here (default: standard output)");
  return Action{sub, [spec = std::move(spec), name, json, markdown, out] {
                  const std::string text = *json       ? spec.json(*name)
                                           : *markdown ? spec.markdown()
                                                       : spec.text(*name);
                  if (out->empty() || *out == "-") {
                    std::cout << text;
                    return 0;
                  }
                  std::ofstream os(*out, std::ios::binary);
                  if (!os) {
                    // Member by member: GCC 12 warns (-Wmaybe-uninitialized, a false
                    // positive) on a braced Diagnostic temporary thrown from a lambda.
                    Diagnostic d;
                    d.where.file = *out;
                    d.message = "cannot write the output file";
                    d.expected = "a writable path";
                    throw InputError(std::move(d));
                  }
                  os << text;
                  if (!os.flush()) throw std::runtime_error("writing " + *out + " failed");
                  return 0;
                }};
}

}  // namespace mindgraph::cli
