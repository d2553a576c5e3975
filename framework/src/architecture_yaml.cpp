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

#include "architecture_internal.hpp"

namespace mindgraph {
namespace detail {
namespace fs = std::filesystem;

namespace {
constexpr int kMaxDepth = 64;                  // architecture files are shallow
constexpr std::size_t kMaxNodes = 200000;      // after alias expansion
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;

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

SourceLocation with_path(SourceLocation where, const std::string& path) {
  where.yaml_path = path;
  return where;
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

/// Counts documents (their start marks) without building them.
struct DocumentCounter : YAML::EventHandler {
  std::vector<YAML::Mark> starts;
  bool stuck = false;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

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

  bool visit(const YAML::Node& n, const std::string& path, const SourceLocation* key,
             int depth) {
    if (++nodes_ > kMaxNodes) {
      if (!reported_size_)
        problems_.error(key ? *key : at(n, path),
                        "the document expands to more than " + std::to_string(kMaxNodes) +
                            " nodes (aliases repeated too often)",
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
      std::map<std::string, SourceLocation> seen;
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
                              (s->second.line > 0 ? " (first at line " +
                                                        std::to_string(s->second.line) + ")"
                                                  : std::string{}),
                          "each key once per mapping");
        } else {
          seen.emplace(name, kl);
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
const Located* LocationMap::find(const std::string& path) const {
  auto it = items_.find(path);
  return it == items_.end() ? nullptr : &it->second;
}

SourceLocation LocationMap::locate(const std::string& path,
                                   const std::string& fallback_file) const {
  std::string p = path;
  for (;;) {
    if (const Located* l = find(p)) return with_path(l->primary, path);
    if (p.empty()) break;
    p = parent_of(p);
  }
  return {fallback_file, 0, 0, path};
}

SourceLocation LocationMap::key_of(const std::string& path,
                                   const std::string& fallback_file) const {
  if (const Located* l = find(path); l && l->key.line > 0) return l->key;
  return locate(path, fallback_file);
}

SourceLocation LocationMap::value_of(const std::string& path,
                                     const std::string& fallback_file) const {
  if (const Located* l = find(path)) return l->value;
  return locate(path, fallback_file);
}

void LocationMap::erase_subtree(const std::string& path) {
  if (path.empty()) {
    items_.clear();
    return;
  }
  for (auto it = items_.lower_bound(path); it != items_.end();) {
    if (it->first.compare(0, path.size(), path) != 0) break;
    if (is_below(it->first, path)) it = items_.erase(it);
    else ++it;
  }
}

void LocationMap::copy_subtree(const LocationMap& from, const std::string& src,
                               const std::string& dst) {
  for (auto it = from.items_.lower_bound(src); it != from.items_.end(); ++it) {
    if (it->first.compare(0, src.size(), src) != 0) break;
    if (!is_below(it->first, src)) continue;
    const std::string renamed = dst + it->first.substr(src.size());
    Located l = it->second;
    l.key.yaml_path = l.value.yaml_path = l.primary.yaml_path = renamed;
    items_[renamed] = std::move(l);
  }
}

bool record_locations(const YAML::Node& node, const std::string& path,
                      const SourceLocation* key_location, const std::string& file,
                      bool use_marks, LocationMap& out, Diagnostics& problems) {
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
  if (!ec && size > kMaxFileBytes) {
    problems.error(whole, "file is too large (" + std::to_string(size) + " bytes)",
                   "an architecture file under 16 MiB");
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
    problems.error(whole, "file is too large (more than 16 MiB)",
                   "an architecture file under 16 MiB");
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
  // YAML::Load reads the first document. (Not LoadAll: in yaml-cpp 0.7 it loops forever,
  // allocating, on some malformed input such as "&a,"; see yaml-cpp PR #1319.)
  YAML::Node first;
  try {
    first = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    problems.error({path, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                    e.mark.column >= 0 ? e.mark.column + 1 : 0, ""},
                   "YAML syntax error: " + e.msg, "valid YAML");
    return r;
  }
  // Count the documents with a bounded event pass (a second document is an error, and so
  // is a syntax error in it).
  DocumentCounter counter;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (counter.starts.size() < 3 && parser.HandleNextDocument(counter)) {
      const auto n = counter.starts.size();
      if (n >= 2 && counter.starts[n - 1].pos <= counter.starts[n - 2].pos) {
        counter.stuck = true;  // no progress: the parser cannot read this input
        break;
      }
    }
  } catch (const YAML::Exception& e) {
    problems.error({path, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                    e.mark.column >= 0 ? e.mark.column + 1 : 0, ""},
                   "YAML syntax error: " + e.msg, "valid YAML");
    return r;
  }
  const bool has_content = std::any_of(text.begin(), text.end(), [](unsigned char c) {
    return !std::isspace(c);
  }) && !only_comments(text);
  if (counter.stuck || (first.IsNull() && has_content && counter.starts.size() != 1)) {
    const YAML::Mark m = counter.starts.empty() ? YAML::Mark::null_mark() : counter.starts.back();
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
  if (counter.starts.size() > 1) {
    const YAML::Mark m = counter.starts[1];
    problems.error({path, m.line >= 0 ? m.line + 1 : 0, 0, ""},
                   "the file holds " + std::to_string(counter.starts.size()) +
                       (counter.starts.size() >= 3 ? " or more" : "") + " YAML documents",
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
                                const std::vector<std::string>& files) {
  const auto rank = [&](const Diagnostic& d) -> std::size_t {
    if (d.where.file.empty() || d.where.file == "--set") return 0;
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

}  // namespace detail

SourceLocation Architecture::locate(const std::string& yaml_path) const {
  if (state) return state->locations.locate(yaml_path, file);
  return {file, 0, 0, yaml_path};
}

}  // namespace mindgraph
