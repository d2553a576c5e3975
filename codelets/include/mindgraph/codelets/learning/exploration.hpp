#pragma once
// Action selection over Q(s, .) (docs/model.md section 8): greedy, epsilon-greedy, Boltzmann,
// and the linear epsilon schedule. Written once: action.epsilon_greedy, the run protocol's test
// phase (greedy) and the fused benchmark loop call these, so both sides of `mindgraph bench` draw
// the same random numbers in the same order.
#include <algorithm>

#include "mindgraph/random.hpp"

namespace mindgraph::learning {

/// The action with the largest value; the lowest index among equal ones.
inline int greedy(const double* q, int n) {
  int best = 0;
  for (int a = 1; a < n; ++a) {
    if (q[a] > q[best]) best = a;
  }
  return best;
}

/// Draws one rng.uniform(); if it is < eps, returns rng.uniform_int(0, n - 1) (a second
/// draw); else greedy(q, n). The first draw happens even when eps is 0, so the stream does not
/// depend on eps; the test phase calls greedy() and draws nothing.
int epsilon_greedy(const double* q, int n, double eps, Rng& rng);

/// Boltzmann (softmax) selection, as CST's QLearning offers beside epsilon-greedy: action a
/// with probability exp((q[a] - max q) / temperature) / sum over b of the same (the maximum
/// subtracted so that no exponential overflows; the probabilities are unchanged). One
/// rng.uniform() per call, whatever the temperature. A temperature that is not above 0 (or
/// not finite) throws std::invalid_argument naming it. n is at most 64.
int boltzmann(const double* q, int n, double temperature, Rng& rng);

/// The exploration rate of one step: the schedule's epsilon times a factor (the
/// selection's modulable epsilon_scale), at most 1. Scale 1 is the schedule's epsilon bit
/// for bit.
inline double scaled_epsilon(double epsilon, double scale) {
  return std::min(1.0, scale * epsilon);
}

/// Linear decay: after each episode epsilon = max(floor, epsilon - 1 / total_episodes),
/// computed by repeated subtraction as the authors' code does (so the bits of epsilon after
/// n episodes are those of n subtractions, not of start - n / total).
struct EpsilonSchedule {
  double start = 1.0;
  double floor = 0.01;
  long total_episodes = 25000;
  /// The epsilon after one more episode.
  double next(double eps) const;
  /// The epsilon used in episode `episodes_done` (0-based): start after 0 episodes.
  double after(long episodes_done) const;
};

/// The number of episodes epsilon decays over: `decay_episodes` when it is > 0, else the
/// episodes the run plans (docs/model.md's 1 / total_episodes). 0 or less: epsilon stays.
inline long decay_length(long decay_episodes, long planned_episodes) {
  return decay_episodes > 0 ? decay_episodes : planned_episodes;
}

}  // namespace mindgraph::learning
