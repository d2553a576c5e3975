#pragma once
// Errors about user input (YAML, CLI flags, weight files). Each names where (file, line,
// column, YAML path), what was found and what was expected, with a "did you mean" hint
// for near-miss names. Loaders collect all problems of one pass before throwing, so a
// user fixes a file in one round instead of one error at a time.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mindgraph {

struct SourceLocation {
  std::string file;       // path as the user gave it; empty when not from a file
  int line = 0;           // 1-based; 0 = unknown
  int column = 0;         // 1-based; 0 = unknown
  std::string yaml_path;  // e.g. "codelets.reward.params.alpha"; empty when not YAML
};

struct Diagnostic {
  SourceLocation where;
  std::string message;   // what is wrong, e.g. "unknown codelet type 'reward.r3'"
  std::string expected;  // optional: what would be valid
  std::string hint;      // optional: e.g. "did you mean 'reward.r2'?"

  /// "file:line:col: error: at path: message; expected ...; did you mean ...?"
  std::string str() const;
  /// The same with "warning:" for "error:": a diagnostic about input that loads and runs,
  /// but probably not as meant (Diagnostics::warning).
  std::string warning_str() const;
};

/// A diagnostic about a whole file or a command-line flag (no line or column). Built out of
/// line: GCC 12 warns (-Wmaybe-uninitialized, a false positive) on a braced Diagnostic
/// temporary thrown from inlined code, such as a CLI action's lambda.
Diagnostic diagnostic_at(std::string where, std::string message, std::string expected = {});

/// Thrown for bad user input; the CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  explicit InputError(Diagnostic diagnostic);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// Collects diagnostics of one pass: the errors (items), and apart from them the warnings,
/// which fail nothing (empty(), size() and throw_if_any() count the errors alone).
class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  void error(SourceLocation where, std::string message, std::string expected = {},
             std::string hint = {});
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  /// Throws InputError with every collected diagnostic, if there is any.
  void throw_if_any() const;

  /// Input that loads and runs, but probably not as meant (an arena need that no resource
  /// feeds): `mindgraph validate` and `run` print it (Diagnostic::warning_str) and go on.
  void add_warning(Diagnostic d) { warnings_.push_back(std::move(d)); }
  void warning(SourceLocation where, std::string message, std::string expected = {});
  const std::vector<Diagnostic>& warnings() const { return warnings_; }

 private:
  std::vector<Diagnostic> items_;
  std::vector<Diagnostic> warnings_;
};

/// Edit distance with transpositions (optimal string alignment), for "did you mean" hints.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// Bounds the work of the "did you mean" hints made on this thread while it lives (the
/// loader holds one per pass): once `work` candidate comparisons and edit-distance cells
/// are spent, hints are left out. A generated file with thousands of unknown names, each
/// compared with thousands of declared ones, would otherwise spend minutes on hints.
class HintBudget {
 public:
  explicit HintBudget(std::size_t work = 50'000'000);
  ~HintBudget();
  HintBudget(const HintBudget&) = delete;
  HintBudget& operator=(const HintBudget&) = delete;

 private:
  std::size_t saved_;
};

/// The closest candidate to `name` if it is close enough to be a plausible typo
/// (edit distance <= max(1, size/3)), else empty (also when the HintBudget is spent).
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);

/// "did you mean 'x'?" or empty.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace mindgraph
