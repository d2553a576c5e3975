#include "mindgraph/diagnostics.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace mindgraph {

namespace {
std::string text_of(const Diagnostic& d, const char* severity) {
  const SourceLocation& where = d.where;
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) {
      out += ':' + std::to_string(where.line);
      if (where.column > 0) out += ':' + std::to_string(where.column);
    }
    out += ": ";
  }
  out += severity;
  if (!where.yaml_path.empty()) out += "at '" + where.yaml_path + "': ";
  out += d.message;
  if (!d.expected.empty()) out += "; expected " + d.expected;
  if (!d.hint.empty()) out += "; " + d.hint;
  return out;
}
}  // namespace

std::string Diagnostic::str() const { return text_of(*this, "error: "); }

std::string Diagnostic::warning_str() const { return text_of(*this, "warning: "); }

Diagnostic diagnostic_at(std::string where, std::string message, std::string expected) {
  Diagnostic d;
  d.where.file = std::move(where);
  d.message = std::move(message);
  d.expected = std::move(expected);
  return d;
}

namespace {
std::string join_all(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) {
    if (!out.empty()) out += '\n';
    out += d.str();
  }
  return out;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_all(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(Diagnostic diagnostic)
    : InputError(std::vector<Diagnostic>{std::move(diagnostic)}) {}

void Diagnostics::error(SourceLocation where, std::string message, std::string expected,
                        std::string hint) {
  items_.push_back(
      Diagnostic{std::move(where), std::move(message), std::move(expected), std::move(hint)});
}

void Diagnostics::warning(SourceLocation where, std::string message, std::string expected) {
  Diagnostic d;  // (field by field: GCC 12 warns about the aggregate form)
  d.where = std::move(where);
  d.message = std::move(message);
  d.expected = std::move(expected);
  warnings_.push_back(std::move(d));
}

void Diagnostics::throw_if_any() const {
  if (!items_.empty()) throw InputError(items_);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment: insertions, deletions, substitutions and transpositions of
  // two neighbours cost 1 each, so that "nmae" is one edit from "name" (the most common
  // typo); three rows.
  std::vector<std::size_t> before(b.size() + 1), prev(b.size() + 1), row(b.size() + 1);
  std::iota(prev.begin(), prev.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        row[j] = std::min(row[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, row);
  }
  return prev[b.size()];
}

namespace {
constexpr std::size_t kUnlimited = static_cast<std::size_t>(-1);
thread_local std::size_t hint_work_left = kUnlimited;
}  // namespace

HintBudget::HintBudget(std::size_t work) : saved_(hint_work_left) {
  hint_work_left = std::min(work, saved_);
}
HintBudget::~HintBudget() { hint_work_left = saved_; }

std::string closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  // A plausible typo: one edit in a name of up to 3 characters, two up to 8 ("alfa" for
  // "alpha"), a third of the length beyond.
  const std::size_t allowed = name.size() <= 3 ? 1 : std::max<std::size_t>(2, name.size() / 3);
  std::size_t best_distance = allowed + 1;
  for (const auto& c : candidates) {
    // The distance is at least the difference in length: most candidates need no table.
    const std::size_t cost =
        1 + (c.size() + best_distance > name.size() && name.size() + best_distance > c.size()
                 ? (name.size() + 1) * (c.size() + 1)
                 : 0);
    if (hint_work_left != kUnlimited) {
      if (hint_work_left < cost) {
        hint_work_left = 0;
        return {};
      }
      hint_work_left -= cost;
    }
    if (cost == 1) continue;
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string best = closest_name(name, candidates);
  return best.empty() ? std::string{} : "did you mean '" + best + "'?";
}

}  // namespace mindgraph
