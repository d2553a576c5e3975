// Reading architecture files: parsing, the location table (which file, line and column
// defined each YAML path), and the helpers the other loader phases share.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <unordered_map>

#include "architecture_internal.hpp"

namespace mindgraph {
namespace detail {
namespace fs = std::filesystem;

namespace {

bool is_below(const std::string& candidate, const std::string& path) {
  if (path.empty()) return true;
  if (candidate.compare(0, path.size(), path) != 0) return false;
  return candidate.size() == path.size() || candidate[path.size()] == '.' ||
         candidate[path.size()] == '[';
}

std::string parent_of(const std::string& path) {
  if (path.empty()) return {};
  if (path.back() == ']') {
    const auto open = path.rfind('[');
    return open == std::string::npos ? std::string{} : path.substr(0, open);
  }
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string{} : path.substr(0, dot);
}

std::vector<std::string> yaml_files_near(const fs::path& missing) {
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path dir = missing.parent_path().empty() ? fs::path(".") : missing.parent_path();
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (ec) break;
    const auto ext = entry.path().extension().string();
    if (ext == ".yaml" || ext == ".yml") out.push_back(entry.path().filename().string());
  }
  return out;
}

/// Only comments, blank lines and document markers.
bool only_comments(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    if (line.compare(b, 3, "---") == 0 || line.compare(b, 3, "...") == 0) {
      const auto rest = line.find_first_not_of(" \t\r", b + 3);
      if (rest == std::string::npos || line[rest] == '#') continue;
    }
    return false;
  }
  return true;
}

class Walk {
 public:
  Walk(const std::string& file, bool use_marks, LocationMap& out, Diagnostics& problems)
      : file_(file), use_marks_(use_marks), out_(out), problems_(problems) {}

  bool visit(const YAML::Node& n, const std::string& path, const SourceLocation* key, int depth) {
    // (A file's nodes and depth are bounded by scan_yaml() before it is built; these
    // checks bound what --set values and merged documents add.)
    if (++nodes_ > kMaxNodes) {
      if (!reported_size_)
        problems_.error(key ? *key : at(n, path),
                        "the document expands to more than " + std::to_string(kMaxNodes) +
                            " values (limit of nodes, aliases expanded)",
                        "a smaller document");
      reported_size_ = true;
      return false;
    }
    if (depth > kMaxDepth) {
      SourceLocation where = key ? *key : at(n, path);
      if (where.yaml_path.size() > 80) where.yaml_path = where.yaml_path.substr(0, 77) + "...";
      problems_.error(where,
                      "nesting deeper than " + std::to_string(kMaxDepth) +
                          " levels (or an alias that contains itself)",
                      "a shallower document");
      return false;
    }
    Located loc;
    if (key) loc.key = *key;
    loc.value = at(n, path);
    // An empty value's mark points at the next token; the key's line is the useful one.
    if (key && (n.IsNull() || loc.value.line == 0)) loc.value = *key;
    loc.primary = (key && (n.IsMap() || n.IsSequence())) ? *key : loc.value;
    out_.set(path, loc);
    bool ok = true;
    if (n.IsMap()) {
      std::unordered_map<std::string, int> seen;  // key -> its line
      for (auto it = n.begin(); it != n.end(); ++it) {
        if (!it->first.IsScalar()) {
          problems_.error(at(it->first, path),
                          "a key that is " + describe(it->first) + " in '" +
                              (path.empty() ? std::string("(top level)") : path) + "'",
                          "plain names as keys");
          continue;
        }
        const std::string name = it->first.Scalar();
        const std::string cp = child_path(path, name);
        const SourceLocation kl = at(it->first, cp);
        if (auto s = seen.find(name); s != seen.end()) {
          problems_.error(kl,
                          "key '" + name + "' appears twice" +
                              (s->second > 0 ? " (first at line " + std::to_string(s->second) + ")"
                                             : std::string{}),
                          "each key once per mapping");
        } else {
          seen.emplace(name, kl.line);
        }
        ok = visit(it->second, cp, &kl, depth + 1) && ok;
        if (reported_size_) return false;
      }
    } else if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i) {
        ok = visit(n[i], item_path(path, i), nullptr, depth + 1) && ok;
        if (reported_size_) return false;
      }
    }
    return ok;
  }

 private:
  SourceLocation at(const YAML::Node& n, const std::string& path) const {
    if (!use_marks_ || !n.IsDefined()) return {file_, 0, 0, path};
    const YAML::Mark m = n.Mark();
    return {file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, path};
  }

  const std::string& file_;
  bool use_marks_;
  LocationMap& out_;
  Diagnostics& problems_;
  std::size_t nodes_ = 0;
  bool reported_size_ = false;
};
}  // namespace

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  std::string s = n.Scalar();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return "'" + s + "'";
}

YAML::Node find_key(const YAML::Node& map, const std::string& key) {
  if (!map.IsDefined() || !map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

std::vector<std::string> keys_of(const YAML::Node& map) {
  std::vector<std::string> out;
  if (!map.IsDefined() || !map.IsMap()) return out;
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar()) out.push_back(it->first.Scalar());
  return out;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) out += separator;
    out += s;
  }
  return out;
}

// --- LocationMap ---------------------------------------------------------------------------
LocationMap::Mark LocationMap::mark_of(const SourceLocation& where) {
  std::uint32_t index = 0;
  while (index < files_.size() && files_[index] != where.file) ++index;  // a few files
  if (index == files_.size()) files_.push_back(where.file);
  return {index, where.line, where.column};
}

SourceLocation LocationMap::location_of(const Mark& mark, const std::string& path) const {
  return {mark.file < files_.size() ? files_[mark.file] : std::string{}, mark.line, mark.column,
          path};
}

Located LocationMap::located(const Entry& e, const std::string& path) const {
  return {location_of(e.key, path), location_of(e.value, path), location_of(e.primary, path)};
}

void LocationMap::set(const std::string& path, const Located& where) {
  items_[path] = Entry{mark_of(where.key), mark_of(where.value), mark_of(where.primary)};
}

std::optional<Located> LocationMap::find(const std::string& path) const {
  auto it = items_.find(path);
  if (it == items_.end()) return std::nullopt;
  return located(it->second, path);
}

SourceLocation LocationMap::locate(const std::string& path,
                                   const std::string& fallback_file) const {
  std::string p = path;
  for (;;) {
    if (auto it = items_.find(p); it != items_.end()) return location_of(it->second.primary, path);
    if (p.empty()) break;
    p = parent_of(p);
  }
  return {fallback_file, 0, 0, path};
}

SourceLocation LocationMap::key_of(const std::string& path,
                                   const std::string& fallback_file) const {
  if (auto it = items_.find(path); it != items_.end() && it->second.key.line > 0)
    return location_of(it->second.key, path);
  return locate(path, fallback_file);
}

SourceLocation LocationMap::value_of(const std::string& path,
                                     const std::string& fallback_file) const {
  if (auto it = items_.find(path); it != items_.end()) return location_of(it->second.value, path);
  return locate(path, fallback_file);
}

void LocationMap::erase_subtree(const std::string& path) {
  if (path.empty()) {
    items_.clear();
    return;
  }
  for (auto it = items_.lower_bound(path); it != items_.end();) {
    if (it->first.compare(0, path.size(), path) != 0) break;
    if (is_below(it->first, path))
      it = items_.erase(it);
    else
      ++it;
  }
}

void LocationMap::copy_subtree(const LocationMap& from, const std::string& src,
                               const std::string& dst) {
  std::vector<std::uint32_t> file_ids(from.files_.size(), UINT32_MAX);  // from's -> ours
  const auto translate = [&](Mark m) {
    if (m.file < file_ids.size()) {
      if (file_ids[m.file] == UINT32_MAX)
        file_ids[m.file] = mark_of({from.files_[m.file], 0, 0, {}}).file;
      m.file = file_ids[m.file];
    }
    return m;
  };
  for (auto it = from.items_.lower_bound(src); it != from.items_.end(); ++it) {
    if (it->first.compare(0, src.size(), src) != 0) break;
    if (!is_below(it->first, src)) continue;
    const Entry& e = it->second;
    items_[dst + it->first.substr(src.size())] =
        Entry{translate(e.key), translate(e.value), translate(e.primary)};
  }
}

bool record_locations(const YAML::Node& node, const std::string& path,
                      const SourceLocation* key_location, const std::string& file, bool use_marks,
                      LocationMap& out, Diagnostics& problems) {
  Walk walk(file, use_marks, out, problems);
  return walk.visit(node, path, key_location, 0);
}

// --- reading one file ------------------------------------------------------------------------
FileDoc read_yaml_file(const std::string& path, const SourceLocation& included_from,
                       Diagnostics& problems) {
  FileDoc r;
  const bool included = !included_from.file.empty();
  const SourceLocation whole{path, 0, 0, ""};
  std::error_code ec;
  const fs::path p(path);
  if (!fs::exists(p, ec)) {
    const std::string hint = did_you_mean(p.filename().string(), yaml_files_near(p));
    if (included)
      problems.error(included_from, "extends file '" + path + "' not found",
                     "an architecture file, relative to the file that extends it", hint);
    else
      problems.error(whole, "architecture file not found", "an existing YAML file", hint);
    return r;
  }
  if (fs::is_directory(p, ec)) {
    problems.error(included ? included_from : whole, "'" + path + "' is a directory",
                   "an architecture file");
    return r;
  }
  // Limit (robustness): only regular files, read up to the size cap. A device or a FIFO
  // (extends: /dev/zero, /dev/stdin) would otherwise be read forever.
  if (!fs::is_regular_file(p, ec)) {
    problems.error(included ? included_from : whole, "'" + path + "' is not a regular file",
                   "an architecture file");
    return r;
  }
  const auto size = fs::file_size(p, ec);
  const std::string byte_limit = "limit of bytes: 16 MiB, 16777216 bytes";
  if (!ec && size > kMaxFileBytes) {
    problems.error(whole,
                   "file is too large: " + std::to_string(size) + " bytes (" + byte_limit + ")",
                   "an architecture file of at most 16 MiB");
    return r;
  }

  std::ifstream in(p, std::ios::binary);
  if (!in) {
    problems.error(included ? included_from : whole, "cannot read '" + path + "'",
                   "a readable file");
    return r;
  }
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= kMaxFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxFileBytes) {  // grew since file_size()
    problems.error(whole, "file is too large: more than 16 MiB (" + byte_limit + ")",
                   "an architecture file of at most 16 MiB");
    return r;
  }
  if (text.find('\0') != std::string::npos) {
    // yaml-cpp stops reading at a NUL and would report a confusing position; name it.
    const auto at = text.find('\0');
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    problems.error({path, line, 0, ""}, "the file contains a NUL byte (binary data?)",
                   "a YAML text file");
    return r;
  }
  // Limits before anything is built (yaml_scan.cpp). One pass over the bytes bounds the
  // nodes and finds deep flows and other documents; only when the bound exceeds the node
  // limit, or an alias may expand, or a second document may follow, does the event pass
  // (a parse that builds nothing) run before YAML::Load, to stop at the first limit hit.
  // (YAML::Load, not LoadAll: in yaml-cpp 0.7 LoadAll loops forever, allocating, on some
  // malformed input such as "&a,"; see yaml-cpp PR #1319.)
  const auto syntax_error = [&](const YAML::Exception& e) {
    problems.error({path, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                    e.mark.column >= 0 ? e.mark.column + 1 : 0, ""},
                   "YAML syntax error: " + e.msg, "valid YAML");
  };
  const TextSummary summary = summarize_text(text);
  if (summary.flow_depth > kMaxFlowDepthScanned) {
    problems.error({path, summary.deepest.line + 1, summary.deepest.column + 1, ""},
                   "nesting deeper than " + std::to_string(kMaxDepth) +
                       " levels ('[' or '{' open " + "more than " +
                       std::to_string(kMaxFlowDepthScanned) + " levels deep here; limit of depth)",
                   "a shallower document (architecture files nest a few levels)");
    return r;
  }
  YamlScan counter;
  bool scanned = false;
  const auto scan = [&] {
    scanned = true;
    try {
      counter = scan_yaml(text, path, problems);
    } catch (const YAML::Exception& e) {
      syntax_error(e);
      return false;
    }
    return !counter.limited;
  };
  if ((summary.node_bound > kMaxNodes || summary.has_alias_mark || summary.more_documents) &&
      !scan())
    return r;
  YAML::Node first;
  try {
    first = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    syntax_error(e);
    return r;
  }
  // Without the event pass there is one document, or none when Load found no value: the
  // event pass then tells an empty document from one the parser cannot read.
  if (!scanned) {
    if (first.IsDefined() && !first.IsNull())
      counter.document_starts.push_back(YAML::Mark::null_mark());
    else if (!scan())
      return r;
  }
  const bool has_content =
      std::any_of(text.begin(), text.end(), [](unsigned char c) { return !std::isspace(c); }) &&
      !only_comments(text);
  if (counter.stuck || (first.IsNull() && has_content && counter.document_starts.size() != 1)) {
    const YAML::Mark m =
        counter.document_starts.empty() ? YAML::Mark::null_mark() : counter.document_starts.back();
    problems.error({path, m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 0, ""},
                   "YAML syntax error: the parser cannot read this document", "valid YAML");
    return r;
  }
  if (!first.IsDefined() || first.IsNull()) {
    problems.error(whole,
                   has_content ? std::string("the document has no value (only a null)")
                               : std::string("the file is empty"),
                   "a mapping of top-level keys (name, memories, codelets, ...)");
    return r;
  }
  if (counter.document_starts.size() > 1) {
    const YAML::Mark m = counter.document_starts[1];
    problems.error({path, m.line >= 0 ? m.line + 1 : 0, 0, ""},
                   "the file holds " + std::to_string(counter.document_starts.size()) +
                       (counter.document_starts.size() >= 3 ? " or more" : "") + " YAML documents",
                   "one document (no second '---')");
  }
  const YAML::Node& doc = first;
  if (!doc.IsMap()) {
    const YAML::Mark m = doc.Mark();
    problems.error({path, m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 0, ""},
                   "the document is " + describe(doc) +
                       (doc.IsSequence() || doc.IsMap() ? std::string{} : " (a single value)"),
                   "a mapping of top-level keys (name, memories, codelets, ...)");
    return r;
  }
  r.doc = doc;
  r.ok = record_locations(r.doc, "", nullptr, path, true, r.locations, problems);
  return r;
}

std::vector<Diagnostic> ordered(const std::vector<Diagnostic>& items,
                                const std::vector<std::string>& files,
                                const std::string& overrides_label) {
  const auto rank = [&](const Diagnostic& d) -> std::size_t {
    if (d.where.file.empty() || d.where.file == overrides_label) return 0;
    const auto it = std::find(files.begin(), files.end(), d.where.file);
    return it == files.end() ? files.size() + 1 : static_cast<std::size_t>(it - files.begin()) + 1;
  };
  std::vector<Diagnostic> out(items.begin(), items.end());
  std::stable_sort(out.begin(), out.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    const auto ra = rank(a), rb = rank(b);
    if (ra != rb) return ra < rb;
    if (a.where.file != b.where.file) return a.where.file < b.where.file;
    if (a.where.line != b.where.line) return a.where.line < b.where.line;
    return a.where.column < b.where.column;
  });
  std::set<std::string> seen;
  std::vector<Diagnostic> unique;
  for (auto& d : out)
    if (seen.insert(d.str()).second) unique.push_back(std::move(d));
  return unique;
}

const std::string& overrides_label(const Architecture& arch) {
  static const std::string command_line = "--set";
  return arch.state ? arch.state->overrides_label : command_line;
}

}  // namespace detail

SourceLocation Architecture::locate(const std::string& yaml_path) const {
  if (state) return state->locations.locate(yaml_path, file);
  return {file, 0, 0, yaml_path};
}

}  // namespace mindgraph
