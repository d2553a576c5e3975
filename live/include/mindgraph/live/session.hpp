#pragma once
// The bridge between a running experiment and the live server. The mind's thread calls
// the observers (registered by attach()); the server's thread reads frames and sends
// controls.
//
// Off the hot path by construction:
//  - a cycle costs one relaxed atomic load (is any control active?) and a countdown; every
//    `check_every` cycles the clock is read, and at most `max_fps` times a second the state
//    is copied into a preallocated frame (no allocation), then handed over with a try_lock
//    (never waits: when the server is reading, this frame is skipped);
//  - controls arrive through atomics; pausing blocks the mind's thread between two cycles
//    on a condition variable (only while paused or slowed down, never when running free).
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/live/describe.hpp"
#include "mindgraph/live/source.hpp"

namespace mindgraph {
class Mind;
class Memory;
class Codelet;
}  // namespace mindgraph
namespace mindgraph::experiment {
class Experiment;
}  // namespace mindgraph::experiment

namespace mindgraph::live {

struct SessionOptions {
  double max_fps = 30;             // frames published per second, at most
  std::int64_t check_every = 256;  // cycles between two clock reads when running free
  bool start_paused = false;
};

/// A frame's copy of the protocol's world (experiment::WorldSnapshot), copied with the
/// frame: assigning to a frame that has one copies in place (no allocation).
class WorldCopy {
 public:
  WorldCopy() = default;
  explicit WorldCopy(std::unique_ptr<experiment::WorldSnapshot> s) : s_(std::move(s)) {}
  WorldCopy(const WorldCopy& o) : s_(o.s_ ? o.s_->clone() : nullptr) {}
  WorldCopy& operator=(const WorldCopy& o) {
    if (this == &o) return *this;
    if (!o.s_) {
      s_.reset();
    } else if (s_) {
      s_->copy_from(*o.s_);
    } else {
      s_ = o.s_->clone();
    }
    return *this;
  }
  WorldCopy(WorldCopy&&) = default;
  WorldCopy& operator=(WorldCopy&&) = default;
  ~WorldCopy() = default;
  experiment::WorldSnapshot* get() const { return s_.get(); }
  explicit operator bool() const { return s_ != nullptr; }

 private:
  std::unique_ptr<experiment::WorldSnapshot> s_;
};

/// One published state. Sized once (attach()); copied without allocating.
struct Frame {
  std::uint64_t seq = 0;
  experiment::Phase phase = experiment::Phase::Train;
  std::int64_t episode = 0;  // episodes done in the phase
  std::int64_t episodes_planned = 0;
  std::int64_t step = 0;    // steps of the current episode
  std::uint64_t cycle = 0;  // the mind's cycles so far
  bool paused = false;
  bool done = false;                // the run has ended
  double speed = 0;                 // cycles per second asked for (0: full speed)
  double cycles_per_second = 0;     // measured
  std::vector<double> values;       // the memories' values, in the layout of describe()
  std::vector<std::uint64_t> runs;  // per codelet (nodes() order)
  std::vector<double> activation;
  WorldCopy world;                   // the protocol's world, when it shows one
  std::int64_t episodes_ended = 0;   // episodes ended since the session started
  experiment::EpisodeStats last_episode{};
};

class LiveSession final : public Source {
 public:
  explicit LiveSession(SessionOptions options = {});
  ~LiveSession() override;
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  /// Binds to `exp` (its observers) and describes it; nullptr detaches (the run ended:
  /// the last frame stays, with done set). On the mind's thread, before it runs.
  void attach(experiment::Experiment* exp);

  // --- Source (server thread) ---------------------------------------------------------
  std::string mode() const override { return "live"; }
  std::string architecture_json() const override;
  std::string state_json() override;
  bool frame_since(std::uint64_t& seen, std::string& out) override;
  nlohmann::json control(const nlohmann::json& request) override;
  std::optional<std::string> file(std::string_view) const override { return std::nullopt; }

  /// The newest frame (a copy), for tests and the benchmark.
  Frame latest();
  /// Frames published so far.
  std::uint64_t published() const { return seq_.load(std::memory_order_acquire); }

  // --- controls (any thread; what POST /api/control calls) ----------------------------
  void pause();
  void resume();
  void step(std::int64_t cycles = 1);
  void step_episode();
  /// Cycles per second; 0: full speed.
  void set_speed(double cycles_per_second);

 private:
  void on_cycle();
  void on_episode_end(const experiment::EpisodeStats& e);
  void slow_path();
  void hold();  // blocks while paused (between two cycles)
  void capture(bool holding);
  /// Hands back_ over; `wait`: take the lock even when the server holds it (pauses only).
  void publish(bool wait);
  void update_active();
  nlohmann::json frame_json(const Frame& f) const;

  SessionOptions options_;
  experiment::Experiment* exp_ = nullptr;
  const Mind* mind_ = nullptr;
  std::string architecture_;  // built once by attach()

  // What a frame reads, resolved once.
  std::vector<ValueSlot> slots_;
  // Names and kinds of the slots, kept apart from the memories: frames are formatted after
  // the run's mind is gone too (--live-wait).
  std::vector<std::string> slot_names_;
  std::vector<std::string> codelet_names_;
  std::array<std::vector<std::string>, 2> measure_names_;  // per phase (Train, Test)

  // Mind's thread only.
  Frame back_;
  std::int64_t countdown_ = 0;
  std::chrono::steady_clock::time_point last_publish_{}, last_rate_{}, next_cycle_due_{};
  std::uint64_t last_rate_cycle_ = 0;
  double measured_rate_ = 0;
  std::int64_t episodes_ended_ = 0;
  experiment::EpisodeStats last_episode_{};

  // Shared: the front frame under frame_mutex_ (try_lock on the mind's side).
  std::mutex frame_mutex_;
  Frame front_;
  std::atomic<std::uint64_t> seq_{0};
  bool detached_ = false;  // under frame_mutex_

  // Controls.
  std::atomic<bool> active_{false};  // any of the below: the cycle leaves the fast path
  std::atomic<bool> paused_{false};
  std::atomic<std::int64_t> step_budget_{0};  // cycles to run while paused
  std::atomic<bool> step_episode_{false};     // run to the episode's end, then pause
  std::atomic<double> speed_{0};
  std::mutex control_mutex_;
  std::condition_variable control_cv_;
};

}  // namespace mindgraph::live
