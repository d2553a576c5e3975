#pragma once
// The registered protocols' manifests as text, JSON and Markdown: `mindgraph protocols`
// prints them, and docs/protocols.md is the Markdown form (a test keeps it current).
#include <string>

namespace mindgraph::experiment {

/// Every protocol (or only `name`), for a terminal. Unknown `name`: InputError.
std::string protocol_catalogue_text(const std::string& name = {});
/// A JSON array of {name, doc, world, default, keys: [...], roles: [...]}.
std::string protocol_catalogue_json(const std::string& name = {});
/// docs/protocols.md.
std::string protocol_catalogue_markdown();

}  // namespace mindgraph::experiment
