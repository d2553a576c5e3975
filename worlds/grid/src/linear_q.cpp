#include "mindgraph/grid/linear_q.hpp"

#include <algorithm>

namespace mindgraph::grid {

void init_weights(Weights& w, WeightInit init, Rng& rng) {
  const double lo = init == WeightInit::Paper ? 0.001 : 0.0;
  const double hi = init == WeightInit::Paper ? 0.009 : 0.01;
  for (Eigen::Index a = 0; a < w.rows(); ++a) {
    for (Eigen::Index i = 0; i < w.cols(); ++i) w(a, i) = rng.uniform(lo, hi);
  }
}

namespace {

// Feature vectors up to this size are scanned into an index list on the stack.
constexpr Eigen::Index kMaxSparse = 512;

// The indices of the non-zero entries of f, in order, without branches (the pattern of
// zeros changes every step, so a branch per feature mispredicts often).
int nonzero_indices(const double* f, Eigen::Index n, int* idx) {
  int k = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    idx[k] = static_cast<int>(i);
    k += f[i] != 0.0 ? 1 : 0;
  }
  return k;
}

// The spec's five actions, with the sums in registers.
constexpr Eigen::Index kFixedActions = 5;

template <Eigen::Index A>
void sparse_sums(const double* data, Eigen::Index n, const double* f, const int* idx, int k,
                 double* out) {
  double sum[A] = {};
  for (int j = 0; j < k; ++j) {
    const Eigen::Index i = idx[j];
    for (Eigen::Index a = 0; a < A; ++a) sum[a] += data[a * n + i] * f[i];
  }
  for (Eigen::Index a = 0; a < A; ++a) out[a] = sum[a];
}

}  // namespace

void q_values(const Weights& w, const double* f, double* out) {
  const Eigen::Index actions = w.rows();
  const Eigen::Index n = w.cols();
  if (n > kMaxSparse) {
    for (Eigen::Index a = 0; a < actions; ++a) out[a] = q_value(w, static_cast<int>(a), f);
    return;
  }
  int idx[kMaxSparse];
  const int k = nonzero_indices(f, n, idx);
  const double* data = w.data();
  // Feature-major: each sum still adds its terms in feature order, so it is bit-identical to
  // q_value(w, a, f); the independent sums of the actions overlap in the pipeline.
  if (actions == kFixedActions) {
    sparse_sums<kFixedActions>(data, n, f, idx, k, out);
    return;
  }
  std::fill(out, out + actions, 0.0);
  for (int j = 0; j < k; ++j) {
    const Eigen::Index i = idx[j];
    for (Eigen::Index a = 0; a < actions; ++a) out[a] += data[a * n + i] * f[i];
  }
}

double max_q(const Weights& w, const double* f) {
  constexpr Eigen::Index kStack = 16;
  if (w.rows() <= kStack) {
    double q[kStack];
    q_values(w, f, q);
    return *std::max_element(q, q + w.rows());
  }
  double best = q_value(w, 0, f);
  for (Eigen::Index a = 1; a < w.rows(); ++a)
    best = std::max(best, q_value(w, static_cast<int>(a), f));
  return best;
}

double td_update(Weights& w, const double* f, int action, double reward, const double* f_next,
                 bool terminal, Terminal mode, double alpha, double gamma, double q_sa) {
  const bool cut = terminal && mode == Terminal::Proper;
  const double target = cut ? reward : reward + gamma * max_q(w, f_next);
  const double delta = target - q_sa;
  const double step = alpha * delta;
  double* row = w.data() + static_cast<Eigen::Index>(action) * w.cols();
  const Eigen::Index n = w.cols();
  if (n <= kMaxSparse) {
    // The same updates as the loop below, found without a branch per feature.
    int idx[kMaxSparse];
    const int k = nonzero_indices(f, n, idx);
    for (int j = 0; j < k; ++j) row[idx[j]] += step * f[idx[j]];
    return delta;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (f[i] != 0.0) row[i] += step * f[i];
  }
  return delta;
}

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

}  // namespace mindgraph::grid
