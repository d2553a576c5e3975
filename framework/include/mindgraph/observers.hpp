#pragma once
// Events of a Mind for loggers, recorders, progress bars and viewers (Boost.Signals2).
// The Mind checks a plain flag before emitting, so with nobody connected the cycle pays
// one predictable branch per event kind, not a signal call (measured in
// framework/bench: docs/performance.md).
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
  boost::signals2::connection on_codelet_ran(const CodeletSignal::slot_type& s) {
    codelets_ = true;
    return codelet_ran_.connect(s);
  }
  boost::signals2::connection on_episode_begin(const EpisodeSignal::slot_type& s) {
    return episode_begin_.connect(s);
  }
  boost::signals2::connection on_episode_end(const EpisodeSignal::slot_type& s) {
    return episode_end_.connect(s);
  }
  /// Every memory of the mind (connect after the memories exist; the Mind forwards).
  boost::signals2::connection on_memory_changed(const MemorySignal::slot_type& s);

 private:
  friend class Mind;
  friend class CycleRunner;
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
