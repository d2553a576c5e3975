// `--set path=value`: command-line overrides, applied to the resolved document (after
// extends) in the order given. The value is parsed as YAML. Path syntax: keys separated by
// '.', list items by [index] (docs/yaml-reference.md, "Overrides").
//   world.recharge=[1,2,3,4]   codelets.learner.params.alpha=0.001
//   world.stations[0].recharge=2   codelets.liking=~   (null removes the entry)
// Every key on the way must exist, except keys the schema knows at that place (params,
// inputs, bindings, ...) and anything below `world`, which are created; [index] may be one
// past the end to append.
#include <algorithm>
#include <cctype>

#include "architecture_internal.hpp"
#include "mindgraph/architecture_sections.hpp"

namespace mindgraph::detail {
namespace {

struct Segment {
  bool is_index = false;
  std::string key;
  std::size_t index = 0;
};

/// Where an override's problem is: no file line, the overrides' label (`--set` on the
/// command line, LoadOptions::overrides_label) and the YAML path it sets.
SourceLocation cmd(const std::string& label, const std::string& path = {}) {
  return SourceLocation{label, 0, 0, path};
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

/// Parses "a.b[2].c"; empty result and `error` set on bad syntax.
std::vector<Segment> parse_path(const std::string& text, std::string& error) {
  std::vector<Segment> out;
  std::size_t i = 0;
  bool expect_key = true;
  while (i < text.size()) {
    if (text[i] == '[') {
      const auto close = text.find(']', i);
      if (close == std::string::npos) {
        error = "unclosed '['";
        return {};
      }
      const std::string digits = text.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 ||
          !std::all_of(digits.begin(), digits.end(),
                       [](unsigned char ch) { return std::isdigit(ch) != 0; })) {
        error = "'[" + digits + "]' is not a list index";
        return {};
      }
      if (out.empty()) {
        error = "a path cannot start with an index";
        return {};
      }
      out.push_back({true, {}, static_cast<std::size_t>(std::stoul(digits))});
      i = close + 1;
      expect_key = false;
      continue;
    }
    if (text[i] == '.') {
      if (expect_key) {
        error = "empty key";
        return {};
      }
      ++i;
      expect_key = true;
      continue;
    }
    if (!expect_key) {
      error = "expected '.' or '[' after ']'";
      return {};
    }
    std::size_t j = i;
    while (j < text.size() && text[j] != '.' && text[j] != '[' && text[j] != ']') ++j;
    if (j < text.size() && text[j] == ']') {
      error = "unexpected ']'";
      return {};
    }
    out.push_back({false, text.substr(i, j - i), 0});
    i = j;
    expect_key = false;
  }
  if (expect_key) {
    error = out.empty() ? "empty path" : "the path ends with '.'";
    return {};
  }
  return out;
}

std::string path_string(const std::vector<Segment>& segs, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i)
    out = segs[i].is_index ? item_path(out, segs[i].index) : child_path(out, segs[i].key);
  return out;
}

class Setter {
 public:
  Setter(const std::vector<Segment>& segs, const YAML::Node& value, Diagnostics& problems,
         const std::string& text, const std::string& label, NodeArena& arena)
      : segs_(segs),
        value_(value),
        problems_(problems),
        text_(text),
        label_(label),
        arena_(arena) {}

  /// A copy of `node` with the value set at segs_[i..]; nothing on error (reported).
  std::optional<YAML::Node> set(const YAML::Node& node, std::size_t i) {
    const Segment& seg = segs_[i];
    const bool last = i + 1 == segs_.size();
    const std::string here = path_string(segs_, i);  // the path of `node`
    const std::string full = path_string(segs_, i + 1);
    if (seg.is_index) {
      if (!node.IsDefined() || !node.IsSequence()) {
        fail(full, "'" + here + "' is " + describe(node) + ", not a list", "a path to a list");
        return std::nullopt;
      }
      if (seg.index > node.size() || (!last && seg.index == node.size())) {
        fail(full,
             "index " + std::to_string(seg.index) + " is out of range: '" + here + "' has " +
                 std::to_string(node.size()) + " items",
             "an index below " + std::to_string(node.size()) +
                 (last ? " (or " + std::to_string(node.size()) + " to append)" : std::string{}));
        return std::nullopt;
      }
      YAML::Node out = arena_.list();
      for (std::size_t k = 0; k < node.size(); ++k) {
        if (k != seg.index) {
          out.push_back(node[k]);
          continue;
        }
        if (last) {
          out.push_back(value_);
        } else {
          auto inner = set(node[k], i + 1);
          if (!inner) return std::nullopt;
          out.push_back(*inner);
        }
      }
      if (seg.index == node.size()) out.push_back(value_);
      return out;
    }

    YAML::Node map = node;
    if (!node.IsDefined() || node.IsNull()) {
      map.reset(arena_.map());
    } else if (!node.IsMap()) {
      fail(full, "'" + here + "' is " + describe(node) + ", not a mapping",
           "a path through mappings");
      return std::nullopt;
    }
    const YAML::Node current = find_key(map, seg.key);
    YAML::Node replacement;
    bool remove = false;
    if (last) {
      if (value_.IsNull()) {
        remove = true;
        if (!current.IsDefined() && (here == "codelets" || here == "memories")) {
          fail(full,
               "nothing to remove: there is no " +
                   std::string(here == "codelets" ? "codelet" : "memory") + " '" + seg.key + "'",
               "an existing name", did_you_mean(seg.key, keys_of(map)));
          return std::nullopt;
        }
      } else {
        replacement = value_;
      }
    } else {
      YAML::Node next = current;
      if ((!current.IsDefined() || current.IsNull()) && segs_[i + 1].is_index) {
        fail(full + "[" + std::to_string(segs_[i + 1].index) + "]",
             "'" + full + "' does not exist, so it has no item " +
                 std::to_string(segs_[i + 1].index),
             "an existing list, or the whole list: " + full + "=[...]",
             did_you_mean(seg.key, keys_of(map)));
        return std::nullopt;
      }
      if (!current.IsDefined() || current.IsNull()) {
        const std::vector<std::string> known = schema_children(here);
        // The world type and the sections of the layers above check their own keys.
        const bool creatable = full.rfind("world.", 0) == 0 ||
                               is_architecture_section(full.substr(0, full.find('.'))) ||
                               std::find(known.begin(), known.end(), seg.key) != known.end();
        if (!creatable) {
          std::vector<std::string> candidates = keys_of(map);
          candidates.insert(candidates.end(), known.begin(), known.end());
          fail(full,
               "'" + (here.empty() ? std::string("(top level)") : here) + "' has no '" + seg.key +
                   "'",
               candidates.empty() ? std::string("an existing key") : "one of " + join(keys_of(map)),
               did_you_mean(seg.key, candidates));
          return std::nullopt;
        }
        next.reset(arena_.map());
        created_.push_back(full);
      }
      auto inner = set(next, i + 1);
      if (!inner) return std::nullopt;
      replacement = *inner;
    }
    YAML::Node out = arena_.map();
    bool placed = false;
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string key = it->first.Scalar();
      if (key == seg.key) {
        if (!placed && !remove) out.force_insert(key, replacement);
        placed = true;
      } else {
        out.force_insert(key, it->second);
      }
    }
    if (!placed && !remove) out.force_insert(seg.key, replacement);
    return out;
  }

  const std::vector<std::string>& created() const { return created_; }

 private:
  void fail(const std::string& path, std::string message, std::string expected,
            std::string hint = {}) {
    problems_.error(cmd(label_, path), label_ + " '" + text_ + "': " + std::move(message),
                    std::move(expected), std::move(hint));
  }

  const std::vector<Segment>& segs_;
  const YAML::Node& value_;
  Diagnostics& problems_;
  const std::string& text_;
  const std::string& label_;
  NodeArena& arena_;
  std::vector<std::string> created_;
};

}  // namespace

void apply_overrides(YAML::Node& doc, LocationMap& locations,
                     const std::vector<std::string>& overrides, const std::string& label,
                     Diagnostics& problems) {
  for (const std::string& text : overrides) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) {
      problems.error(cmd(label), label + " '" + text + "': no '='",
                     "path=value, e.g. world.metabolism=fast");
      continue;
    }
    const std::string path_text = trim(text.substr(0, eq));
    const std::string value_text = text.substr(eq + 1);
    std::string syntax_error;
    const std::vector<Segment> segs = parse_path(path_text, syntax_error);
    if (segs.empty()) {
      problems.error(
          cmd(label), label + " '" + text + "': bad path: " + syntax_error,
          "keys separated by '.', list items as [index], e.g. world.stations[0].recharge");
      continue;
    }
    const std::string canonical = path_string(segs, segs.size());
    if (!segs[0].is_index && segs[0].key == "extends") {
      problems.error(cmd(label, canonical), label + " '" + text + "': extends cannot be overridden",
                     "a key of the resolved document (extends is resolved before " + label + ")");
      continue;
    }
    YAML::Node value;
    try {
      value = YAML::Load(value_text);
    } catch (const YAML::Exception& e) {
      problems.error(cmd(label, canonical),
                     label + " '" + text + "': the value is not valid YAML: " + e.msg,
                     "a YAML value, e.g. 0.001, fast, [1, 2, 3] or {x: 1}");
      continue;
    }
    if (!value.IsDefined()) value = YAML::Node(YAML::NodeType::Null);
    Diagnostics local;
    LocationMap value_locations;
    const SourceLocation key_loc = cmd(label, canonical);
    if (!record_locations(value, canonical, &key_loc, label, false, value_locations, local)) {
      for (const auto& d : local.items()) problems.add(d);
      continue;
    }
    NodeArena arena;
    arena.join(doc);
    arena.join(value);
    Setter setter(segs, value, problems, text, label, arena);
    auto updated = setter.set(doc, 0);
    if (!updated) continue;
    doc.reset(*updated);  // rebinds (operator= would write into the old root)
    locations.erase_subtree(canonical);
    if (!value.IsNull()) locations.copy_subtree(value_locations, canonical, canonical);
    for (const auto& p : setter.created())
      if (!locations.find(p))
        locations.set(p, Located{cmd(label, p), cmd(label, p), cmd(label, p)});
  }
}

}  // namespace mindgraph::detail
