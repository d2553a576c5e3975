#pragma once
// Names that become file names or CSV headers (an architecture's `name:`, which names its
// results folder; station and need names, which head columns of the run's CSV files;
// variant labels; plugin names): a restricted set, checked when the file is loaded, so
// that no name can leave the output folder ("../../x"), break a CSV header (a comma, a
// newline) or hide a file (a leading dot).
#include <cstddef>
#include <string>
#include <string_view>

namespace mindgraph {

inline constexpr std::size_t kMaxSafeNameLength = 64;

/// Why `name` is not a safe name, or empty when it is: 1 to kMaxSafeNameLength characters,
/// each a letter, a digit, '.', '_' or '-', not starting with '.'.
/// e.g. "contains ',' (character 4)", "is empty", "starts with '.'".
std::string safe_name_problem(std::string_view name);

inline bool is_safe_name(std::string_view name) { return safe_name_problem(name).empty(); }

/// `name` quoted for a message, whatever it holds: control bytes as \xNN, cut after 80
/// characters ('my\x0aname', 'aaaa...').
std::string quoted_name(std::string_view name);

/// The rule in words, for "expected ..." in messages.
inline constexpr const char* kSafeNameRule =
    "1 to 64 letters, digits, '.', '_' or '-', not starting with '.'";

}  // namespace mindgraph
