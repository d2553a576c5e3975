#pragma once
// The two ways a correct program can still fail a run, each with its own exit code
// (docs/robustness.md, "Signals and exit codes"), neither of them a bug:
//  - the learning diverged: a weight, a Q-value, a reward or a drive became NaN or
//    infinite (exit 4): the numbers are meaningless from then on, so the run stops at that
//    episode, marked incomplete, rather than writing weight files full of nan;
//  - an output could not be written: disk full, permission denied, a folder that is a
//    file (exit 5), naming the path and saying whether `--resume` can continue.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mindgraph::experiment {

inline constexpr int kExitDiverged = 4;
inline constexpr int kExitOutputError = 5;

/// The causes a divergence message names, one per kind of value that went out of range:
/// the weights (learning) or the world's own numbers. Shared by every protocol that checks.
inline constexpr const char* kLearningCause =
    "the TD updates grew without bound: a learning rate (the learner's alpha) too large for "
    "this architecture's features is the usual cause (the paper's alpha is 0.0001)";
inline constexpr const char* kWorldCause =
    "a value beyond a double's range: the world's numbers (metabolism, homeostasis, energy "
    "bounds, recharge) or a reward weight are the usual cause";

class RunDiverged : public std::runtime_error {
 public:
  RunDiverged(std::string what, std::string phase, std::int64_t episode, std::string quantity,
              double value)
      : std::runtime_error(std::move(what)),
        phase_(std::move(phase)),
        episode_(episode),
        quantity_(std::move(quantity)),
        value_(value) {}
  const std::string& phase() const { return phase_; }
  std::int64_t episode() const { return episode_; }
  const std::string& quantity() const { return quantity_; }  // "weights", "reward", ...
  double value() const { return value_; }

 private:
  std::string phase_;
  std::int64_t episode_;
  std::string quantity_;
  double value_;
};

class OutputError : public std::runtime_error {
 public:
  OutputError(std::string what, std::string path, int error_number)
      : std::runtime_error(std::move(what)), path_(std::move(path)), errno_(error_number) {}
  const std::string& path() const { return path_; }
  int error_number() const { return errno_; }

 private:
  std::string path_;
  int errno_;
};

}  // namespace mindgraph::experiment
