// The world manifests' keys and the checker of a `world:` section against them
// (world_manifest.hpp): every problem of a section at once, each at its file, line and
// column (1-based, from yaml-cpp's 0-based Mark) and YAML path, with what was found and
// what was expected, and a "did you mean" for near-miss names.
#include "mindgraph/world_manifest.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "mindgraph/safe_name.hpp"

namespace mindgraph {

WorldValue::WorldValue() = default;
WorldValue::WorldValue(const WorldValue&) = default;
WorldValue::WorldValue(WorldValue&&) noexcept = default;
WorldValue& WorldValue::operator=(const WorldValue&) = default;
WorldValue& WorldValue::operator=(WorldValue&&) noexcept = default;
WorldValue::~WorldValue() = default;


std::string_view world_key_type_name(WorldKeyType t) {
  switch (t) {
    case WorldKeyType::Bool:
      return "bool";
    case WorldKeyType::Int:
      return "int";
    case WorldKeyType::Number:
      return "number";
    case WorldKeyType::String:
      return "string";
    case WorldKeyType::Choice:
      return "choice";
    case WorldKeyType::IntList:
      return "list of int";
    case WorldKeyType::NumberList:
      return "list of number";
    case WorldKeyType::Record:
      return "mapping";
    case WorldKeyType::RecordList:
      return "list of mappings";
  }
  return "?";
}

// --- the keys ------------------------------------------------------------------------------

namespace {

WorldKey make(std::string name, WorldKeyType type, std::string doc) {
  WorldKey k;
  k.name = std::move(name);
  k.type = type;
  k.doc = std::move(doc);
  return k;
}

std::string num(double v) { return fmt::format("{}", v); }

std::string join(const std::vector<std::string>& names, const char* sep = ", ") {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : sep) + n;
  return out;
}

// "a", "a or b", "a, b or c".
std::string or_join(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

bool is_integer_type(WorldKeyType t) {
  return t == WorldKeyType::Int || t == WorldKeyType::IntList;
}

// A number's range in words, singular ("an integer in [1, 4096]") or plural ("integers in
// [1, 4096]").
std::string range_text(const WorldKey& k, bool plural) {
  const bool integer = is_integer_type(k.type);
  const bool lo = std::isfinite(k.min), hi = std::isfinite(k.max);
  const std::string noun =
      integer ? (plural ? "integers" : "an integer") : (plural ? "numbers" : "a number");
  const std::string finite = integer ? noun : (plural ? "finite numbers" : "a finite number");
  if (lo && hi && !k.min_exclusive)
    return fmt::format("{} in [{}, {}]", noun, num(k.min), num(k.max));
  if (lo && hi) return fmt::format("{} in ({}, {}]", noun, num(k.min), num(k.max));
  if (lo && k.min_exclusive && k.min == 0)
    return integer ? (plural ? "positive integers" : "a positive integer")
                   : (plural ? "positive numbers" : "a positive number");
  if (lo) return fmt::format("{} {} {}", finite, k.min_exclusive ? ">" : ">=", num(k.min));
  if (hi) return fmt::format("{} <= {}", finite, num(k.max));
  return finite;
}

bool has_count(const WorldKey& k) {
  return k.min_items > 0 || k.max_items != std::numeric_limits<std::size_t>::max();
}

// "2", "1 to 4", "at least 1", "at most 3".
std::string count_text(const WorldKey& k) {
  const bool unbounded = k.max_items == std::numeric_limits<std::size_t>::max();
  if (!unbounded && k.min_items == k.max_items) return std::to_string(k.min_items);
  if (!unbounded && k.min_items > 0) return fmt::format("{} to {}", k.min_items, k.max_items);
  if (!unbounded) return fmt::format("at most {}", k.max_items);
  return fmt::format("at least {}", k.min_items);
}

std::string plural_item(const WorldKey& k, bool plural) { return k.item + (plural ? "s" : ""); }

// "1 to 4 needs", "at least 1 station".
std::string record_count_text(const WorldKey& k) {
  const std::string n = count_text(k);
  return n + " " + plural_item(k, n != "1" && n != "at least 1" && n != "at most 1");
}

}  // namespace

WorldKey WorldKey::boolean(std::string name, std::string doc) {
  return make(std::move(name), WorldKeyType::Bool, std::move(doc));
}
WorldKey WorldKey::integer(std::string name, std::string doc) {
  return make(std::move(name), WorldKeyType::Int, std::move(doc));
}
WorldKey WorldKey::number(std::string name, std::string doc) {
  return make(std::move(name), WorldKeyType::Number, std::move(doc));
}
WorldKey WorldKey::string(std::string name, std::string doc) {
  return make(std::move(name), WorldKeyType::String, std::move(doc));
}
WorldKey WorldKey::choice(std::string name, std::vector<std::string> choices, std::string doc) {
  WorldKey k = make(std::move(name), WorldKeyType::Choice, std::move(doc));
  k.choices = std::move(choices);
  return k;
}
WorldKey WorldKey::integers(std::string name, std::string doc) {
  return make(std::move(name), WorldKeyType::IntList, std::move(doc));
}
WorldKey WorldKey::numbers(std::string name, std::string doc) {
  return make(std::move(name), WorldKeyType::NumberList, std::move(doc));
}
WorldKey WorldKey::record(std::string name, std::string doc, std::vector<WorldKey> keys) {
  WorldKey k = make(std::move(name), WorldKeyType::Record, std::move(doc));
  k.keys = std::move(keys);
  return k;
}
WorldKey WorldKey::records(std::string name, std::string item, std::string doc,
                           std::vector<WorldKey> keys) {
  WorldKey k = make(std::move(name), WorldKeyType::RecordList, std::move(doc));
  k.item = std::move(item);
  k.keys = std::move(keys);
  return k;
}

WorldKey& WorldKey::def(ParamValue value) {
  default_value = std::move(value);
  return *this;
}
WorldKey& WorldKey::def_doc(std::string text) {
  default_doc = std::move(text);
  return *this;
}
WorldKey& WorldKey::require() {
  required = true;
  return *this;
}
WorldKey& WorldKey::range(double lo, double hi) {
  min = lo;
  max = hi;
  return *this;
}
WorldKey& WorldKey::at_least(double lo) {
  min = lo;
  min_exclusive = false;
  return *this;
}
WorldKey& WorldKey::above(double lo) {
  min = lo;
  min_exclusive = true;
  return *this;
}
WorldKey& WorldKey::named(std::vector<NamedNumber> named_values) {
  names = std::move(named_values);
  return *this;
}
WorldKey& WorldKey::count(std::size_t n) { return count(n, n); }
WorldKey& WorldKey::count(std::size_t lo, std::size_t hi) {
  min_items = lo;
  max_items = hi;
  return *this;
}
WorldKey& WorldKey::shape(std::string text) {
  item = std::move(text);
  return *this;
}
WorldKey& WorldKey::expect(std::string text) {
  expected = std::move(text);
  return *this;
}
WorldKey& WorldKey::safe() {
  safe_name = true;
  return *this;
}

std::string WorldKey::item_expectation() const { return range_text(*this, false); }

std::string WorldKey::expectation() const {
  if (!expected.empty()) return expected;
  switch (type) {
    case WorldKeyType::Bool:
      return "true or false";
    case WorldKeyType::Int:
      return range_text(*this, false);
    case WorldKeyType::Number: {
      if (names.empty()) return range_text(*this, false);
      std::vector<std::string> named;
      for (const auto& n : names) named.push_back(fmt::format("{} ({})", n.name, num(n.value)));
      return join(named) + " or " + range_text(*this, false);
    }
    case WorldKeyType::String:
      return safe_name ? std::string("a name of ") + kSafeNameRule : std::string("a string");
    case WorldKeyType::Choice:
      return or_join(choices);
    case WorldKeyType::IntList:
    case WorldKeyType::NumberList: {
      const std::string items =
          (has_count(*this) ? count_text(*this) + " " : std::string()) + range_text(*this, true);
      return item.empty() ? "a list of " + items : item + ", " + items;
    }
    case WorldKeyType::Record:
      return "a mapping";
    case WorldKeyType::RecordList:
      return "a list of " + plural_item(*this, true);
  }
  return {};
}

std::string WorldKey::default_text() const {
  if (!default_value) return default_doc;
  if (const double* d = std::get_if<double>(&*default_value)) {
    for (const auto& n : names)
      if (n.value == *d) return n.name;
  }
  if (const std::string* s = std::get_if<std::string>(&*default_value)) return *s;
  return param_value_str(*default_value);
}

const WorldKey* WorldKey::key(std::string_view key_name) const {
  for (const auto& k : keys)
    if (k.name == key_name) return &k;
  return nullptr;
}

const WorldKey* WorldManifest::key(std::string_view key_name) const {
  for (const auto& k : keys)
    if (k.name == key_name) return &k;
  return nullptr;
}

std::vector<std::string> WorldManifest::key_names() const {
  std::vector<std::string> out{"type"};
  for (const auto& k : keys) out.push_back(k.name);
  return out;
}

// --- the checked values --------------------------------------------------------------------

const WorldValue& WorldRecord::at(std::string_view key) const {
  for (const auto& [name, value] : values)
    if (name == key) return value;
  throw std::logic_error("world record has no key '" + std::string(key) + "'");
}

std::optional<bool> WorldRecord::flag(std::string_view key) const {
  const auto& v = at(key).value;
  return v ? param_as<bool>(*v) : std::nullopt;
}
std::optional<std::int64_t> WorldRecord::integer(std::string_view key) const {
  const auto& v = at(key).value;
  return v ? param_as<std::int64_t>(*v) : std::nullopt;
}
std::optional<double> WorldRecord::number(std::string_view key) const {
  const auto& v = at(key).value;
  return v ? param_as<double>(*v) : std::nullopt;
}
std::optional<std::string> WorldRecord::text(std::string_view key) const {
  const auto& v = at(key).value;
  return v ? param_as<std::string>(*v) : std::nullopt;
}
std::optional<std::vector<std::int64_t>> WorldRecord::integers(std::string_view key) const {
  const auto& v = at(key).value;
  return v ? param_as<std::vector<std::int64_t>>(*v) : std::nullopt;
}
std::optional<std::vector<double>> WorldRecord::numbers(std::string_view key) const {
  const auto& v = at(key).value;
  if (!v) return std::nullopt;
  if (auto ints = param_as<std::vector<std::int64_t>>(*v))
    return std::vector<double>(ints->begin(), ints->end());
  return param_as<std::vector<double>>(*v);
}
const std::vector<WorldRecord>& WorldRecord::records(std::string_view key) const {
  return at(key).records;
}

void throw_in_file_order(const Diagnostics& problems) {
  if (problems.empty()) return;
  std::vector<Diagnostic> items = problems.items();
  std::stable_sort(items.begin(), items.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::pair{a.where.line, a.where.column} < std::pair{b.where.line, b.where.column};
  });
  throw InputError(std::move(items));
}

// --- the checker ---------------------------------------------------------------------------

namespace {

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string item_path(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

// How a node looks, for the "found ..." part of messages.
std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "'" + n.Scalar() + "'";
}

class Checker {
 public:
  Checker(const std::string& file, Diagnostics& problems) : file_(file), problems_(problems) {}

  SourceLocation at(const YAML::Node& n, const std::string& path) const {
    const YAML::Mark m = n.IsDefined() ? n.Mark() : YAML::Mark::null_mark();
    return SourceLocation{file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0,
                          path};
  }

  void error(const YAML::Node& n, const std::string& path, std::string message,
             std::string expected, std::string hint = {}) {
    problems_.error(at(n, path), std::move(message), std::move(expected), std::move(hint));
  }

  /// `noun` names the mapping in messages ("world", "station", "energy"); `extra` are keys
  /// accepted without a spec (the section's `type`).
  void record(const std::vector<WorldKey>& keys, const YAML::Node& n, const std::string& path,
              const std::string& noun, WorldRecord& out,
              const std::vector<std::string>& extra = {}) {
    const std::size_t before = problems_.size();
    out.where = at(n, path);
    out.is_map = n.IsMap();
    if (!out.is_map) error(n, path, "found " + describe(n), "a mapping");
    std::vector<std::string> known = extra;
    for (const auto& k : keys) known.push_back(k.name);
    if (out.is_map) {
      for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string{};
        if (std::find(known.begin(), known.end(), key) != known.end()) continue;
        error(it->first, child(path, key), "unknown key '" + key + "'", "one of " + join(known),
              did_you_mean(key, known));
      }
    }
    for (const auto& k : keys) {
      WorldValue v;
      const std::string p = child(path, k.name);
      const YAML::Node node = out.is_map ? n[k.name] : YAML::Node(YAML::NodeType::Undefined);
      v.given = node.IsDefined();
      v.where = at(v.given ? node : n, p);
      if (v.given) {
        const std::size_t errors = problems_.size();
        value(k, node, p, noun, v);
        v.ok = problems_.size() == errors;
        if (!v.ok) v.value.reset();
      } else if (k.required && out.is_map) {
        const YAML::Node name = n["name"];
        const std::string who =
            noun + (name.IsDefined() && name.IsScalar() ? " '" + name.Scalar() + "'" : "");
        error(n, path, who + " has no " + k.name, k.name + ": " + k.expectation());
      }
      if (!v.value && k.default_value) v.value = k.default_value;
      out.values.emplace_back(k.name, std::move(v));
    }
    out.ok = problems_.size() == before;
  }

 private:
  void value(const WorldKey& k, const YAML::Node& n, const std::string& path,
             const std::string& noun, WorldValue& v) {
    if (n.IsScalar()) v.text = n.Scalar();
    switch (k.type) {
      case WorldKeyType::Bool:
        if (n.IsScalar()) {
          try {
            v.value = n.as<bool>();
            return;
          } catch (const YAML::Exception&) {
          }
        }
        error(n, path, "found " + describe(n), k.expectation());
        return;
      case WorldKeyType::Int:
      case WorldKeyType::Number:
        if (auto x = scalar_number(k, n, path, k.expectation())) {
          if (k.type == WorldKeyType::Int)
            v.value = static_cast<std::int64_t>(*x);
          else
            v.value = *x;
        }
        return;
      case WorldKeyType::String:
        if (!n.IsScalar()) {
          error(n, path, "found " + describe(n), "a string");
          return;
        }
        if (k.safe_name) {
          if (const std::string why = safe_name_problem(n.Scalar()); !why.empty()) {
            error(n, path,
                  noun + " " + k.name + " " + quoted_name(n.Scalar()) + " " + why +
                      " (it heads columns of the run's CSV files)",
                  k.expectation());
            return;
          }
        }
        v.value = n.Scalar();
        return;
      case WorldKeyType::Choice: {
        const std::string s = n.IsScalar() ? n.Scalar() : std::string{};
        if (n.IsScalar() && std::find(k.choices.begin(), k.choices.end(), s) != k.choices.end()) {
          v.value = s;
          return;
        }
        error(n, path, "found " + describe(n), k.expectation(), did_you_mean(s, k.choices));
        return;
      }
      case WorldKeyType::IntList:
      case WorldKeyType::NumberList:
        list(k, n, path, v);
        return;
      case WorldKeyType::Record:
        v.records.emplace_back();
        record(k.keys, n, path, k.name, v.records.back());
        return;
      case WorldKeyType::RecordList:
        if (!n.IsSequence()) {
          error(n, path, "found " + describe(n), k.expectation());
          return;
        }
        v.is_list = true;
        v.items = n.size();
        if (n.size() < k.min_items || n.size() > k.max_items) {
          error(n, path, fmt::format("found {} {}", n.size(), plural_item(k, n.size() != 1)),
                record_count_text(k));
        }
        for (std::size_t i = 0; i < n.size(); ++i) {
          v.records.emplace_back();
          record(k.keys, n[i], item_path(path, i), k.item, v.records.back());
        }
        return;
    }
  }

  void list(const WorldKey& k, const YAML::Node& n, const std::string& path, WorldValue& v) {
    if (!n.IsSequence()) {
      error(n, path, "found " + describe(n), k.expectation());
      return;
    }
    v.is_list = true;
    v.items = n.size();
    if (n.size() < k.min_items || n.size() > k.max_items) {
      error(n, path, fmt::format("found a list of {} items", n.size()), k.expectation());
    }
    std::vector<std::int64_t> ints;
    std::vector<double> doubles;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const auto x = scalar_number(k, n[i], item_path(path, i), k.item_expectation());
      if (!x) continue;
      ints.push_back(static_cast<std::int64_t>(*x));
      doubles.push_back(*x);
    }
    if (k.type == WorldKeyType::IntList)
      v.value = std::move(ints);
    else
      v.value = std::move(doubles);
  }

  // A number (or, for a Number key, one of its names) within the key's range.
  std::optional<double> scalar_number(const WorldKey& k, const YAML::Node& n,
                                      const std::string& path, const std::string& expected) {
    const bool integer = is_integer_type(k.type);
    if (n.IsScalar()) {
      for (const auto& named : k.names)
        if (n.Scalar() == named.name) return named.value;
    }
    std::optional<double> x;
    bool is_number = false;
    if (n.IsScalar() && integer) {
      // yaml-cpp's integers first: they read 0x10 and 0o17 as a YAML reader would.
      try {
        const auto i = n.as<std::int64_t>();
        if (i > -1000000000LL && i < 1000000000LL) x = static_cast<double>(i);
        is_number = true;
      } catch (const YAML::Exception&) {
      }
    }
    if (!x && n.IsScalar()) {
      try {
        const double d = n.as<double>();
        is_number = true;
        // Whole numbers within int range for integers (2 and 2.0, not 2.5).
        if (std::isfinite(d) && (!integer || (d == std::floor(d) && std::fabs(d) < 1e9))) x = d;
      } catch (const YAML::Exception&) {
      }
    }
    if (!x) {
      std::vector<std::string> names;
      for (const auto& named : k.names) names.push_back(named.name);
      error(n, path, "found " + describe(n), expected,
            is_number || !n.IsScalar() ? std::string{} : did_you_mean(n.Scalar(), names));
      return std::nullopt;
    }
    const bool below = k.min_exclusive ? !(*x > k.min) : *x < k.min;
    if (below || *x > k.max) {
      // The value as written (1e23, 2e0), not its conversion (1e+23, 2).
      error(n, path, "found " + (n.IsScalar() ? n.Scalar() : num(*x)), expected);
      return std::nullopt;
    }
    return x;
  }

  const std::string& file_;
  Diagnostics& problems_;
};

}  // namespace

WorldRecord check_world_section(const WorldManifest& manifest, const YAML::Node& section,
                                const std::string& file, Diagnostics& problems) {
  Checker checker(file, problems);
  WorldRecord out;
  if (!section.IsDefined() || section.IsNull()) {
    // No section (or an empty one): every key has its default.
    checker.record(manifest.keys, YAML::Node(YAML::NodeType::Map), "world", "world", out);
    out.is_map = false;
    out.where = checker.at(section, "world");
    return out;
  }
  checker.record(manifest.keys, section, "world", "world", out, {"type"});
  if (out.is_map) {
    const YAML::Node t = section["type"];
    if (t.IsDefined() && !(t.IsScalar() && t.Scalar() == manifest.name)) {
      checker.error(t, "world.type", "found " + describe(t),
                    manifest.name + " (the type this section is checked as)");
      out.ok = false;
    }
  }
  return out;
}

}  // namespace mindgraph
