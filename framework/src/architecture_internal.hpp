#pragma once
// Private to the architecture loader (architecture_*.cpp). The loader runs in phases:
//   1. read: each file parsed, its locations recorded; `extends` resolved and merged
//      (architecture_yaml.cpp, architecture_extends.cpp)
//   2. overrides: `--set path=value` applied (architecture_overrides.cpp)
//   3. plugins loaded, then the schema checked into a Plan (architecture_schema.cpp)
//   4. build: world, memories, codelets, prepare (architecture_build.cpp)
// Every phase adds to one Diagnostics; only unreadable input stops the pass early.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mindgraph/architecture.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/registry.hpp"
#include "mindgraph/wiring.hpp"

namespace mindgraph {
struct WorldType;
class World;
}  // namespace mindgraph

namespace mindgraph::detail {

// --- YAML paths ---------------------------------------------------------------------------
inline std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
inline std::string item_path(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}
/// Builds new mappings and lists in one yaml-cpp memory, so that building a document of N
/// nodes out of another costs O(N). (yaml-cpp gives every new Node its own memory; putting
/// a node of another memory into it copies that whole memory. Here each memory is joined
/// once, into the arena: join() the source documents first, then make nodes with map()
/// and list(), and fill mappings with force_insert(), which does not look the key up —
/// operator[] on a mapping is a linear search.)
class NodeArena {
 public:
  /// Makes `source` (and every node of its memory) share the arena's memory.
  void join(const YAML::Node& source) {
    if (source.IsDefined()) arena_.push_back(source);
  }
  YAML::Node map() { return fresh(YAML::NodeType::Map); }
  YAML::Node list() { return fresh(YAML::NodeType::Sequence); }

 private:
  YAML::Node fresh(YAML::NodeType::value type) {
    YAML::Node n(type);
    arena_.push_back(n);  // merges n's one-node memory into the arena's, not the reverse
    return n;
  }
  YAML::Node arena_{YAML::NodeType::Sequence};
};

/// "a mapping", "a list", "'text'", "nothing": for the "found ..." part of messages.
std::string describe(const YAML::Node& node);
/// The child of a mapping by key without creating anything (undefined Node when absent).
YAML::Node find_key(const YAML::Node& map, const std::string& key);
/// Keys of a mapping, in order (non-scalar keys skipped).
std::vector<std::string> keys_of(const YAML::Node& map);
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");

// --- where each path was defined -----------------------------------------------------------
struct Located {
  SourceLocation key;      // the key of a mapping entry (line 0 for list items / the root)
  SourceLocation value;    // the value itself
  SourceLocation primary;  // what locate() gives: the value for scalars, the key otherwise
};

/// One entry per YAML path of the document (hundreds of thousands in a large file): stored
/// compactly (a file index and two numbers per location, the path once, as the key), and
/// ordered, so that a subtree is one range.
class LocationMap {
 public:
  void set(const std::string& path, const Located& where);
  std::optional<Located> find(const std::string& path) const;
  /// The path's primary location, or that of its nearest known ancestor.
  SourceLocation locate(const std::string& path, const std::string& fallback_file) const;
  SourceLocation key_of(const std::string& path, const std::string& fallback_file) const;
  SourceLocation value_of(const std::string& path, const std::string& fallback_file) const;
  /// Removes `path` and everything below it.
  void erase_subtree(const std::string& path);
  /// Copies `from`'s entries for `src` and below, renamed to `dst` and below.
  void copy_subtree(const LocationMap& from, const std::string& src, const std::string& dst);
  std::size_t size() const { return items_.size(); }

 private:
  struct Mark {
    std::uint32_t file = 0;  // index in files_
    std::int32_t line = 0;
    std::int32_t column = 0;
  };
  struct Entry {
    Mark key, value, primary;
  };
  Mark mark_of(const SourceLocation& where);
  SourceLocation location_of(const Mark& mark, const std::string& path) const;
  Located located(const Entry& e, const std::string& path) const;
  std::map<std::string, Entry, std::less<>> items_;
  std::vector<std::string> files_;  // the files the marks name (usually one to a few)
};

struct ArchitectureState {
  LocationMap locations;
  std::string overrides_label = "--set";  // LoadOptions::overrides_label
};

/// The name overrides' locations carry (LoadOptions::overrides_label; "--set" when the
/// architecture has no state).
const std::string& overrides_label(const Architecture& arch);

/// Records the location of `node` and everything below it (file "--set" and line 0 when
/// `use_marks` is false). Reports duplicate keys, non-scalar keys, nesting that is too deep
/// (recursive aliases) and alias expansions that are too large; false when the tree cannot
/// be used.
bool record_locations(const YAML::Node& node, const std::string& path,
                      const SourceLocation* key_location, const std::string& file, bool use_marks,
                      LocationMap& out, Diagnostics& problems);

// --- limits of one architecture file (robustness; docs/robustness.md, "Limits") -----------
// Chosen so that any file within them is read, checked and built in a few seconds and a
// few hundred MB: yaml-cpp holds about 450 bytes per node, the location table about 150.
inline constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{16} << 20;  // 16 MiB
inline constexpr std::size_t kMaxNodes = 500000;  // keys, values and list items, aliases expanded
inline constexpr int kMaxDepth = 64;              // levels of nesting (architectures are shallow)

/// What one pass over a file's bytes found (yaml_scan.cpp): enough to skip the event pass
/// when it cannot find anything.
struct TextSummary {
  std::size_t node_bound = 0;   // at least the number of nodes yaml-cpp will build
  bool has_alias_mark = false;  // a '*' somewhere (an alias, maybe)
  bool more_documents = false;  // a '---' or '...' line after the first content
  int flow_depth = 0;           // deepest '[' / '{' nesting outside quotes and comments
  YAML::Mark deepest;           // where the nesting passed kMaxFlowDepthScanned (when it did)
};
/// Flow nesting beyond this is refused from the bytes alone: yaml-cpp's scanner reads a
/// deep flow to its end before the parser sees its first level (8 million '[' take 2 GB).
inline constexpr int kMaxFlowDepthScanned = 256;
TextSummary summarize_text(const std::string& text);

/// What the pass over a file's parse events found (yaml_scan.cpp).
struct YamlScan {
  std::vector<YAML::Mark> document_starts;  // up to 3
  bool stuck = false;                       // the parser makes no progress (no document)
  bool limited = false;                     // a limit was hit (reported); the file is not loaded
};

/// Parses `text` once as events, without building it: counts documents and, in the first,
/// nodes (aliases expanded), nesting depth and aliases that contain themselves, stopping at
/// the first limit hit (reported at its line, naming the limit). Throws YAML::Exception on
/// a syntax error of the first document (later ones too: they are errors as well).
YamlScan scan_yaml(const std::string& text, const std::string& path, Diagnostics& problems);

struct FileDoc {
  YAML::Node doc;
  LocationMap locations;
  bool ok = false;
};

/// Reads and parses one file: exists, not empty, one YAML document, a mapping.
/// `included_from` (file empty for the top-level file) is where a missing file is reported.
FileDoc read_yaml_file(const std::string& path, const SourceLocation& included_from,
                       Diagnostics& problems);

/// Reads `path` and resolves its `extends` recursively (architecture_extends.cpp).
FileDoc resolve_file(const std::string& path, const SourceLocation& included_from,
                     std::vector<std::string>& chain, std::vector<std::string>& files_read,
                     Diagnostics& problems);

/// Applies `--set path=value` overrides in order (architecture_overrides.cpp).
/// `label` names them in the report (LoadOptions::overrides_label).
void apply_overrides(YAML::Node& doc, LocationMap& locations,
                     const std::vector<std::string>& overrides, const std::string& label,
                     Diagnostics& problems);

/// Phase 1 + 2: an Architecture whose document could be read (possibly with problems in
/// `problems`), or nothing when no document came out.
std::optional<Architecture> read_architecture(const std::string& file,
                                              const std::vector<std::string>& overrides,
                                              const std::string& overrides_label,
                                              Diagnostics& problems);

// --- the schema ----------------------------------------------------------------------------
/// Fixed child keys of a concrete path ("codelets.learner" -> type, params, ...), from
/// architecture_schema(); placeholders match any segment.
std::vector<std::string> schema_children(const std::string& concrete_path);
/// Whether a concrete path has a schema entry (with placeholders matching).
bool schema_has(const std::string& concrete_path);

// --- the plan: what phase 4 builds ---------------------------------------------------------
struct MemoryPlan {
  std::string name;
  std::string path;  // "memories.<name>"
  const TypeInfo* type = nullptr;
  bool container = false;
  ReadPolicy policy = ReadPolicy::Max;
  // Undefined when none (or when it did not convert: reported). Note: a default-constructed
  // YAML::Node is a *defined* null, hence the explicit Undefined.
  YAML::Node initial{YAML::NodeType::Undefined};
  bool declares_initial = false;  // `initial:` given (even if it did not convert)
  bool external = false;
  std::vector<std::string> groups;
  bool ok = true;  // false: not created (its problems are reported)
};

struct CodeletPlan {
  std::string name;
  std::string path;  // "codelets.<name>"
  std::string type_name;
  const CodeletType* type = nullptr;
  Wiring wiring;
  bool buildable = true;  // false: not added (unknown type, malformed wiring)
};

struct Plan {
  bool has_world = false;
  YAML::Node world{YAML::NodeType::Undefined};
  const WorldType* world_type = nullptr;
  std::vector<MemoryPlan> memories;
  std::vector<CodeletPlan> codelets;
};

/// Resolves the `plugins:` entries (names through policy.search_path, paths relative to
/// the file that lists each one) into arch.plugin_files, refusing (reported at the entry)
/// each one `policy` does not allow; false when one was refused or not found.
/// (architecture_plugins.cpp)
bool resolve_listed_plugins(Architecture& arch, const PluginPolicy& policy, Diagnostics& problems);
/// Loads arch.plugin_files; false when one did not load (reported at its entry).
bool load_listed_plugins(const Architecture& arch, Diagnostics& problems);
/// Phase 3: checks the document against the schema and the manifests.
Plan make_plan(const Architecture& arch, Diagnostics& problems, bool plugins_failed = false);
/// Phase 4: builds what the plan holds; skips what failed before.
/// `world`, when not null, is provided to the Mind before anything else (build_mind's
/// program-provided world, provided_world.hpp).
std::unique_ptr<Mind> build_from_plan(const Plan& plan, const Architecture& arch,
                                      std::uint64_t seed, Diagnostics& problems,
                                      std::shared_ptr<World> world = nullptr);
/// Every diagnostic, ordered: the overrides' (file `overrides_label`) first, then by file
/// (in reading order), line, column; exact duplicates dropped.
std::vector<Diagnostic> ordered(const std::vector<Diagnostic>& items,
                                const std::vector<std::string>& files,
                                const std::string& overrides_label);

}  // namespace mindgraph::detail
