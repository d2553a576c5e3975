#pragma once
// Private helpers of the grid world's YAML readers (world_yaml.cpp, features.cpp): typed
// reads of scalars that report, instead of throwing, into the pass's Diagnostics, each
// naming the file, line, column (1-based, from yaml-cpp's 0-based Mark) and YAML path.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/safe_name.hpp"

namespace mindgraph::grid::detail {

/// Throws the collected diagnostics, if any, in file order (line, then column), so that a
/// user reads them top to bottom whatever order the checks ran in.
inline void throw_in_file_order(const Diagnostics& diagnostics) {
  if (diagnostics.empty()) return;
  std::vector<Diagnostic> items = diagnostics.items();
  std::stable_sort(items.begin(), items.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::pair{a.where.line, a.where.column} < std::pair{b.where.line, b.where.column};
  });
  throw InputError(std::move(items));
}

inline std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
inline std::string item(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

/// How a node looks, for "found ..." parts of messages.
inline std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "'" + n.Scalar() + "'";
}

class YamlReader {
 public:
  YamlReader(const std::string& file, Diagnostics& diagnostics)
      : file_(file), diagnostics_(diagnostics) {}

  SourceLocation at(const YAML::Node& n, const std::string& path) const {
    const YAML::Mark m = n.IsDefined() ? n.Mark() : YAML::Mark::null_mark();
    return SourceLocation{file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0,
                          path};
  }

  void error(const YAML::Node& n, const std::string& path, std::string message,
             std::string expected = {}, std::string hint = {}) {
    diagnostics_.error(at(n, path), std::move(message), std::move(expected), std::move(hint));
  }

  /// Reports every key of the mapping `map` not in `known`, with a "did you mean" hint.
  void check_keys(const YAML::Node& map, const std::string& path,
                  const std::vector<std::string>& known) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string{};
      bool ok = false;
      for (const auto& k : known) ok = ok || k == key;
      if (!ok) {
        error(it->first, child(path, key), "unknown key '" + key + "'", "one of " + join(known),
              did_you_mean(key, known));
      }
    }
  }

  bool expect_map(const YAML::Node& n, const std::string& path) {
    if (n.IsMap()) return true;
    error(n, path, "found " + describe(n), "a mapping");
    return false;
  }

  bool expect_list(const YAML::Node& n, const std::string& path, const std::string& what) {
    if (n.IsSequence()) return true;
    error(n, path, "found " + describe(n), what);
    return false;
  }

  /// A finite double; reports NaN, infinities and non-numbers.
  std::optional<double> number(const YAML::Node& n, const std::string& path,
                               const std::string& expected = "a finite number") {
    if (n.IsScalar()) {
      try {
        const double v = n.as<double>();
        if (std::isfinite(v)) return v;
      } catch (const YAML::Exception&) {
      }
    }
    error(n, path, "found " + describe(n), expected);
    return std::nullopt;
  }

  /// A whole number within int range (2 and 2.0 are accepted, 2.5 is not).
  std::optional<int> integer(const YAML::Node& n, const std::string& path,
                             const std::string& expected = "an integer") {
    if (n.IsScalar()) {
      try {
        const double v = n.as<double>();
        if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e9) {
          return static_cast<int>(v);
        }
      } catch (const YAML::Exception&) {
      }
    }
    error(n, path, "found " + describe(n), expected);
    return std::nullopt;
  }

  std::optional<bool> boolean(const YAML::Node& n, const std::string& path) {
    if (n.IsScalar()) {
      try {
        return n.as<bool>();
      } catch (const YAML::Exception&) {
      }
    }
    error(n, path, "found " + describe(n), "true or false");
    return std::nullopt;
  }

  std::optional<std::string> string(const YAML::Node& n, const std::string& path) {
    if (n.IsScalar()) return n.Scalar();
    error(n, path, "found " + describe(n), "a string");
    return std::nullopt;
  }

  /// A list of exactly two integers, e.g. `[x, y]`.
  /// A name that heads CSV columns of the run's files (a station's, a need's): a string
  /// of the safe set (mindgraph/safe_name.hpp), else reported.
  std::optional<std::string> safe_name(const YAML::Node& n, const std::string& path,
                                       const std::string& what) {
    const auto s = string(n, path);
    if (!s) return std::nullopt;
    if (const std::string why = safe_name_problem(*s); !why.empty()) {
      error(n, path, what + " " + quoted_name(*s) + " " + why +
                         " (it heads columns of the run's CSV files)",
            std::string("a name of ") + kSafeNameRule);
      return std::nullopt;
    }
    return s;
  }

  std::optional<std::pair<int, int>> int_pair(const YAML::Node& n, const std::string& path,
                                              const std::string& expected) {
    if (!n.IsSequence() || n.size() != 2) {
      error(n, path,
            "found " + describe(n) +
                (n.IsSequence() ? " of " + std::to_string(n.size()) + " items" : ""),
            expected);
      return std::nullopt;
    }
    const auto a = integer(n[0], item(path, 0));
    const auto b = integer(n[1], item(path, 1));
    if (!a || !b) return std::nullopt;
    return std::pair<int, int>{*a, *b};
  }

  static std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

 private:
  const std::string& file_;
  Diagnostics& diagnostics_;
};

}  // namespace mindgraph::grid::detail
