#pragma once
// Top-level sections of an architecture file that a layer above the framework owns and
// checks: the experiment library registers `run:` (checked against the manifest of the
// protocol it names) and `record:` in its register_builtins(Registry&); a plugin can add
// its own (Registry::add_section). The framework knows no protocol: it lets a registered
// section through the schema, lets `--set` create keys under it, and calls its check from
// validate_architecture() with the built mind, so that `validate` reports a section's
// problems in the same pass, with file:line:col, as everything else.
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/manifest.hpp"

namespace YAML {
class Node;
}

namespace mindgraph {

struct Architecture;
class Mind;

struct ArchitectureSection {
  std::string key;  // the top-level key, e.g. "run"
  std::string doc;  // one line for docs/yaml-reference.md, e.g. "How the experiment runs"
  /// Checks the section of `arch`; `mind` is the mind built from it, or nullptr when the
  /// build failed (check what can be checked without it). Adds problems to `problems`.
  std::function<void(const Architecture& arch, const Mind* mind, Diagnostics& problems)> check;
};

/// The sections of a Registry (program_registry.hpp), in registration order.
class SectionRegistry {
 public:
  SectionRegistry() = default;
  /// A second section with the same key throws std::logic_error.
  void add(ArchitectureSection section);
  std::vector<ArchitectureSection> all() const;
  bool contains(const std::string& key) const;
  /// Removes and returns every section.
  std::vector<ArchitectureSection> take_all();

 private:
  mutable std::mutex mutex_;
  std::vector<ArchitectureSection> sections_;
};

/// The sections of the registry in use, in registration order.
std::vector<ArchitectureSection> architecture_sections();

/// True when `key` is the key of a registered section.
bool is_architecture_section(const std::string& key);

/// Runs every registered section's check (validate_architecture() does this).
void check_architecture_sections(const Architecture& arch, const Mind* mind, Diagnostics& problems);

/// Converts a YAML value to the type `spec` declares and checks it (type, range, choices,
/// NaN and infinities), as codelet parameters are checked. Returns an error text
/// ("expected a number in [0, 1], found 3") or empty, with `out` set.
std::string read_param_value(const YAML::Node& node, const ParamSpec& spec, ParamValue& out);

}  // namespace mindgraph
