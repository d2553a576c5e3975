#include "mindgraph/codelets/learning/exploration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

int boltzmann(const double* q, int n, double temperature, Rng& rng) {
  if (!(temperature > 0.0) || !std::isfinite(temperature))
    throw std::invalid_argument("the Boltzmann temperature is " + std::to_string(temperature) +
                                ": it must be a finite number above 0");
  constexpr int kMax = 64;
  if (n < 1 || n > kMax)
    throw std::invalid_argument("Boltzmann selection over " + std::to_string(n) +
                                " actions (1 .. 64)");
  const double top = q[greedy(q, n)];
  double weight[kMax];
  double total = 0.0;
  for (int a = 0; a < n; ++a) {
    weight[a] = std::exp((q[a] - top) / temperature);
    total += weight[a];
  }
  // The greedy action's weight is exp(0) = 1, so total >= 1: the draw always lands.
  const double u = rng.uniform() * total;
  double cumulative = 0.0;
  for (int a = 0; a < n - 1; ++a) {
    cumulative += weight[a];
    if (u < cumulative) return a;
  }
  return n - 1;
}

}  // namespace mindgraph::learning
