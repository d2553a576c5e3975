#include "mindgraph/codelets/learning/linear_q.hpp"

#include <algorithm>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace mindgraph::learning {

void init_weights(Weights& w, WeightInit init, Rng& rng) {
  const double lo = init == WeightInit::Paper ? 0.001 : 0.0;
  const double hi = init == WeightInit::Paper ? 0.009 : 0.01;
  for (Eigen::Index a = 0; a < w.rows(); ++a) {
    for (Eigen::Index i = 0; i < w.cols(); ++i) w(a, i) = rng.uniform(lo, hi);
  }
}

namespace {

// Feature vectors up to this size are scanned into an index list on the stack by the
// kernels that are not given a Support.
constexpr Eigen::Index kMaxSparse = 512;

// The indices of the non-zero entries of f, in order, without branches: each index is
// written, and the count moves on only past a non-zero entry. With SSE2 (every x86-64) two
// entries are compared at once. f[i] != 0.0 is true for NaN, as _mm_cmpneq_pd is.
int nonzero_indices(const double* f, Eigen::Index n, int* idx) {
  int k = 0;
  Eigen::Index i = 0;
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  for (; i + 2 <= n; i += 2) {
    const int mask = _mm_movemask_pd(_mm_cmpneq_pd(_mm_loadu_pd(f + i), zero));
    idx[k] = static_cast<int>(i);
    k += mask & 1;
    idx[k] = static_cast<int>(i + 1);
    k += mask >> 1;
  }
#endif
  for (; i < n; ++i) {
    idx[k] = static_cast<int>(i);
    k += f[i] != 0.0 ? 1 : 0;
  }
  return k;
}

// The five actions (docs/model.md section 3), with the sums in registers.
constexpr Eigen::Index kFixedActions = 5;

// Feature-major: each sum still adds its terms in feature order, so it is bit-identical to
// q_value(w, a, f); the independent sums of the actions overlap in the pipeline.
template <Eigen::Index A>
void sparse_sums(const double* data, Eigen::Index n, const double* f, const int* idx, int k,
                 double* out) {
  double sum[A] = {};
  for (int j = 0; j < k; ++j) {
    const Eigen::Index i = idx[j];
    const double fi = f[i];
    for (Eigen::Index a = 0; a < A; ++a) sum[a] += data[a * n + i] * fi;
  }
  for (Eigen::Index a = 0; a < A; ++a) out[a] = sum[a];
}

void sums(const Weights& w, const double* f, const int* idx, int k, double* out) {
  const Eigen::Index actions = w.rows();
  const Eigen::Index n = w.cols();
  const double* data = w.data();
  if (actions == kFixedActions) {
    sparse_sums<kFixedActions>(data, n, f, idx, k, out);
    return;
  }
  if (actions == 4) {  // the arena's four actions: the same sums, in registers
    sparse_sums<4>(data, n, f, idx, k, out);
    return;
  }
  std::fill(out, out + actions, 0.0);
  for (int j = 0; j < k; ++j) {
    const Eigen::Index i = idx[j];
    for (Eigen::Index a = 0; a < actions; ++a) out[a] += data[a * n + i] * f[i];
  }
}

constexpr Eigen::Index kStackActions = 16;

double max_of_sums(const Weights& w, const double* f, const int* idx, int k) {
  if (w.rows() <= kStackActions) {
    double q[kStackActions];
    sums(w, f, idx, k, q);
    return *std::max_element(q, q + w.rows());
  }
  const double* data = w.data();
  const Eigen::Index n = w.cols();
  double best = 0.0;
  for (Eigen::Index a = 0; a < w.rows(); ++a) {
    double sum = 0.0;
    for (int j = 0; j < k; ++j) sum += data[a * n + idx[j]] * f[idx[j]];
    best = a == 0 ? sum : std::max(best, sum);
  }
  return best;
}

// The update proper, shared by both td_update forms.
double update_row(Weights& w, const double* f, const int* idx, int k, int action, double target,
                  double alpha, double q_sa) {
  const double delta = target - q_sa;
  const double step = alpha * delta;
  double* row = w.data() + static_cast<Eigen::Index>(action) * w.cols();
  for (int j = 0; j < k; ++j) row[idx[j]] += step * f[idx[j]];
  return delta;
}

}  // namespace

void Support::scan(const double* f, Eigen::Index n) {
  if (n > capacity())
    throw std::logic_error("feature support: " + std::to_string(n) + " features, room for " +
                           std::to_string(capacity()));
  count_ = nonzero_indices(f, n, index_.data());
}

void Support::throw_too_small(int count) const {
  throw std::logic_error("feature support: " + std::to_string(count) + " entries, room for " +
                         std::to_string(capacity()));
}

double q_value(const Weights& w, int action, const double* f, SupportView support) {
  const double* row = w.data() + static_cast<Eigen::Index>(action) * w.cols();
  double sum = 0.0;
  for (const int i : support) sum += row[i] * f[i];
  return sum;
}

void q_values(const Weights& w, const double* f, double* out) {
  const Eigen::Index n = w.cols();
  if (n > kMaxSparse) {
    for (Eigen::Index a = 0; a < w.rows(); ++a) out[a] = q_value(w, static_cast<int>(a), f);
    return;
  }
  int idx[kMaxSparse];
  const int k = nonzero_indices(f, n, idx);
  sums(w, f, idx, k, out);
}

void q_values(const Weights& w, const double* f, SupportView support, double* out) {
  sums(w, f, support.index, support.count, out);
}

double max_q(const Weights& w, const double* f) {
  if (w.cols() <= kMaxSparse) {
    int idx[kMaxSparse];
    const int k = nonzero_indices(f, w.cols(), idx);
    return max_of_sums(w, f, idx, k);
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
  const Eigen::Index n = w.cols();
  if (n <= kMaxSparse) {
    int idx[kMaxSparse];
    const int k = nonzero_indices(f, n, idx);
    return update_row(w, f, idx, k, action, target, alpha, q_sa);
  }
  const double delta = target - q_sa;
  const double step = alpha * delta;
  double* row = w.data() + static_cast<Eigen::Index>(action) * n;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (f[i] != 0.0) row[i] += step * f[i];
  }
  return delta;
}

double td_update(Weights& w, const double* f, SupportView support, int action, double reward,
                 const double* f_next, SupportView support_next, bool terminal, Terminal mode,
                 double alpha, double gamma, double q_sa) {
  const bool cut = terminal && mode == Terminal::Proper;
  const double target =
      cut ? reward
          : reward + gamma * max_of_sums(w, f_next, support_next.index, support_next.count);
  return update_row(w, f, support.index, support.count, action, target, alpha, q_sa);
}

}  // namespace mindgraph::learning
