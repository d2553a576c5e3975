#pragma once
// Events of a Mind for loggers, recorders, progress bars and viewers (Boost.Signals2).
// The Mind checks a plain flag before emitting (Signals2's empty() takes a lock), so with
// nobody connected the cycle pays one predictable branch per event kind, not a signal
// call (measured by framework/bench/bench_cycle.cpp; see docs/concepts.md).
//
// Connect before running: the flags are plain bools, read by the schedulers without
// synchronisation. A flag stays set after its slots are disconnected (the signal is then
// called with no slots: correct, a little slower). In the threaded mode, codelet_ran and
// memory changes are emitted on the codelet's thread, while it holds its memories' locks.
#include <boost/signals2/signal.hpp>
#include <cstdint>

namespace mindgraph {

class Codelet;
class Memory;
class Mind;

class Observers {
 public:
  using CycleSignal = boost::signals2::signal<void(const Mind&, std::uint64_t cycle)>;
  using CodeletSignal = boost::signals2::signal<void(const Codelet&)>;
  using EpisodeSignal = boost::signals2::signal<void(const Mind&, std::int64_t episode)>;
  using MemorySignal = boost::signals2::signal<void(const Memory&)>;

  boost::signals2::connection on_cycle_begin(const CycleSignal::slot_type& s) {
    cycles_ = true;
    return cycle_begin_.connect(s);
  }
  boost::signals2::connection on_cycle_end(const CycleSignal::slot_type& s) {
    cycles_ = true;
    return cycle_end_.connect(s);
  }
  boost::signals2::connection on_codelet_ran(const CodeletSignal::slot_type& s);
  boost::signals2::connection on_episode_begin(const EpisodeSignal::slot_type& s) {
    return episode_begin_.connect(s);
  }
  boost::signals2::connection on_episode_end(const EpisodeSignal::slot_type& s) {
    return episode_end_.connect(s);
  }
  /// Every declared memory of the mind, present and future (a container member's write is
  /// reported as a change of its container). Fires inside the write, on the writer's
  /// thread.
  boost::signals2::connection on_memory_changed(const MemorySignal::slot_type& s);

 private:
  friend class Mind;
  bool cycles_ = false;
  bool codelets_ = false;
  bool forwarding_memories_ = false;
  Mind* mind_ = nullptr;
  CycleSignal cycle_begin_, cycle_end_;
  CodeletSignal codelet_ran_;
  EpisodeSignal episode_begin_, episode_end_;
  MemorySignal memory_changed_;
};

}  // namespace mindgraph
