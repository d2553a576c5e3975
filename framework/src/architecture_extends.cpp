// `extends`: a file builds on one or more parent files (paths relative to itself). The
// child's keys override the parents': mappings merge recursively, scalars and lists are
// replaced, new entries are appended after the parent's (so declaration order is parent
// order, then child order), and `key: null` removes the parent's entry. Exceptions:
//  - a codelet or memory whose `type` changes is replaced whole (a parent's params and
//    ports do not make sense for another type);
//  - `plugins` lists are concatenated (a parent's codelets need the parent's plugins);
//  - `name` and `description` describe one file and are not inherited;
//  - `extends` itself is consumed here and is not part of the resolved document.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "architecture_internal.hpp"

namespace mindgraph::detail {
namespace fs = std::filesystem;

namespace {

// Limits (robustness): a chain of parents this long is a generated or runaway file, and a
// diamond of files that each list the same parents twice doubles the reads per level.
constexpr std::size_t kMaxExtendsDepth = 32;  // files in one chain of parents
constexpr std::size_t kMaxFileReads = 256;    // file reads for one architecture
thread_local std::size_t file_reads = 0;      // reset by read_architecture()
constexpr int kMaxMergeDepth = 64;            // as reading's nesting limit

/// A shallow copy of a mapping without some top-level keys.
YAML::Node without_keys(const YAML::Node& map, const std::vector<std::string>& drop) {
  NodeArena arena;
  arena.join(map);
  YAML::Node out = arena.map();
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const std::string key = it->first.Scalar();
    if (std::find(drop.begin(), drop.end(), key) != drop.end()) continue;
    out.force_insert(key, it->second);
  }
  return out;
}

/// The entries of a mapping by key (the first of duplicate keys, as find_key): one pass,
/// then O(1) lookups, where find_key per key would make merging two mappings quadratic.
std::unordered_map<std::string, YAML::Node> index_of(const YAML::Node& map) {
  std::unordered_map<std::string, YAML::Node> out;
  if (!map.IsDefined() || !map.IsMap()) return out;
  out.reserve(map.size());
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar()) out.emplace(it->first.Scalar(), it->second);
  return out;
}

class Merger {
 public:
  // `out` starts as the parent's locations (merged in place), so no separate parent map.
  Merger(const LocationMap& child_locs, LocationMap& out, Diagnostics& problems,
         const std::string& child_file, NodeArena& arena)
      : child_(child_locs),
        out_(out),
        problems_(problems),
        child_file_(child_file),
        arena_(arena) {}

  YAML::Node merge(const YAML::Node& p, const YAML::Node& c, const std::string& path,
                   int depth = 0) {
    // Limit (robustness): an alias that contains itself, in a parent and in its child (or
    // in a parent listed twice), would make this recursion endless (a stack overflow).
    // Reading the file already reported the nesting; stop at the same depth.
    if (depth > kMaxMergeDepth) return c;
    YAML::Node out = arena_.map();
    const auto in_child = index_of(c);
    std::unordered_set<std::string> in_parent;
    for (auto it = p.begin(); it != p.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string key = it->first.Scalar();
      in_parent.insert(key);
      const std::string cp = child_path(path, key);
      const auto found = in_child.find(key);
      if (found == in_child.end()) {
        out.force_insert(key, it->second);
        continue;
      }
      const YAML::Node& cv = found->second;
      if (cv.IsNull()) {  // removal
        out_.erase_subtree(cp);
        // The removal keeps its own place, so that a message about what is missing now
        // (an emptied codelets:) points at the `key: ~` line, not at the top of the file.
        out_.copy_subtree(child_, cp, cp);
        continue;
      }
      YAML::Node pv = it->second;
      if (path.empty() && key == "plugins" && pv.IsSequence() && cv.IsSequence()) {
        YAML::Node both = arena_.list();
        for (std::size_t i = 0; i < pv.size(); ++i) both.push_back(pv[i]);
        for (std::size_t i = 0; i < cv.size(); ++i) {
          both.push_back(cv[i]);
          out_.copy_subtree(child_, item_path(cp, i), item_path(cp, pv.size() + i));
        }
        if (const auto l = child_.find(cp)) {
          Located merged = *l;
          if (const auto pl = out_.find(cp)) merged.value = pl->value;
          out_.set(cp, merged);
        }
        out.force_insert(key, both);
        continue;
      }
      if (path == "memories" && pv.IsScalar() && cv.IsMap()) {
        // Parent shorthand `name: double` meets a child mapping: merge as {type: double}.
        YAML::Node expanded = arena_.map();
        expanded.force_insert("type", pv);
        if (const auto l = out_.find(cp)) {
          Located t = *l;
          t.key = t.value;
          t.primary = t.value;
          t.key.yaml_path = t.value.yaml_path = t.primary.yaml_path = cp + ".type";
          out_.set(cp + ".type", t);
        }
        // reset, not `=`: yaml-cpp's assignment would rewrite the parent's node itself
        // (now inside `expanded`), making `type` the mapping that contains it.
        pv.reset(expanded);
      }
      if (pv.IsMap() && cv.IsMap() && !type_changes(path, pv, cv)) {
        out.force_insert(key, merge(pv, cv, cp, depth + 1));
        if (const auto l = child_.find(cp)) out_.set(cp, *l);
        continue;
      }
      out_.erase_subtree(cp);
      out_.copy_subtree(child_, cp, cp);
      out.force_insert(key, cv);
    }
    std::optional<std::vector<std::string>> parent_keys;  // for hints, made once if needed
    std::unordered_set<std::string> placed;  // the first of duplicate child keys (reported)
    for (auto it = c.begin(); it != c.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string key = it->first.Scalar();
      if (in_parent.count(key) || !placed.insert(key).second) continue;
      const std::string cp = child_path(path, key);
      if (it->second.IsNull()) {
        if (path == "codelets" || path == "memories") {
          const std::string kind = path == "codelets" ? "codelet" : "memory";
          problems_.error(
              child_.key_of(cp, child_file_),
              "'" + key + ": null' removes " + kind + " '" + key +
                  "', but no parent file declares it",
              "the name of a " + kind + " of a parent file",
              did_you_mean(key, parent_keys ? *parent_keys : *(parent_keys = keys_of(p))));
        }
        continue;  // removing what is not there: nothing to do
      }
      out.force_insert(key, it->second);
      out_.copy_subtree(child_, cp, cp);
    }
    return out;
  }

 private:
  static bool type_changes(const std::string& path, const YAML::Node& p, const YAML::Node& c) {
    if (path != "codelets" && path != "memories") return false;
    const YAML::Node pt = find_key(p, "type"), ct = find_key(c, "type");
    return pt.IsDefined() && ct.IsDefined() && pt.IsScalar() && ct.IsScalar() &&
           pt.Scalar() != ct.Scalar();
  }

  const LocationMap& child_;
  LocationMap& out_;
  Diagnostics& problems_;
  const std::string& child_file_;
  NodeArena& arena_;
};

FileDoc merge_docs(FileDoc parent, const FileDoc& child, const std::string& child_file,
                   Diagnostics& problems) {
  FileDoc r;
  r.locations = std::move(parent.locations);
  NodeArena arena;
  arena.join(parent.doc);
  arena.join(child.doc);
  Merger merger(child.locations, r.locations, problems, child_file, arena);
  r.doc = merger.merge(parent.doc, child.doc, "");
  if (const auto root = child.locations.find("")) r.locations.set("", *root);
  r.ok = parent.ok && child.ok;
  return r;
}

}  // namespace

FileDoc resolve_file(const std::string& path, const SourceLocation& included_from,
                     std::vector<std::string>& chain, std::vector<std::string>& files_read,
                     Diagnostics& problems) {
  std::error_code ec;
  const std::string canonical = fs::weakly_canonical(fs::path(path), ec).string();
  const std::string id = ec ? fs::absolute(path).lexically_normal().string() : canonical;
  if (std::find(chain.begin(), chain.end(), id) != chain.end()) {
    std::string cycle;
    bool on = false;
    for (std::size_t i = 0; i < chain.size(); ++i) {
      on = on || chain[i] == id;
      if (on) cycle += fs::path(chain[i]).filename().string() + " -> ";
    }
    cycle += fs::path(id).filename().string();
    problems.error(included_from, "extends cycle: " + cycle,
                   "a chain of parents that ends (no file may extend itself, even indirectly)");
    return {};
  }
  if (chain.size() >= kMaxExtendsDepth) {
    problems.error(included_from,
                   "extends chain longer than " + std::to_string(kMaxExtendsDepth) +
                       " files (from " + fs::path(chain.front()).filename().string() + ")",
                   "at most " + std::to_string(kMaxExtendsDepth) + " files in a chain of parents");
    return {};
  }
  if (++file_reads > kMaxFileReads) {
    if (file_reads == kMaxFileReads + 1)
      problems.error(included_from,
                     "extends reads more than " + std::to_string(kMaxFileReads) + " files for " +
                         fs::path(chain.empty() ? path : chain.front()).filename().string() +
                         " (a parent listed by many files is read once per listing)",
                     "fewer parents");
    return {};
  }
  FileDoc self = read_yaml_file(path, included_from, problems);
  if (!self.doc.IsDefined() || !self.doc.IsMap()) return self;
  if (std::find(files_read.begin(), files_read.end(), path) == files_read.end())
    files_read.push_back(path);

  const YAML::Node extends = find_key(self.doc, "extends");
  FileDoc child;
  child.doc = without_keys(self.doc, {"extends"});
  // The extends entries' locations serve the messages below; erased before returning.
  child.locations = std::move(self.locations);
  child.ok = self.ok;
  if (!extends.IsDefined() || extends.IsNull()) {
    child.locations.erase_subtree("extends");
    return child;
  }

  std::vector<std::pair<std::string, std::string>> parents;  // (entry, yaml path)
  if (extends.IsScalar()) {
    parents.emplace_back(extends.Scalar(), "extends");
  } else if (extends.IsSequence()) {
    for (std::size_t i = 0; i < extends.size(); ++i) {
      if (extends[i].IsScalar())
        parents.emplace_back(extends[i].Scalar(), item_path("extends", i));
      else
        problems.error(child.locations.locate(item_path("extends", i), path),
                       "an extends entry that is " + describe(extends[i]),
                       "the path of an architecture file");
    }
  } else {
    problems.error(child.locations.locate("extends", path), "extends is " + describe(extends),
                   "a file path or a list of file paths");
    child.locations.erase_subtree("extends");
    child.ok = false;
    return child;
  }

  chain.push_back(id);
  FileDoc base;
  bool have_base = false;
  bool parents_ok = true;
  for (const auto& [entry, entry_path] : parents) {
    const SourceLocation at = child.locations.locate(entry_path, path);
    if (entry.empty()) {
      problems.error(at, "empty extends entry", "the path of an architecture file");
      parents_ok = false;
      continue;
    }
    const fs::path resolved =
        fs::path(entry).is_absolute()
            ? fs::path(entry)
            : (fs::path(path).parent_path() / fs::path(entry)).lexically_normal();
    FileDoc parent = resolve_file(resolved.string(), at, chain, files_read, problems);
    if (!parent.doc.IsDefined() || !parent.doc.IsMap()) {
      parents_ok = false;
      continue;
    }
    // `name` and `description` describe the parent file only.
    parent.doc.reset(without_keys(parent.doc, {"name", "description"}));
    parent.locations.erase_subtree("name");
    parent.locations.erase_subtree("description");
    if (!have_base) {
      base = std::move(parent);
      have_base = true;
    } else {
      base = merge_docs(std::move(base), parent, resolved.string(), problems);
    }
  }
  chain.pop_back();
  child.locations.erase_subtree("extends");
  if (!parents_ok || !have_base) {
    child.ok = false;
    if (!have_base) return child;
  }
  FileDoc merged = merge_docs(std::move(base), child, path, problems);
  merged.ok = merged.ok && parents_ok;
  return merged;
}

std::optional<Architecture> read_architecture(const std::string& file,
                                              const std::vector<std::string>& overrides,
                                              const std::string& overrides_label,
                                              Diagnostics& problems) {
  std::vector<std::string> chain;
  std::vector<std::string> files_read;
  file_reads = 0;
  FileDoc resolved = resolve_file(file, {}, chain, files_read, problems);
  if (!resolved.ok || !resolved.doc.IsDefined() || !resolved.doc.IsMap()) return std::nullopt;
  apply_overrides(resolved.doc, resolved.locations, overrides, overrides_label, problems);

  Architecture arch;
  arch.file = file;
  arch.document = resolved.doc;
  arch.files = files_read;
  auto state = std::make_shared<ArchitectureState>();
  state->locations = std::move(resolved.locations);
  state->overrides_label = overrides_label;
  arch.state = state;
  const YAML::Node name = find_key(arch.document, "name");
  arch.name = name.IsDefined() && name.IsScalar() ? name.Scalar() : fs::path(file).stem().string();
  const YAML::Node model = find_key(arch.document, "model");
  arch.model = model.IsDefined() && model.IsScalar() ? model.Scalar() : std::string{};
  const YAML::Node run = find_key(arch.document, "run");
  arch.run = run.IsDefined() ? run : YAML::Node(YAML::NodeType::Null);
  return arch;
}

}  // namespace mindgraph::detail
