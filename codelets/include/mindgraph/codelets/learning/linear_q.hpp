#pragma once
// The linear Q-learner's mathematics (docs/model.md section 8): Q(s, a) = w_a . f(s) with one
// weight row per action and the TD(0) Q-learning update. Written once: learning.linear_q and
// action.epsilon_greedy call it, and so does the fused benchmark loop (experiment/), so both
// sides of `mindgraph bench` run the same code. Nothing here knows a world. Allocation-free
// per step. (Selection and the epsilon schedule: exploration.hpp.)
//
// Bits: q_value is THE definition of Q. It sums w[a][i] * f[i] sequentially in feature
// order, starting from +0.0, with no FMA (the project compiles with -ffp-contract=off). It
// skips features that are exactly 0: for finite weights, adding w * 0.0 (= +-0.0) to the sum
// never changes it, so the result is bit-identical to the plain dense loop; only a weight
// that is already inf or NaN (a diverged run) would differ. q_values gives the same bits for
// all actions at once from a list of the non-zero features (about 10 of docs/model.md's 50),
// roughly twice as fast as five dense loops. td_update skips zeros the same way.
#include <Eigen/Core>
#include <vector>

#include "mindgraph/random.hpp"
#include "mindgraph/value_type.hpp"

namespace mindgraph::learning {

/// actions x features, row-major: row a is contiguous, as in the weight files. The
/// framework's matrix memory type, so the weights live in a memory without a copy.
using Weights = Matrix;

enum class WeightInit {
  Paper,  // U(0.001, 0.009)
  Code,   // U(0, 0.01), the authors' code
};

/// Fills w (already sized actions x features) row by row, feature by feature within a row,
/// each weight one rng.uniform(lo, hi) draw: lo + (hi - lo) * uniform().
void init_weights(Weights& w, WeightInit init, Rng& rng);

/// Q(s, a) = sum over i, in order, of w(a, i) * f[i]; f has w.cols() entries.
inline double q_value(const Weights& w, int action, const double* f) {
  const double* row = w.data() + static_cast<Eigen::Index>(action) * w.cols();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < w.cols(); ++i) {
    if (f[i] != 0.0) sum += row[i] * f[i];
  }
  return sum;
}

/// The non-zero entries of a feature vector, in feature order: `count` indices, ascending.
/// The kernels below that take one visit only these: docs/model.md's 50 features have about 10
/// non-zero ones. A view: the indices live in a Support or in a feature_support memory.
struct SupportView {
  const int* index = nullptr;
  int count = 0;
  const int* begin() const { return index; }
  const int* end() const { return index + count; }
};

/// Owns the indices of a SupportView, for vectors of up to a fixed number of features (the
/// learner keeps f(s')'s support for the next cycle's f(s): each vector is scanned once).
class Support {
 public:
  Support() = default;
  /// Room for vectors of n features (allocates; do it once, outside the cycle).
  explicit Support(Eigen::Index n) : index_(static_cast<std::size_t>(n)) {}
  /// Finds the non-zero entries of f[0..n), n at most the size given at construction.
  /// Allocation-free and branch-free (the pattern of zeros changes every step).
  void scan(const double* f, Eigen::Index n);
  /// Copies another support (allocation-free when it fits, which the caller ensures). Inline:
  /// the learner copies ~10 indices every cycle, cheaper than a call and a memmove.
  void assign(SupportView other) {
    if (other.count > capacity()) [[unlikely]]
      throw_too_small(other.count);
    for (int j = 0; j < other.count; ++j) index_[static_cast<std::size_t>(j)] = other.index[j];
    count_ = other.count;
  }
  /// Lets `write(int* index)` put the indices in place (room for capacity()); it returns
  /// their count. For code that finds the non-zero entries as it writes the vector.
  template <class Write>
  void build(Write&& write) {
    count_ = write(index_.data());
  }
  const int* begin() const { return index_.data(); }
  const int* end() const { return index_.data() + count_; }
  int count() const { return count_; }
  Eigen::Index capacity() const { return static_cast<Eigen::Index>(index_.size()); }
  operator SupportView() const { return {index_.data(), count_}; }  // NOLINT: a view of it
  friend void swap(Support& a, Support& b) noexcept {
    a.index_.swap(b.index_);
    std::swap(a.count_, b.count_);
  }

 private:
  [[noreturn]] void throw_too_small(int count) const;
  std::vector<int> index_;
  int count_ = 0;
};

/// q_value(w, action, f), visiting only the support of f (the same bits).
double q_value(const Weights& w, int action, const double* f, SupportView support);

/// out[a] = q_value(w, a, f) for every action (same bits; the actions are interleaved).
void q_values(const Weights& w, const double* f, double* out);
/// The same, from the support of f found before.
void q_values(const Weights& w, const double* f, SupportView support, double* out);

/// max over a of q_value(w, a, f).
double max_q(const Weights& w, const double* f);

enum class Terminal {
  Bootstrap,  // the authors: the target is r + gamma * max Q(s', .) even on the dying step
  Proper,     // the target is r alone on a terminal (dying) step
};

/// One Q-learning step on the weight row of `action`:
///   target = reward + gamma * max_a' Q(s', a')   (Proper and terminal: target = reward,
///                                                 and f_next is not read, may be null)
///   delta  = target - q_sa
///   w(action, i) += (alpha * delta) * f[i]       for every i (exact zeros skipped: no-ops)
/// max Q(s', .) uses the weights before the update, as the authors' code does. q_sa is
/// Q(s, action) computed when the action was chosen. Returns delta. An episode cut by the
/// step limit is not terminal: pass terminal = true only for death.
double td_update(Weights& w, const double* f, int action, double reward, const double* f_next,
                 bool terminal, Terminal mode, double alpha, double gamma, double q_sa);

/// The same update with the supports of f and f_next found before (same bits).
double td_update(Weights& w, const double* f, SupportView support, int action, double reward,
                 const double* f_next, SupportView support_next, bool terminal, Terminal mode,
                 double alpha, double gamma, double q_sa);

}  // namespace mindgraph::learning
