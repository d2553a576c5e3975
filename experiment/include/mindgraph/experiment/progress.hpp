#pragma once
// A progress bar with rate and ETA on stderr; silent when stderr is not a terminal or when
// disabled (--quiet), so logs and CI output stay clean.
#include <chrono>
#include <cstdint>
#include <string>

namespace mindgraph::experiment {

class Progress {
 public:
  Progress(std::string label, bool enabled);
  void update(std::int64_t done, std::int64_t total, std::int64_t steps);
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace mindgraph::experiment
