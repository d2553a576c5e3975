#pragma once
// The YAML architecture loader. An architecture file declares a world, memories and
// codelets (docs/yaml-reference.md lists every key); the loader resolves `extends`, applies
// command-line overrides (`--set path=value`), checks the result against the schema and the
// codelet manifests, and builds a Mind from it.
//
// Every problem names the file, line, column and YAML path where the value was defined
// (a parent file, the child file, or "--set"), what was found and what was expected, with
// "did you mean" for near-miss names. One pass reports every problem it can find.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/plugin.hpp"

namespace mindgraph {

class World;

namespace detail {
struct ArchitectureState;  // where each YAML path was defined (architecture_yaml.cpp)
}

struct Architecture {
  std::string file;                // the top-level file, as given
  YAML::Node document;             // fully resolved: extends merged, --set applied
  std::string name;                // `name:` (default: file stem), e.g. "EXP10"
  std::string model;               // `model:` free text, e.g. "M2"
  YAML::Node run;                  // the `run:` mapping (may be null)
  std::vector<std::string> files;  // every file read: the top-level file first, then parents
  /// The plugin libraries `plugins:` resolved to, in order, loaded with the consent of
  /// the LoadOptions the architecture was loaded with (build_mind() uses these).
  std::vector<std::string> plugin_files;

  /// File, line, column where the value at `yaml_path` was defined (a parent file, the
  /// child file, or "--set": LoadOptions::overrides_label). Paths: "codelets.learner.params.alpha",
  /// "world.stations[0].recharge". An unknown path gives the location of its nearest known
  /// ancestor (at worst the top-level file, line 0), with yaml_path as asked.
  SourceLocation locate(const std::string& yaml_path) const;

  std::shared_ptr<const detail::ArchitectureState> state;  // internal: the location table
};

/// How an architecture is loaded.
struct LoadOptions {
  /// Which of the plugins the file lists may be loaded. The default refuses them all: a
  /// file that lists a plugin is then an error at its `plugins:` entry, before anything
  /// is loaded. The command line uses PluginPolicy::from_environment(--allow-plugins).
  PluginPolicy plugins;
  /// What the overrides are called in the report: the location of a problem an override
  /// causes (`--set: error: ...`) and the text naming it (`--set 'path=value': ...`). The
  /// command line's are `--set`; the Python module's `overrides` (mg.load(..., overrides=)).
  std::string overrides_label = "--set";
};

/// Reads `file`, resolves `extends` (paths relative to the including file; cycles and
/// missing files are errors), applies overrides ("path=value", value parsed as YAML:
/// `world.recharge=[1,2,3,4]`, `codelets.learner.params.alpha=0.001`,
/// `world.stations[0].recharge=2`), checks that `options` allow every plugin it lists
/// (none is loaded otherwise), loads them and checks the schema (keys, value types, memory
/// types and policies, codelet types and parameters, reads that nobody writes) and the
/// registered sections (run:, record: when the experiment library is loaded;
/// architecture_sections.hpp). Throws InputError with every problem found.
Architecture load_architecture(const std::string& file,
                               const std::vector<std::string>& overrides = {},
                               const LoadOptions& options = {});

/// Loads arch.plugin_files (already loaded ones are skipped), installs the world, creates
/// memories and codelets in declaration order, runs Mind::prepare(); all problems in one
/// InputError.
std::unique_ptr<Mind> build_mind(const Architecture& arch, std::uint64_t seed);

/// build_mind (with a world the program provides, or null: provided_world.hpp), and the
/// warnings of the build appended to `warnings`, in file order: input that builds and
/// runs, but probably not as meant (an arena need that no resource feeds). The other
/// overloads drop them.
std::unique_ptr<Mind> build_mind(const Architecture& arch, std::uint64_t seed,
                                 std::shared_ptr<World> world, std::vector<Diagnostic>& warnings);

/// load_architecture + build_mind in one pass that keeps going after errors (entries that
/// failed are skipped, so that they cause no second error): every problem of the file, in
/// file order. Empty: the file is good. A plugin `options` do not allow stops the pass
/// before anything is loaded (only reading problems and the refusals are reported). Never
/// throws InputError (other exceptions: bugs). The pass's warnings (build_mind's), which
/// leave the file good, are appended to *warnings when it is given, in file order.
std::vector<Diagnostic> validate_architecture(const std::string& file,
                                              const std::vector<std::string>& overrides = {},
                                              const LoadOptions& options = {},
                                              std::vector<Diagnostic>* warnings = nullptr);

/// One key the loader accepts. Placeholders in angle brackets: `codelets.<name>.type`.
/// docs/yaml-reference.md documents each of these (a test checks it).
struct SchemaKey {
  std::string path;
  std::string type;           // "string", "int >= 0", "mapping", ...
  std::string default_value;  // empty: required or no default
  std::string doc;
};
const std::vector<SchemaKey>& architecture_schema();

}  // namespace mindgraph
