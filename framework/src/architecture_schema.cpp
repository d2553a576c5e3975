// The schema of architecture files (one table, which docs/yaml-reference.md documents and
// a test compares against it) and the checks that turn a resolved document into a Plan:
// keys, value types, memory types and container policies, codelet types and parameters
// (against the manifests), reads that nobody writes, and run bindings. Checks the Mind
// makes when a codelet is added (ports, memory types, writers, required parameters) are
// left to it; parameters and thresholds are checked here because only here is each value's
// own line known (the Mind would report them at the codelet's line).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "architecture_internal.hpp"
#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/safe_name.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph {

const std::vector<SchemaKey>& architecture_schema() {
  static const std::vector<SchemaKey> schema = {
      {"name", "string", "the file's stem",
       "Experiment name (run.json's \"experiment\", the results folder results/NAME): 1 to "
       "64 letters, digits, '.', '_' or '-', not starting with '.'. Not inherited through "
       "extends."},
      {"model", "string", "\"\"", "Free text naming the model, e.g. M2. Inherited."},
      {"description", "string", "\"\"", "Free text. Not inherited through extends."},
      {"extends", "string or list of strings", "none",
       "Parent file(s), relative to this file; merged in order, then this file on top."},
      {"plugins", "list of strings", "[]",
       "Plugins (native code, loaded only with consent): names, found as lib<name>.so in "
       "the plugin search path (MINDGRAPH_PLUGIN_PATH, then the installed plugin folder); "
       "with --allow-plugins also library paths, relative to the file that lists them. "
       "Concatenated through extends."},
      {"world", "mapping", "none (no world)",
       "The environment: `type` and the world type's keys, checked against its manifest "
       "(`mindgraph worlds`, docs/worlds.md)."},
      {"world.type", "string", "required", "Registered world type, e.g. grid (docs/worlds.md)."},
      {"memories", "mapping", "{}", "Memory declarations, in declaration order."},
      {"memories.<name>", "type name or mapping", "",
       "A memory; `name: double` is short for `name: {type: double}`. `~` removes a "
       "parent's memory."},
      {"memories.<name>.type", "string", "required",
       "Registered memory type: bool, int, double, string, vector, matrix or a user type."},
      {"memories.<name>.initial", "value of the memory's type", "the type's default value",
       "Initial value. Not for containers."},
      {"memories.<name>.container", "string", "none (a plain memory)",
       "Makes the memory a container with this read policy: max, min, random_flat, "
       "random_proportional, max_stable, min_stable, random_flat_stable, "
       "random_proportional_stable, iterate."},
      {"memories.<name>.external", "bool", "false",
       "Written from outside codelets (e.g. by the run protocol): a read with no writer "
       "codelet is then not an error."},
      {"memories.<name>.group", "string", "none", "Memory group (Mind::memory_group)."},
      {"memories.<name>.groups", "list of strings", "[]", "Several memory groups."},
      {"codelets", "mapping", "{}", "Codelet declarations, in declaration order."},
      {"codelets.<name>", "mapping", "", "A codelet. `~` removes a parent's codelet."},
      {"codelets.<name>.type", "string", "required",
       "Registered codelet type (`mindgraph codelets` lists them)."},
      {"codelets.<name>.params", "mapping", "{}", "Parameters, checked against the manifest."},
      {"codelets.<name>.params.<param>", "as the manifest declares", "the manifest's default",
       "One parameter: type, range and choices from the manifest; NaN and infinities are "
       "errors. A modulable parameter may instead be {memory: NAME}."},
      {"codelets.<name>.params.<param>.memory", "string", "required",
       "The double memory that feeds a modulable parameter, read each cycle like an input "
       "(the codelet runs after the memory's writer); its value is clamped into the "
       "parameter's range."},
      {"codelets.<name>.params.<param>.previous", "bool", "false",
       "Read the memory's value of the previous cycle: the codelet runs before the "
       "memory's writer."},
      {"codelets.<name>.inputs", "mapping", "{}", "Input ports: port -> memory."},
      {"codelets.<name>.inputs.<port>", "memory name or mapping", "",
       "The memory the port reads (current cycle)."},
      {"codelets.<name>.inputs.<port>.memory", "string", "required", "The memory the port reads."},
      {"codelets.<name>.inputs.<port>.previous", "bool", "false",
       "Read the previous cycle's value: the codelet runs before the memory's writer (the "
       "way to close a feedback loop)."},
      {"codelets.<name>.outputs", "mapping", "{}", "Output ports: port -> memory."},
      {"codelets.<name>.outputs.<port>", "memory name", "",
       "The memory the port writes (a container: this codelet's own member)."},
      {"codelets.<name>.broadcast", "list of memory names", "[]",
       "Memories the codelet may read without ordering (CST's broadcast list)."},
      {"codelets.<name>.group", "string", "none", "Codelet group (Mind::codelet_group)."},
      {"codelets.<name>.groups", "list of strings", "[]", "Several codelet groups."},
      {"codelets.<name>.threshold", "number in [0, 1]", "0",
       "proc() runs when the activation is >= this."},
      {"codelets.<name>.enabled", "bool", "true", "A disabled codelet never runs."},
      {"codelets.<name>.run_mode", "cycle or on_change", "cycle",
       "on_change: publish-subscribe, runs only when an input changed."},
      {"codelets.<name>.time_step_ms", "number > 0", "1", "Threaded mode: pause between two runs."},
  };
  return schema;
}

namespace detail {
namespace {

std::vector<std::string> split_dots(const std::string& path) {
  std::vector<std::string> out;
  if (path.empty()) return out;
  std::size_t start = 0;
  for (;;) {
    const auto dot = path.find('.', start);
    out.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

bool is_placeholder(const std::string& segment) {
  return !segment.empty() && segment.front() == '<' && segment.back() == '>';
}

bool prefix_matches(const std::vector<std::string>& pattern,
                    const std::vector<std::string>& concrete) {
  if (pattern.size() < concrete.size()) return false;
  for (std::size_t i = 0; i < concrete.size(); ++i)
    if (!is_placeholder(pattern[i]) && pattern[i] != concrete[i]) return false;
  return true;
}

}  // namespace

namespace {
/// The schema's paths split at the dots, once (schema_children runs per declaration).
const std::vector<std::vector<std::string>>& schema_patterns() {
  static const auto patterns = [] {
    std::vector<std::vector<std::string>> out;
    for (const auto& key : architecture_schema()) out.push_back(split_dots(key.path));
    return out;
  }();
  return patterns;
}
}  // namespace

std::vector<std::string> schema_children(const std::string& concrete_path) {
  const auto concrete = split_dots(concrete_path);
  std::vector<std::string> out;
  // Sections owned by the layers above (run:, record:) are top-level keys too; their
  // insides are theirs to check.
  if (concrete.empty())
    for (const auto& section : architecture_sections()) out.push_back(section.key);
  for (const auto& pattern : schema_patterns()) {
    if (pattern.size() != concrete.size() + 1 || !prefix_matches(pattern, concrete)) continue;
    if (!is_placeholder(pattern.back())) out.push_back(pattern.back());
  }
  return out;
}

bool schema_has(const std::string& concrete_path) {
  const auto concrete = split_dots(concrete_path);
  if (!concrete.empty() && is_architecture_section(concrete.front())) return true;
  for (const auto& pattern : schema_patterns()) {
    if (pattern.size() == concrete.size() && prefix_matches(pattern, concrete)) return true;
  }
  return false;
}

namespace {
namespace fs = std::filesystem;

bool valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '_' || c == '-';
  });
}

/// A node as short flow YAML, for messages: [1, two, 3].
std::string short_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return describe(n);
  YAML::Emitter out;
  out << YAML::Flow << n;
  std::string s = out.good() ? std::string(out.c_str()) : describe(n);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string value_example(const std::string& type) {
  if (type == "bool") return "true or false";
  if (type == "int") return "an integer";
  if (type == "double") return "a number";
  if (type == "string") return "a string";
  if (type == "vector") return "a list of numbers, e.g. [0, 1.5]";
  if (type == "matrix") return "a list of rows of equal length, e.g. [[1, 0], [0, 1]]";
  return "a value of type " + type;
}

// --- YAML -> parameter values, by the type the manifest declares ---------------------------
struct Converted {
  std::optional<ParamValue> value;
  std::string why;       // when !value
  std::string sub_path;  // element that failed, relative (e.g. "[2]")
};

std::optional<double> to_double(const YAML::Node& n) {
  if (!n.IsScalar()) return std::nullopt;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
  }
  try {
    return static_cast<double>(n.as<std::int64_t>());  // 0x10
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

std::optional<std::int64_t> to_int(const YAML::Node& n) {
  if (!n.IsScalar()) return std::nullopt;
  try {
    return n.as<std::int64_t>();
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

std::optional<bool> to_bool(const YAML::Node& n) {
  if (!n.IsScalar()) return std::nullopt;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

Converted convert_param(const YAML::Node& n, const ParamSpec& spec) {
  Converted r;
  const auto shape_error = [&](const std::string& wanted) {
    r.why = "expected " + wanted + ", found " + describe(n);
    return r;
  };
  if (!n.IsDefined() || n.IsNull()) return shape_error("a " + spec.expectation());
  switch (spec.type) {
    case ParamType::Bool:
      if (!n.IsScalar()) return shape_error("a bool");
      if (auto b = to_bool(n))
        r.value = *b;
      else
        r.value = n.Scalar();  // check() names what was found
      return r;
    case ParamType::Int:
      if (!n.IsScalar()) return shape_error("an " + spec.expectation());
      if (auto i = to_int(n))
        r.value = *i;
      else if (auto d = to_double(n))
        r.value = *d;
      else
        r.value = n.Scalar();
      return r;
    case ParamType::Double:
      if (!n.IsScalar()) return shape_error("a " + spec.expectation());
      if (auto d = to_double(n))
        r.value = *d;
      else
        r.value = n.Scalar();
      return r;
    case ParamType::String:
      if (!n.IsScalar()) return shape_error("a " + spec.expectation());
      r.value = n.Scalar();
      return r;
    case ParamType::DoubleList: {
      if (!n.IsSequence()) return shape_error("a " + spec.expectation());
      std::vector<double> out;
      for (std::size_t i = 0; i < n.size(); ++i) {
        auto d = to_double(n[i]);
        if (!d) {
          r.sub_path = "[" + std::to_string(i) + "]";
          r.why = "item " + std::to_string(i) + ": expected a number, found " + describe(n[i]);
          return r;
        }
        out.push_back(*d);
      }
      r.value = out;
      return r;
    }
    case ParamType::IntList: {
      if (!n.IsSequence()) return shape_error("a " + spec.expectation());
      std::vector<std::int64_t> out;
      for (std::size_t i = 0; i < n.size(); ++i) {
        auto v = to_int(n[i]);
        if (!v) {
          r.sub_path = "[" + std::to_string(i) + "]";
          r.why = "item " + std::to_string(i) + ": expected an int, found " + describe(n[i]);
          return r;
        }
        out.push_back(*v);
      }
      r.value = out;
      return r;
    }
    case ParamType::StringList: {
      if (!n.IsSequence()) return shape_error("a " + spec.expectation());
      std::vector<std::string> out;
      for (std::size_t i = 0; i < n.size(); ++i) {
        if (!n[i].IsScalar()) {
          r.sub_path = "[" + std::to_string(i) + "]";
          r.why = "item " + std::to_string(i) + ": expected a string, found " + describe(n[i]);
          return r;
        }
        out.push_back(n[i].Scalar());
      }
      r.value = out;
      return r;
    }
  }
  return r;
}

/// `why` (a ParamSpec::check() text, "expected ..., found X[; did you mean 'Y'?]") with X
/// the value as written in the file: the scalar's text (1e30, 99999999999999999999), not its
/// conversion; a "did you mean" after it is kept.
std::string found_as_written(const std::string& why, const ParamValue& value, const YAML::Node& n) {
  const auto at = why.rfind(", found ");
  if (at == std::string::npos || !n.IsScalar()) return why;
  const bool text = std::holds_alternative<std::string>(value);
  const auto hint = why.find("; did you mean ", at);
  return why.substr(0, at) + ", found " + (text ? "'" + n.Scalar() + "'" : n.Scalar()) +
         (hint == std::string::npos ? std::string() : why.substr(hint));
}

/// spec.check(value), naming the value as written; a list's items are checked one by one,
/// so that the message names the item (`sub_path` "[2]") and its text.
std::string check_as_written(const ParamSpec& spec, ParamValue& value, const YAML::Node& n,
                             std::string& sub_path) {
  std::string why = spec.check(value);
  if (why.empty()) return why;
  if (n.IsScalar()) return found_as_written(why, value, n);
  if (!n.IsSequence()) return why;
  if (const auto* items = std::get_if<std::vector<double>>(&value)) {
    ParamSpec item = spec;
    item.type = ParamType::Double;
    for (std::size_t i = 0; i < items->size() && i < n.size(); ++i) {
      ParamValue v = (*items)[i];
      if (const std::string w = item.check(v); !w.empty()) {
        sub_path = "[" + std::to_string(i) + "]";
        return "item " + std::to_string(i) + ": " + found_as_written(w, v, n[i]);
      }
    }
  }
  return why;
}

/// A value the manifest accepts, passed instead of a bad required parameter so that the
/// Mind still checks the codelet's ports (the bad value is reported by the loader).
ParamValue placeholder(const ParamSpec& spec) {
  const auto in_range = [&](double v) {
    if (std::isfinite(spec.min) && v < spec.min) v = spec.min;
    if (std::isfinite(spec.max) && v > spec.max) v = spec.max;
    return v;
  };
  switch (spec.type) {
    case ParamType::Bool:
      return false;
    case ParamType::Int:  // within int64 (a manifest's bound may be any double)
      return static_cast<std::int64_t>(std::clamp(std::ceil(in_range(0.0)), -9.2e18, 9.2e18));
    case ParamType::Double:
      return in_range(0.0);
    case ParamType::String:
      return spec.choices.empty() ? std::string{} : spec.choices.front();
    case ParamType::DoubleList:
      return std::vector<double>{};
    case ParamType::IntList:
      return std::vector<std::int64_t>{};
    case ParamType::StringList:
      return std::vector<std::string>{};
  }
  return false;
}

class Checker {
 public:
  Checker(const Architecture& arch, Diagnostics& problems, bool plugins_failed)
      : arch_(arch), doc_(arch.document), problems_(problems), plugins_failed_(plugins_failed) {
    if (arch.state) locations_ = &arch.state->locations;
  }

  Plan run() {
    if (!doc_.IsDefined() || !doc_.IsMap()) {
      error(at(""), "the document is " + describe(doc_), "a mapping of top-level keys");
      return std::move(plan_);
    }
    check_keys(doc_, "", "at the top level");
    for (const char* key : {"name", "model", "description"}) {
      const YAML::Node n = find_key(doc_, key);
      if (n.IsDefined() && !n.IsScalar())
        error(at(key), std::string(key) + " is " + describe(n), "a string");
    }
    check_name();
    check_world();
    check_memories();
    check_codelets();
    check_unwritten_reads();
    return std::move(plan_);
  }

 private:
  // --- locations and reports --------------------------------------------------------------
  SourceLocation at(const std::string& path) const {
    return locations_ ? locations_->locate(path, arch_.file)
                      : SourceLocation{arch_.file, 0, 0, path};
  }
  SourceLocation key_at(const std::string& path) const {
    return locations_ ? locations_->key_of(path, arch_.file) : at(path);
  }
  SourceLocation value_at(const std::string& path) const {
    return locations_ ? locations_->value_of(path, arch_.file) : at(path);
  }
  void error(SourceLocation where, std::string message, std::string expected = {},
             std::string hint = {}) {
    problems_.error(std::move(where), std::move(message), std::move(expected), std::move(hint));
  }

  void check_keys(const YAML::Node& map, const std::string& path, const std::string& what) {
    const std::vector<std::string> allowed = schema_children(path);
    for (const auto& key : keys_of(map)) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      error(key_at(child_path(path, key)), "unknown key '" + key + "' " + what,
            "one of " + join(allowed), did_you_mean(key, allowed));
    }
  }

  // --- typed reads: report and return nothing on a bad value --------------------------------
  std::optional<std::string> string_at(const YAML::Node& n, const std::string& path,
                                       const std::string& what) {
    if (n.IsDefined() && n.IsScalar()) return n.Scalar();
    error(value_at(path), what + " is " + describe(n), "a string");
    return std::nullopt;
  }
  std::optional<bool> bool_at(const YAML::Node& n, const std::string& path,
                              const std::string& what) {
    if (auto b = to_bool(n)) return b;
    error(value_at(path), what + " is " + describe(n), "true or false");
    return std::nullopt;
  }
  std::optional<std::int64_t> int_at(const YAML::Node& n, const std::string& path,
                                     const std::string& what, std::int64_t min) {
    auto v = to_int(n);
    if (!v) {
      // A whole number written as 1e4 or 100.0 is fine.
      if (auto d = to_double(n);
          d && std::isfinite(*d) && std::floor(*d) == *d && std::fabs(*d) < 9e15)
        v = static_cast<std::int64_t>(*d);
    }
    if (!v || *v < min) {
      error(value_at(path), what + " is " + describe(n), "an integer >= " + std::to_string(min));
      return std::nullopt;
    }
    return v;
  }
  std::optional<double> number_at(const YAML::Node& n, const std::string& path,
                                  const std::string& what, double lo, double hi, bool lo_exclusive,
                                  const std::string& expected) {
    auto d = to_double(n);
    if (!d || !std::isfinite(*d) || (lo_exclusive ? *d <= lo : *d < lo) || *d > hi) {
      error(value_at(path), what + " is " + describe(n), expected);
      return std::nullopt;
    }
    return d;
  }
  /// `group: name` and/or `groups: [names]`.
  void read_groups(const YAML::Node& decl, const std::string& path, const std::string& who,
                   std::vector<std::string>& out) {
    const YAML::Node g = find_key(decl, "group");
    if (g.IsDefined()) {
      if (auto s = string_at(g, path + ".group", who + ": group")) out.push_back(*s);
    }
    const YAML::Node gs = find_key(decl, "groups");
    if (!gs.IsDefined()) return;
    if (!gs.IsSequence()) {
      error(value_at(path + ".groups"), who + ": groups is " + describe(gs),
            "a list of group names");
      return;
    }
    for (std::size_t i = 0; i < gs.size(); ++i)
      if (auto s = string_at(gs[i], item_path(path + ".groups", i), who + ": group"))
        if (std::find(out.begin(), out.end(), *s) == out.end()) out.push_back(*s);
  }

  /// The architecture's name names its results folder (results/NAME/seedS) and heads the
  /// report: a safe name (no '/', '..', newline or comma), given or the file's stem.
  void check_name() {
    const YAML::Node n = find_key(doc_, "name");
    if (n.IsDefined() && !n.IsScalar()) return;  // reported
    const std::string why = safe_name_problem(arch_.name);
    if (why.empty()) return;
    if (n.IsDefined())
      error(value_at("name"),
            "name " + quoted_name(arch_.name) + " " + why + " (it names the run's results folder)",
            std::string("a name of ") + kSafeNameRule);
    else
      error({arch_.file, 0, 0, ""},
            "the file has no name:, and its file name gives the architecture the name " +
                quoted_name(arch_.name) + ", which " + why,
            std::string("name: NAME in the file, NAME of ") + kSafeNameRule);
  }

  // --- sections -----------------------------------------------------------------------------
  void check_world() {
    const YAML::Node w = find_key(doc_, "world");
    if (!w.IsDefined() || w.IsNull()) return;
    if (!w.IsMap()) {
      error(at("world"), "world is " + describe(w), "a mapping (world: {type: NAME, ...})");
      return;
    }
    // The framework knows no world type by name: the file says which one it uses.
    const YAML::Node t = find_key(w, "type");
    const auto names = WorldRegistry::current().names();
    const std::string choices = names.empty()
                                    ? std::string("a registered world type (none is registered)")
                                    : "one of " + join(names);
    if (!t.IsDefined()) {
      error(key_at("world"), "world has no type", "world: {type: NAME, ...} with NAME " + choices);
      return;
    }
    auto type = string_at(t, "world.type", "world type");
    if (!type) return;
    const WorldType* wt = WorldRegistry::current().find(*type);
    if (wt == nullptr) {
      error(value_at("world.type"), "unknown world type '" + *type + "'", choices,
            did_you_mean(*type, names));
      return;
    }
    plan_.has_world = true;
    plan_.world.reset(w);
    plan_.world_type = wt;
  }

  void check_memories() {
    const YAML::Node ms = find_key(doc_, "memories");
    if (!ms.IsDefined() || ms.IsNull()) return;
    if (!ms.IsMap()) {
      error(at("memories"), "memories is " + describe(ms), "a mapping: name -> declaration");
      return;
    }
    plan_.memories.reserve(ms.size());
    for (auto it = ms.begin(); it != ms.end(); ++it) {
      if (!it->first.IsScalar()) continue;                    // reported when the file was read
      if (memory_index_.count(it->first.Scalar())) continue;  // a duplicate key: reported
      MemoryPlan m;
      m.name = it->first.Scalar();
      m.path = child_path("memories", m.name);
      check_memory(it->second, m);
      memory_index_[m.name] = plan_.memories.size();
      plan_.memories.push_back(std::move(m));
    }
  }

  void check_memory(const YAML::Node& decl, MemoryPlan& m) {
    const std::string who = "memory '" + m.name + "'";
    if (!valid_name(m.name)) {
      error(key_at(m.path), "memory name '" + m.name + "' is not a plain name",
            "letters, digits, '_' and '-'");
      m.ok = false;
    }
    YAML::Node type_node{YAML::NodeType::Undefined};
    std::string type_path = m.path;
    if (decl.IsScalar()) {
      type_node.reset(decl);  // rebinds: operator= copies decl's whole yaml-cpp memory
    } else if (decl.IsMap()) {
      check_keys(decl, m.path, "in " + who);
      type_node.reset(find_key(decl, "type"));
      type_path = m.path + ".type";
      if (!type_node.IsDefined()) {
        error(key_at(m.path), who + " has no type",
              "type: one of " + join(TypeRegistry::current().names()));
        m.ok = false;
      }
    } else {
      error(at(m.path), who + " is declared as " + describe(decl),
            "a type name (" + m.name + ": double) or a mapping ({type: double, initial: 0})");
      m.ok = false;
      return;
    }
    if (type_node.IsDefined()) {
      if (auto name = string_at(type_node, type_path, who + ": type")) {
        m.type = TypeRegistry::current().find(*name);
        if (m.type == nullptr) {
          const auto names = TypeRegistry::current().names();
          error(value_at(type_path), who + ": unknown memory type '" + *name + "'",
                "one of " + join(names), did_you_mean(*name, names));
          m.ok = false;
        }
      } else {
        m.ok = false;
      }
    }
    if (!decl.IsMap()) return;

    const YAML::Node container = find_key(decl, "container");
    if (container.IsDefined()) {
      if (auto policy = string_at(container, m.path + ".container", who + ": container policy")) {
        if (parse_policy(*policy, m.policy)) {
          m.container = true;
        } else {
          error(value_at(m.path + ".container"),
                who + ": unknown container policy '" + *policy + "'",
                "one of " + join(policy_names()), did_you_mean(*policy, policy_names()));
          m.ok = false;
        }
      } else {
        m.ok = false;
      }
    }
    const YAML::Node external = find_key(decl, "external");
    if (external.IsDefined())
      if (auto b = bool_at(external, m.path + ".external", who + ": external")) m.external = *b;
    read_groups(decl, m.path, who, m.groups);

    const YAML::Node initial = find_key(decl, "initial");
    if (!initial.IsDefined()) return;
    m.declares_initial = true;
    const std::string ip = m.path + ".initial";
    if (initial.IsNull()) {
      error(value_at(ip), who + ": initial is empty", "a value, or no initial key");
      return;
    }
    if (m.container || (container.IsDefined() && !m.ok)) {
      error(key_at(ip), who + " is a container and cannot have an initial value",
            "no initial (a container's members come from its writers)");
      return;
    }
    if (m.type == nullptr) return;
    if (!m.type->from_yaml) {
      error(
          key_at(ip),
          who + ": memory type '" + m.type->name + "' has no YAML conversion, so no initial value",
          "no initial (or a type registered with a from_yaml conversion)");
      return;
    }
    // Convert into a scratch memory now, so that a bad value is a load-time error.
    Clock clock;
    std::unique_ptr<Memory> scratch = m.type->make_memory(m.name, 0, &clock);
    try {
      m.type->from_yaml(*scratch, initial);
      m.initial.reset(initial);  // rebinds (operator= copies the document's memory)
    } catch (const InputError& e) {
      for (Diagnostic d : e.diagnostics()) {
        if (d.where.file.empty()) d.where = value_at(ip);
        problems_.add(std::move(d));
      }
    } catch (const YAML::Exception&) {
      error(value_at(ip),
            who + ": initial value " + short_text(initial) + " is not a " + m.type->name,
            value_example(m.type->name));
    } catch (const std::exception& e) {
      error(value_at(ip), who + ": initial value: " + e.what(), value_example(m.type->name));
    }
  }

  void check_codelets() {
    const YAML::Node cs = find_key(doc_, "codelets");
    if (!cs.IsDefined() || cs.IsNull()) return;
    if (!cs.IsMap()) {
      error(at("codelets"), "codelets is " + describe(cs), "a mapping: name -> declaration");
      return;
    }
    std::set<std::string> seen;
    plan_.codelets.reserve(cs.size());
    for (auto it = cs.begin(); it != cs.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      if (!seen.insert(it->first.Scalar()).second) continue;  // a duplicate key: reported
      CodeletPlan c;
      c.name = it->first.Scalar();
      c.path = child_path("codelets", c.name);
      c.wiring.where = key_at(c.path);
      check_codelet(it->second, c);
      plan_.codelets.push_back(std::move(c));
    }
  }

  void check_codelet(const YAML::Node& decl, CodeletPlan& c) {
    std::string who = "codelet '" + c.name + "'";
    if (!valid_name(c.name)) {
      error(key_at(c.path), "codelet name '" + c.name + "' is not a plain name",
            "letters, digits, '_' and '-'");
      c.buildable = false;
    }
    if (!decl.IsMap()) {
      std::string hint;
      if (decl.IsScalar() && CodeletRegistry::current().find(decl.Scalar()))
        hint = "write it as " + c.name + ": {type: " + decl.Scalar() + ", ...}";
      error(at(c.path), who + " is declared as " + describe(decl), "a mapping with at least a type",
            hint);
      c.buildable = false;
      return;
    }
    check_keys(decl, c.path, "in " + who);

    const YAML::Node type = find_key(decl, "type");
    if (!type.IsDefined()) {
      error(key_at(c.path), who + " has no type", "type: a registered codelet type");
      c.buildable = false;
    } else if (auto name = string_at(type, c.path + ".type", who + ": type")) {
      c.type_name = *name;
      c.type = CodeletRegistry::current().find(*name);
      if (c.type == nullptr) {
        error(value_at(c.path + ".type"),
              who + ": unknown codelet type '" + *name + "'" +
                  (plugins_failed_ ? " (a plugin listed under plugins: did not load)" : ""),
              "a registered codelet type (`mindgraph codelets` lists them)",
              did_you_mean(*name, CodeletRegistry::current().names()));
        c.buildable = false;
      } else {
        who += " (type " + *name + ")";
      }
    } else {
      c.buildable = false;
    }

    check_params(decl, c, who);
    check_bindings(decl, c, who, "inputs", c.wiring.inputs);
    check_bindings(decl, c, who, "outputs", c.wiring.outputs);
    const YAML::Node broadcast = find_key(decl, "broadcast");
    if (broadcast.IsDefined() && !broadcast.IsNull()) {
      const std::string bp = c.path + ".broadcast";
      if (!broadcast.IsSequence()) {
        error(value_at(bp), who + ": broadcast is " + describe(broadcast),
              "a list of memory names");
        c.buildable = false;
      } else {
        for (std::size_t i = 0; i < broadcast.size(); ++i) {
          if (auto m = string_at(broadcast[i], item_path(bp, i), who + ": broadcast memory"))
            c.wiring.broadcast.push_back({*m, *m, false, value_at(item_path(bp, i))});
          else
            c.buildable = false;
        }
      }
    }
    read_groups(decl, c.path, who, c.wiring.groups);

    const YAML::Node threshold = find_key(decl, "threshold");
    if (threshold.IsDefined())
      if (auto t = number_at(threshold, c.path + ".threshold", who + ": threshold", 0.0, 1.0, false,
                             "a number in [0, 1]"))
        c.wiring.threshold = *t;
    const YAML::Node enabled = find_key(decl, "enabled");
    if (enabled.IsDefined())
      if (auto b = bool_at(enabled, c.path + ".enabled", who + ": enabled")) c.wiring.enabled = *b;
    const YAML::Node mode = find_key(decl, "run_mode");
    if (mode.IsDefined()) {
      if (auto s = string_at(mode, c.path + ".run_mode", who + ": run_mode")) {
        if (*s == "cycle")
          c.wiring.run_mode = RunMode::Cycle;
        else if (*s == "on_change")
          c.wiring.run_mode = RunMode::OnChange;
        else
          error(value_at(c.path + ".run_mode"), who + ": unknown run_mode '" + *s + "'",
                "cycle or on_change", did_you_mean(*s, {"cycle", "on_change"}));
      }
    }
    const YAML::Node step = find_key(decl, "time_step_ms");
    if (step.IsDefined()) {
      if (auto ms = number_at(step, c.path + ".time_step_ms", who + ": time_step_ms", 0.0, 3.6e6,
                              true, "a number of milliseconds > 0 (at most one hour)")) {
        const auto us = static_cast<std::int64_t>(std::llround(*ms * 1000.0));
        if (us < 1)
          error(value_at(c.path + ".time_step_ms"),
                who + ": time_step_ms " + describe(step) + " is below one microsecond",
                "a number >= 0.001");
        else
          c.wiring.time_step = std::chrono::microseconds(us);
      }
    }
  }

  void check_params(const YAML::Node& decl, CodeletPlan& c, const std::string& who) {
    const YAML::Node params = find_key(decl, "params");
    if (!params.IsDefined() || params.IsNull()) return;
    const std::string pp = c.path + ".params";
    if (!params.IsMap()) {
      error(at(pp), who + ": params is " + describe(params), "a mapping: parameter -> value");
      return;
    }
    if (c.type == nullptr) return;  // no manifest to check against (reported)
    const Manifest& manifest = c.type->manifest;
    for (auto it = params.begin(); it != params.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string name = it->first.Scalar();
      const std::string path = child_path(pp, name);
      const ParamSpec* spec = manifest.param(name);
      if (spec == nullptr) {
        const auto names = manifest.param_names();
        error(key_at(path), who + " has no parameter '" + name + "'",
              names.empty() ? std::string("no parameters") : "one of " + join(names),
              did_you_mean(name, names));
        continue;
      }
      if (it->second.IsMap()) {
        if (!check_param_memory(it->second, path, *spec, manifest, c, who) &&
            !spec->default_value && !spec->optional)
          c.wiring.params[name] = placeholder(*spec);
        continue;
      }
      Converted v = convert_param(it->second, *spec);
      std::string why = v.why;
      if (v.value) why = check_as_written(*spec, *v.value, it->second, v.sub_path);
      if (why.empty()) {
        c.wiring.params[name] = std::move(*v.value);
        c.wiring.param_where[name] = value_at(path);  // for the codelet's own checks
        continue;
      }
      error(value_at(path + v.sub_path), who + ": parameter '" + name + "': " + why,
            spec->modulable ? "a " + spec->expectation() + ", or {memory: NAME}" : std::string{});
      if (!spec->default_value && !spec->optional) c.wiring.params[name] = placeholder(*spec);
    }
  }

  /// `param: {memory: NAME, previous: bool}`: a modulable parameter fed by a memory. The
  /// shape and the manifest's modulable mark are checked here (the lines are known here);
  /// the memory's existence and type are the Mind's checks, as for input ports, and whether
  /// anything writes it is check_unwritten_reads()'. False when nothing was bound.
  bool check_param_memory(const YAML::Node& v, const std::string& path, const ParamSpec& spec,
                          const Manifest& manifest, CodeletPlan& c, const std::string& who) {
    const std::string what = who + ": parameter '" + spec.name + "'";
    if (!spec.modulable) {
      const auto names = manifest.modulable_param_names();
      error(value_at(path), what + " is not modulable: it cannot be fed by a memory",
            "a " + spec.expectation(),
            names.empty() ? manifest.type_name() + " has no modulable parameter"
                          : "modulable parameters of " + manifest.type_name() + ": " + join(names));
      return false;
    }
    check_keys(v, path, "in parameter '" + spec.name + "' of " + who);
    bool ok = true;
    bool previous = false;
    const YAML::Node prev = find_key(v, "previous");
    if (prev.IsDefined()) {
      if (auto b = bool_at(prev, path + ".previous", what + ": previous"))
        previous = *b;
      else
        ok = false;
    }
    const YAML::Node memory = find_key(v, "memory");
    if (!memory.IsDefined()) {
      error(value_at(path), what + " names no memory",
            "memory: NAME (and optionally previous: true), or a " + spec.expectation());
      return false;
    }
    const auto m = string_at(memory, path + ".memory", what + ": memory");
    if (!m || !ok) return false;
    c.wiring.param_memories.push_back({spec.name, *m, previous, value_at(path + ".memory")});
    return true;
  }

  void check_bindings(const YAML::Node& decl, CodeletPlan& c, const std::string& who,
                      const std::string& section, std::vector<PortBinding>& out) {
    const YAML::Node ports = find_key(decl, section);
    if (!ports.IsDefined() || ports.IsNull()) return;
    const std::string sp = c.path + "." + section;
    const bool inputs = section == "inputs";
    if (!ports.IsMap()) {
      error(at(sp), who + ": " + section + " is " + describe(ports),
            "a mapping: port -> memory name");
      c.buildable = false;
      return;
    }
    for (auto it = ports.begin(); it != ports.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string port = it->first.Scalar();
      const std::string path = child_path(sp, port);
      const YAML::Node v = it->second;
      if (v.IsScalar()) {
        out.push_back({port, v.Scalar(), false, value_at(path)});
        continue;
      }
      if (inputs && v.IsMap()) {
        check_keys(v, path, "in input '" + port + "' of " + who);
        const YAML::Node memory = find_key(v, "memory");
        bool previous = false;
        const YAML::Node prev = find_key(v, "previous");
        if (prev.IsDefined()) {
          if (auto b = bool_at(prev, path + ".previous", who + ": input '" + port + "': previous"))
            previous = *b;
          else
            c.buildable = false;
        }
        if (!memory.IsDefined()) {
          error(key_at(path), who + ": input '" + port + "' names no memory",
                "memory: NAME (and optionally previous: true)");
          c.buildable = false;
          continue;
        }
        if (auto m = string_at(memory, path + ".memory", who + ": input '" + port + "': memory"))
          out.push_back({port, *m, previous, value_at(path + ".memory")});
        else
          c.buildable = false;
        continue;
      }
      error(value_at(path),
            who + ": " + (inputs ? "input '" : "output '") + port + "' is " + describe(v),
            inputs ? "a memory name or {memory: NAME, previous: true}" : "a memory name");
      c.buildable = false;
    }
  }

  /// A read nobody writes: no writer codelet, no initial value, not external.
  void check_unwritten_reads() {
    std::set<std::string> written;
    for (const auto& c : plan_.codelets)
      for (const auto& b : c.wiring.outputs) written.insert(b.memory);
    std::set<std::string> reported;
    for (const auto& c : plan_.codelets) {
      const auto reads = [&](const PortBinding& b, const std::string& as) {
        auto it = memory_index_.find(b.memory);
        if (it == memory_index_.end()) return;  // unknown memory: the Mind reports it
        const MemoryPlan& m = plan_.memories[it->second];
        if (!m.ok || written.count(m.name) || m.external) return;
        if (m.declares_initial && !m.container) return;
        if (!reported.insert(c.name + "\n" + m.name).second) return;
        error(b.where,
              "codelet '" + c.name + "' reads memory '" + m.name + "'" + as +
                  ", which nothing writes: no codelet outputs to it" +
                  (m.container ? std::string{} : ", it has no initial value,") +
                  " and it is not external",
              "a codelet with an output to '" + m.name + "'" +
                  (m.container ? std::string{} : ", initial: in its declaration,") +
                  " or external: true when the run protocol writes it");
      };
      for (const auto& b : c.wiring.inputs) reads(b, "");
      for (const auto& b : c.wiring.param_memories) reads(b, " for its parameter '" + b.port + "'");
    }
  }

  const Architecture& arch_;
  const YAML::Node& doc_;
  Diagnostics& problems_;
  bool plugins_failed_;
  const LocationMap* locations_ = nullptr;
  Plan plan_;
  std::map<std::string, std::size_t> memory_index_;
};

}  // namespace

Plan make_plan(const Architecture& arch, Diagnostics& problems, bool plugins_failed) {
  Checker checker(arch, problems, plugins_failed);
  return checker.run();
}

}  // namespace detail
std::string read_param_value(const YAML::Node& node, const ParamSpec& spec, ParamValue& out) {
  detail::Converted c = detail::convert_param(node, spec);
  if (!c.value) return c.why;
  // The value as written in the file (1e23, not its conversion 1e+23), as for parameters.
  std::string sub_path;
  std::string why = detail::check_as_written(spec, *c.value, node, sub_path);
  if (why.empty()) out = std::move(*c.value);
  return why;
}

}  // namespace mindgraph
