#pragma once
// What the live session tests share: a short run's options, waiting for a frame, and a
// run on a thread of its own.
#include <catch2/catch.hpp>
#include <chrono>
#include <string>
#include <thread>

#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/live/session.hpp"

namespace live_test {

/// `episodes` training episodes of at most 400 steps, then `test_episodes` tests.
inline mindgraph::experiment::ExperimentOptions live_run(int episodes, int test_episodes = 2) {
  mindgraph::experiment::ExperimentOptions o;
  o.run_values = {{"episodes", std::to_string(episodes)},
                  {"max_steps", "400"},
                  {"test_episodes", std::to_string(test_episodes)},
                  {"test_max_steps", "400"}};
  return o;
}

/// Waits (up to 10 s) until `ok(frame)` holds for the newest frame; returns that frame.
template <class F>
mindgraph::live::Frame wait_for_frame(mindgraph::live::LiveSession& s, F ok) {
  using namespace std::chrono_literals;
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < until) {
    mindgraph::live::Frame f = s.latest();
    if (ok(f)) return f;
    std::this_thread::sleep_for(2ms);
  }
  FAIL("timed out waiting for a frame");
  return {};
}

/// Runs `exp` on a thread of its own. On destruction it asks the run to stop (unless
/// `stop_at_end` is false: then the run goes to its end) and joins.
struct RunThread {
  mindgraph::experiment::Experiment& exp;
  bool stop_at_end;
  std::thread thread;
  explicit RunThread(mindgraph::experiment::Experiment& e, bool stop = true)
      : exp(e), stop_at_end(stop), thread([this] { exp.run(); }) {}
  RunThread(const RunThread&) = delete;
  RunThread& operator=(const RunThread&) = delete;
  ~RunThread() {
    if (stop_at_end) exp.request_stop();
    if (thread.joinable()) thread.join();
  }
};

}  // namespace live_test
