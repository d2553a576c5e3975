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
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/live/breakpoint.hpp"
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
  /// Breakpoints added at attach() (--live-break); a memory or station they name that the
  /// mind does not have is an InputError naming the flag.
  std::vector<std::string> breakpoints = {};
  /// Where edits (POST /api/memory) are logged, one JSON object a line; empty: not logged.
  std::string edits_log = {};
  /// How long an inspector or an edit waits for the mind's thread to reach the end of a
  /// cycle (a mind left still, as in the request fuzzer, never does): then 400.
  double answer_timeout_seconds = 5;
};

/// Memories whose history the session keeps at once (the least recently asked goes), and
/// the frames of history kept for each.
inline constexpr std::size_t kMaxWatches = 4;
inline constexpr std::size_t kHistoryFrames = 120;
/// Elements of a memory beyond which its history is not kept (its value is still shown).
inline constexpr std::size_t kMaxHistoryElements = 4096;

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
  std::vector<std::uint64_t> procs;
  std::vector<double> activation;
  std::vector<double> threshold;
  std::int64_t breakpoint = -1;  // the id of the last breakpoint that fired, -1: none yet
  std::uint64_t breakpoint_cycle = 0;
  std::int64_t breakpoint_hits = 0;  // breakpoints fired since the session started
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

  // --- inspectors, edits, breakpoints (server thread; docs/live.md) ---------------------
  /// GET /api/memory?name=: the memory's whole value, its shape and its history over the
  /// last frames (kept from the first request on). Read on the mind's thread between two
  /// cycles; ControlError for an unknown memory or after the run.
  nlohmann::json memory(std::string_view name) override;
  /// GET /api/codelet?name=: parameters (bound ones with their memory's value), run and
  /// proc counts, time per run (timing is switched on by the first request), activation.
  nlohmann::json codelet(std::string_view name) override;
  /// POST /api/memory: {"name", "value"[, "index"]} or {"codelet", "param", "value"}; checked
  /// against the memory's type and shape, applied between two cycles, logged.
  nlohmann::json edit(const nlohmann::json& body) override;
  /// GET (body null) / POST /api/breakpoints: {"add": EXPR} or {"remove": ID}.
  nlohmann::json breakpoints(const nlohmann::json* body) override;
  /// Adds a breakpoint (BreakpointError for bad text, ControlError for a name the mind does
  /// not have); its id.
  std::int64_t add_breakpoint(const std::string& text);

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
  /// Runs `fn` on the mind's thread between two cycles (the server waits, 5 s at most).
  nlohmann::json on_mind(std::function<nlohmann::json()> fn);
  void run_tasks();  // the mind's thread
  void check_cycle_breaks();
  bool check_episode_breaks(const experiment::EpisodeStats& e);
  void break_hit(std::int64_t id);
  void relayout();
  void record_watches();
  /// The page held the mind's thread (paused, or slowed down) for `d`: added to the
  /// experiment's held time in its phase (Experiment::add_held_seconds), not the mind's.
  void add_held(std::chrono::steady_clock::duration d);
  nlohmann::json memory_now(const std::string& name);
  nlohmann::json codelet_now(const std::string& name);
  nlohmann::json edit_now(const nlohmann::json& body);

  SessionOptions options_;
  experiment::Experiment* exp_ = nullptr;
  const Mind* mind_ = nullptr;
  std::string architecture_;  // built by attach() (again when a vector's size changes)
  nlohmann::ordered_json architecture_obj_;  // the same as JSON (the mind's thread)

  // What a frame reads, resolved once.
  std::vector<ValueSlot> slots_;
  // Names and kinds of the slots, kept apart from the memories: frames are formatted after
  // the run's mind is gone too (--live-wait).
  std::vector<std::string> slot_names_;
  std::vector<std::string> codelet_names_;
  Mind* mutable_mind_ = nullptr;
  // slots_, slot_names_ and architecture_ as relayout() changes them (the mind's thread)
  // against frame_json() and architecture_json() (the server's).
  mutable std::mutex layout_mutex_;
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

  // Work for the mind's thread (inspectors, edits): queued by the server, run between two
  // cycles (or while held).
  struct Task {
    std::function<nlohmann::json()> fn;
    nlohmann::json result;
    std::string error;
    bool done = false;
  };
  std::mutex task_mutex_;
  std::condition_variable task_cv_;
  std::vector<Task*> tasks_;
  bool tasks_closed_ = true;  // under task_mutex_: no mind to run them (before/after the run)
  std::atomic<bool> tasks_pending_{false};

  // Histories of inspected memories (the mind's thread only: made by a task, filled at
  // each frame's capture into their preallocated rings).
  struct Watch {
    const Memory* memory = nullptr;
    std::size_t size = 0, rows = 0, cols = 0;
    std::vector<double> ring;  // kHistoryFrames * size
    std::vector<std::uint64_t> cycles;
    std::size_t next = 0, count = 0;
    std::uint64_t asked = 0;
  };
  std::vector<Watch> watches_;
  std::uint64_t watch_clock_ = 0;
  bool profiling_ = false;

  // Breakpoints: the server adds and removes them, the mind's thread evaluates them.
  struct ActiveBreak {
    std::int64_t id = 0;
    Breakpoint bp;
    const Memory* memory = nullptr;
    int station = -1;
    bool was = false;  // the condition held at the last check (they fire when it becomes true)
    std::int64_t hits = 0;
  };
  mutable std::mutex break_mutex_;
  std::vector<ActiveBreak> breaks_;
  std::int64_t next_break_id_ = 1;
  std::atomic<bool> cycle_breaks_{false};         // some breakpoint is checked after every cycle
  const experiment::Protocol* places_ = nullptr;  // what station breakpoints read
  std::vector<std::string> station_names_;
  std::int64_t break_hits_ = 0;
};

}  // namespace mindgraph::live
