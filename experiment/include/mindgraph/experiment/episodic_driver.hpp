#pragma once
// The phase machine of the episodic protocols (episodic over any world, grid_episodic,
// multi_agent), written once: a phase starts (begin_phase), runs its planned episodes (none
// when the phase is empty), each ending at the protocol's own test (cycle() true) or at the
// phase's step limit, then ends (end_phase), and the next phase starts. On top of it, the
// whole phases a run folder drives: training with checkpoints, a stop and a resume, and the
// test phase. A template over the protocol, not a base class, so that the per-step calls
// (cycle()) stay direct and inlinable.
//
// What a protocol gives it (as private members, the driver a friend): the state `s_`,
// `phase_`, `phase_started_`, `in_episode_`, `resumed_`, `t_`, `wall_before_`,
// `phase_t0_ns_`, `observers_`, `trace_`; its records `train_` (with `wall_seconds`,
// `interrupted`) and `test_`; and begin_phase(), begin_episode(), cycle(), end_episode(),
// flush_trace(), resume_training(record), episodes_done(), episodes_planned() and
// set_test_wall_seconds(seconds). What it measures per step and per episode stays its own.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <utility>

#include "mindgraph/experiment/protocol.hpp"

namespace mindgraph::experiment {

class AtomicFile;

/// Progress: (episodes done, episodes planned, steps so far).
using ProgressFn = std::function<void(std::int64_t, std::int64_t, std::int64_t)>;

/// What a checkpointed, interruptible training phase needs (docs/robustness.md), for a
/// protocol whose training record is `Record`. Every hook runs at an episode boundary only:
/// the per-step loop is untouched.
template <class Record>
struct PhaseHooks {
  /// Stops at the next episode boundary when *stop becomes true (record.interrupted).
  const std::atomic<bool>* stop = nullptr;
  /// Called with the record so far, the mind at an episode boundary: every
  /// `checkpoint_every` episodes (0: never), before the first episode of a fresh run, when
  /// stopped, and once training is complete (if this session ran at least one episode).
  std::int64_t checkpoint_every = 0;
  std::function<void(const Record&)> checkpoint;
  /// Continue this record (from a checkpoint, the mind restored to the same boundary)
  /// instead of starting a new one; its episodes are not run again. Moved from.
  Record* resume_from = nullptr;
};

namespace detail {
inline std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
inline double seconds_since(std::int64_t t0_ns) {
  return static_cast<double>(now_ns() - t0_ns) * 1e-9;
}
}  // namespace detail

struct EpisodicDriver {
  /// Protocol::step(): one cycle, starting a phase or an episode first if needed. True when
  /// the cycle ended an episode.
  template <class P>
  static bool step(P& p) {
    if (p.phase_ == Phase::Done) return false;
    if (!p.in_episode_) {
      if (!p.phase_started_) p.begin_phase();
      if (p.episodes_done() >= p.episodes_planned()) {  // an empty phase
        p.end_phase();
        return false;
      }
      p.begin_episode();
    }
    if (p.episode_step() >= step_limit(p) || p.cycle()) {
      p.end_episode();
      return true;
    }
    return false;
  }

  /// Protocol::run_episode(): the rest of the current episode, or the next one (across an
  /// empty phase). False when the protocol is done.
  template <class P>
  static bool run_episode(P& p) {
    while (p.phase_ != Phase::Done) {
      if (!p.in_episode_) {
        if (!p.phase_started_) p.begin_phase();
        if (p.episodes_done() >= p.episodes_planned()) {
          p.end_phase();
          continue;
        }
        p.begin_episode();
      }
      if (p.episode_step() < step_limit(p))
        while (!p.cycle()) {
        }
      p.end_episode();
      return true;
    }
    return false;
  }

  /// Puts the protocol at the start of `phase` (Train: a new record; Test: new tests).
  template <class P>
  static void restart(P& p, const ProtocolSettings& settings, Phase phase) {
    p.s_ = settings;
    p.phase_ = phase;
    p.phase_started_ = false;
    p.in_episode_ = false;
    p.resumed_ = false;
    p.t_ = 0;
    if (phase == Phase::Train) {
      p.train_ = {};
      p.wall_before_ = 0;
    }
    if (phase != Phase::Done) p.test_ = {};
  }

  /// Continues `record` (checked by the protocol to fit this run) at the episode boundary
  /// it was taken at: its episodes are not run again, its wall time is added to.
  template <class P, class Record>
  static void adopt_training(P& p, Record&& record) {
    p.train_ = std::forward<Record>(record);
    p.train_.interrupted = false;
    p.wall_before_ = p.train_.wall_seconds;
    p.phase_ = Phase::Train;
    p.phase_started_ = false;
    p.in_episode_ = false;
    p.resumed_ = true;
  }

  /// Protocol::skip_training(): straight to the test phase (evaluate).
  template <class P>
  static void skip_training(P& p) {
    if (p.phase_ != Phase::Train) return;
    if (p.in_episode_) throw std::logic_error("skip_training() in the middle of an episode");
    p.phase_ = Phase::Test;
    p.phase_started_ = false;
  }

  /// The end of the current phase: its wall time, the trace flushed after the test phase,
  /// the next phase, the phase observers.
  template <class P>
  static void end_phase(P& p) {
    const Phase ended = p.phase_;
    if (ended == Phase::Train) {
      p.train_.wall_seconds = p.wall_before_ + detail::seconds_since(p.phase_t0_ns_);
      p.phase_ = Phase::Test;
    } else {
      p.flush_trace();
      p.set_test_wall_seconds(detail::seconds_since(p.phase_t0_ns_));
      p.phase_ = Phase::Done;
    }
    p.phase_started_ = false;
    if (p.observers_ != nullptr)
      for (const auto& f : p.observers_->phase) f(ended);
  }

  /// The training phase of a run: from its start, or from `hooks.resume_from`; checkpointed
  /// as the hooks say; stopped early at an episode boundary when *hooks.stop becomes true
  /// (the record's `interrupted`). Returns the record. A record that does not fit the run
  /// throws std::invalid_argument (resume_training).
  template <class P, class Record>
  static const Record& train(P& p, const ProtocolSettings& s, const ProgressFn& progress,
                             const PhaseHooks<Record>& hooks) {
    restart(p, s, Phase::Train);
    if (hooks.resume_from != nullptr) p.resume_training(std::move(*hooks.resume_from));
    const std::int64_t first = p.episodes_done();
    const auto checkpoint = [&] {
      if (!hooks.checkpoint) return;
      p.train_.wall_seconds = p.wall_before_ + detail::seconds_since(p.phase_t0_ns_);
      hooks.checkpoint(p.train_);
    };
    p.begin_phase();  // the record's shape, so that even the first checkpoint resumes
    const std::int64_t every = hooks.checkpoint_every;
    // A fresh run checkpoints before its first episode too: the run's identity is on disk
    // from the start, so `--resume DIR` alone works however early the run was killed.
    if (every > 0 && hooks.resume_from == nullptr) checkpoint();
    for (std::int64_t e = first; e < s.episodes; ++e) {
      if (hooks.stop != nullptr && hooks.stop->load(std::memory_order_relaxed)) {
        p.train_.interrupted = true;
        checkpoint();
        break;
      }
      if (every > 0 && e > first && e % every == 0) checkpoint();
      run_episode(p);
      if (progress && (e % 64 == 63 || e + 1 == s.episodes))
        progress(e + 1, s.episodes, p.train_.total_steps);
    }
    if (s.episodes == first && p.phase_ == Phase::Train) end_phase(p);  // nothing left to run
    if (!p.train_.interrupted && first < s.episodes && every > 0) checkpoint();  // complete
    p.train_.wall_seconds = p.wall_before_ + detail::seconds_since(p.phase_t0_ns_);
    return p.train_;
  }

  /// The test phase from its start (docs/model.md section 9 for the grid): greedy, no
  /// learning, the test_trace.csv rows streamed to `trace` if given. Stops between two test
  /// episodes when *stop becomes true; true when it did.
  template <class P>
  static bool test(P& p, const ProtocolSettings& s, AtomicFile* trace,
                   const std::atomic<bool>* stop) {
    p.s_ = s;
    p.phase_ = Phase::Test;
    p.phase_started_ = false;
    p.in_episode_ = false;
    AtomicFile* const saved_trace = p.trace_;
    p.trace_ = trace;
    p.begin_phase();
    bool interrupted = false;
    for (std::int64_t i = 0; i < s.test_episodes; ++i) {
      if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
        interrupted = true;
        p.flush_trace();
        break;
      }
      run_episode(p);
    }
    if (s.test_episodes == 0) end_phase(p);
    p.set_test_wall_seconds(detail::seconds_since(p.phase_t0_ns_));
    p.trace_ = saved_trace;
    return interrupted;
  }

 private:
  template <class P>
  static std::int64_t step_limit(const P& p) {
    return p.phase_ == Phase::Train ? p.s_.max_steps : p.s_.test_max_steps;
  }
};

}  // namespace mindgraph::experiment
