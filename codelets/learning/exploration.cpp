#include "mindgraph/codelets/learning/exploration.hpp"

#include <algorithm>

namespace mindgraph::learning {

double EpsilonSchedule::next(double eps) const {
  return std::max(floor, eps - 1.0 / static_cast<double>(total_episodes));
}

double EpsilonSchedule::after(long episodes_done) const {
  double eps = start;
  for (long e = 0; e < episodes_done; ++e) eps = next(eps);
  return eps;
}

int epsilon_greedy(const double* q, int n, double eps, Rng& rng) {
  if (rng.uniform() < eps) return static_cast<int>(rng.uniform_int(0, n - 1));
  return greedy(q, n);
}

}  // namespace mindgraph::learning
