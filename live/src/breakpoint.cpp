#include "mindgraph/live/breakpoint.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace mindgraph::live {
namespace {
constexpr const char* kExpected =
    "death, episode_end, station [NAME], or MEMORY OP NUMBER (OP one of < <= > >= == !=; "
    "MEMORY[K] for a vector's element), e.g. 'drive < -5'";

[[noreturn]] void fail(std::string_view text, const std::string& why) {
  throw BreakpointError("breakpoint '" + std::string(text) + "': " + why + "; expected " +
                        kExpected);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
}
}  // namespace

const char* op_text(Breakpoint::Op op) {
  switch (op) {
    case Breakpoint::Op::Lt:
      return "<";
    case Breakpoint::Op::Le:
      return "<=";
    case Breakpoint::Op::Gt:
      return ">";
    case Breakpoint::Op::Ge:
      return ">=";
    case Breakpoint::Op::Eq:
      return "==";
    case Breakpoint::Op::Ne:
      return "!=";
  }
  return "?";
}

bool compare(Breakpoint::Op op, double a, double b) {
  switch (op) {
    case Breakpoint::Op::Lt:
      return a < b;
    case Breakpoint::Op::Le:
      return a <= b;
    case Breakpoint::Op::Gt:
      return a > b;
    case Breakpoint::Op::Ge:
      return a >= b;
    case Breakpoint::Op::Eq:
      return a == b;
    case Breakpoint::Op::Ne:
      return a != b;
  }
  return false;
}

Breakpoint parse_breakpoint(std::string_view original) {
  const std::string_view s = trim(original);
  if (s.empty()) fail(original, "empty");
  Breakpoint b;
  if (s == "death") {
    b.kind = Breakpoint::Kind::Death;
    b.text = "death";
    return b;
  }
  if (s == "episode_end") {
    b.kind = Breakpoint::Kind::EpisodeEnd;
    b.text = "episode_end";
    return b;
  }
  if (s.substr(0, 7) == "station" &&
      (s.size() == 7 || std::isspace(static_cast<unsigned char>(s[7])))) {
    b.kind = Breakpoint::Kind::Station;
    const std::string_view name = trim(s.substr(7));
    for (char c : name)
      if (!is_name_char(c)) fail(original, "'" + std::string(name) + "' is not a station name");
    b.station = std::string(name);
    b.text = name.empty() ? "station" : "station " + b.station;
    return b;
  }
  // MEMORY[K] OP NUMBER
  std::size_t i = 0;
  while (i < s.size() && is_name_char(s[i])) ++i;
  if (i == 0) fail(original, "no memory name at its start");
  b.kind = Breakpoint::Kind::Compare;
  b.memory = std::string(s.substr(0, i));
  std::string_view rest = trim(s.substr(i));
  if (!rest.empty() && rest.front() == '[') {
    const auto close = rest.find(']');
    if (close == std::string_view::npos) fail(original, "'[' without ']'");
    const std::string_view k = trim(rest.substr(1, close - 1));
    std::int64_t index = -1;
    const auto [end, ec] = std::from_chars(k.data(), k.data() + k.size(), index);
    if (ec != std::errc() || end != k.data() + k.size() || index < 0)
      fail(original, "the element index '" + std::string(k) + "' is not an integer >= 0");
    b.index = index;
    rest = trim(rest.substr(close + 1));
  }
  static constexpr std::pair<std::string_view, Breakpoint::Op> kOps[] = {
      {"<=", Breakpoint::Op::Le}, {">=", Breakpoint::Op::Ge}, {"==", Breakpoint::Op::Eq},
      {"!=", Breakpoint::Op::Ne}, {"<", Breakpoint::Op::Lt},  {">", Breakpoint::Op::Gt}};
  bool found = false;
  for (const auto& [text, op] : kOps)
    if (rest.substr(0, text.size()) == text) {
      b.op = op;
      rest = trim(rest.substr(text.size()));
      found = true;
      break;
    }
  if (!found)
    fail(original, rest.empty() ? "no comparison after '" + b.memory + "'"
                                : "'" + std::string(rest) + "' is not a comparison");
  if (rest.empty()) fail(original, "no number after the comparison");
  const std::string number(rest);
  char* end = nullptr;
  b.value = std::strtod(number.c_str(), &end);
  if (end != number.c_str() + number.size() || !std::isfinite(b.value))
    fail(original, "'" + number + "' is not a finite number");
  std::string t = b.memory;
  if (b.index >= 0) t += "[" + std::to_string(b.index) + "]";
  b.text = t + " " + op_text(b.op) + " " + number;
  return b;
}

}  // namespace mindgraph::live
