#pragma once
// The phase state machine of the episodic protocols (grid_episodic, multi_agent), written
// once: a phase starts (begin_phase), runs its planned episodes (none when the phase is
// empty), each ending at the protocol's own test (cycle() true) or at the phase's step
// limit, then ends (end_phase), and the next phase starts. A template over the protocol, not
// a base class, so that the per-step calls (cycle()) stay direct and inlinable.
#include <cstdint>

#include "mindgraph/experiment/protocol.hpp"

namespace mindgraph::experiment {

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

 private:
  template <class P>
  static std::int64_t step_limit(const P& p) {
    return p.phase_ == Phase::Train ? p.s_.max_steps : p.s_.test_max_steps;
  }
};

}  // namespace mindgraph::experiment
