#pragma once
// What every codelet may know about "now": the cycle, the episode, and the run's mode.
#include <cstdint>

namespace mindgraph {

struct CycleContext {
  std::uint64_t cycle = 0;         // cycles run by this mind so far (the current one)
  std::int64_t episode = -1;       // current episode, -1 before the first
  std::int64_t episode_step = 0;   // cycles run in the current episode
  bool learning = true;            // learners update (off in a test phase)
  bool exploring = true;           // action selection may explore (off: greedy)
  bool settling = false;           // inside Mind::settle(): bring memories up to date only
  std::int64_t episodes_planned = 0;  // episodes the current phase will run (0: unknown);
                                      // schedules such as epsilon decay read it
};

}  // namespace mindgraph
