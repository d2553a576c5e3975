#pragma once
// Breakpoints of the live page (docs/live.md, "Breakpoints"): conditions that pause the
// mind between two cycles. Set by `--live-break EXPR` or POST /api/breakpoints.
//
//   death              the agent died (pauses after the dying step, at the episode's end)
//   episode_end        any episode ended
//   station [NAME]     the agent entered a station (any, or the one named)
//   MEMORY OP NUMBER   a double/int/bool memory (or a vector's element MEMORY[K]) compared
//                      with a number; OP is one of < <= > >= == !=
//
// Conditions on memories and stations fire when they become true (not on every cycle they
// hold), so Resume goes on until they become true again.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mindgraph::live {

/// A breakpoint's text that does not parse: what() says what was expected.
class BreakpointError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct Breakpoint {
  enum class Kind { Death, EpisodeEnd, Station, Compare };
  enum class Op { Lt, Le, Gt, Ge, Eq, Ne };
  Kind kind = Kind::Death;
  std::string text;         // normalised: "drive < -5", "station A", "death"
  std::string memory;       // Compare
  std::int64_t index = -1;  // Compare on a vector's element; -1: a scalar memory
  Op op = Op::Lt;
  double value = 0;
  std::string station;  // Station: its name; empty: any station
};

/// The grammar above as one line; BreakpointError naming the text and what was expected.
Breakpoint parse_breakpoint(std::string_view text);
/// "<", "<=", ...
const char* op_text(Breakpoint::Op op);
bool compare(Breakpoint::Op op, double a, double b);

}  // namespace mindgraph::live
