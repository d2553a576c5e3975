// The linear Q-learner: Q values (bit-exact against the dense loop), greedy ties, the TD
// update in both terminal modes, weight initialisation and the epsilon schedule.
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <vector>

#include "mindgraph/codelets/learning/exploration.hpp"
#include "mindgraph/codelets/learning/features.hpp"
#include "mindgraph/codelets/learning/linear_q.hpp"

using namespace mindgraph;
using namespace mindgraph::grid;
using namespace mindgraph::learning;

namespace {

double dense_q(const Weights& w, int a, const double* f) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < w.cols(); ++i) sum += w(a, i) * f[i];
  return sum;
}

Weights small_weights() {
  Weights w(2, 3);
  w << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  return w;
}

}  // namespace

TEST_CASE("learning: Q values skip zero features with the dense loop's exact bits", "[learning]") {
  const GridWorldConfig cfg = reference_world(Metabolism::Slow, WorldKind::Same);
  const FeatureLayout layout;
  Rng rng(17);
  Weights w(kActionCount, layout.size(cfg));
  for (Eigen::Index a = 0; a < w.rows(); ++a) {
    for (Eigen::Index i = 0; i < w.cols(); ++i) w(a, i) = rng.uniform(-40, 40);
  }
  std::vector<double> f(layout.size(cfg));
  double q[kActionCount];
  for (int trial = 0; trial < 300; ++trial) {
    GridState s;
    reset(cfg, s, rng);
    s.level[0] += rng.uniform();  // non-integer drives
    f = features_of(layout, cfg, s);
    q_values(w, f.data(), q);
    for (int a = 0; a < kActionCount; ++a) {
      REQUIRE(q_value(w, a, f.data()) == dense_q(w, a, f.data()));
      REQUIRE(q[a] == dense_q(w, a, f.data()));
    }
    REQUIRE(max_q(w, f.data()) == *std::max_element(q, q + kActionCount));
  }
}

TEST_CASE("learning: the kernels given a feature support give the dense bits", "[learning]") {
  Rng rng(5);
  // Odd and even sizes (the scan compares two entries at a time), a dense vector, -0.0
  // (a zero) and NaN (not a zero, as for f[i] != 0.0).
  for (const Eigen::Index n :
       {Eigen::Index{1}, Eigen::Index{3}, Eigen::Index{8}, Eigen::Index{50}, Eigen::Index{51}}) {
    INFO("features: " << n);
    Weights w(kActionCount, n);
    for (Eigen::Index a = 0; a < w.rows(); ++a)
      for (Eigen::Index i = 0; i < n; ++i) w(a, i) = rng.uniform(-3, 3);
    std::vector<double> f(static_cast<std::size_t>(n)), g(f.size());
    Support sf(n), sg(n);
    for (int trial = 0; trial < 200; ++trial) {
      int expected = 0;
      for (auto& v : f) {
        const double u = rng.uniform();
        v = u < 0.6 ? (u < 0.1 ? -0.0 : 0.0) : rng.uniform(-2, 2);
        expected += v != 0.0 ? 1 : 0;
      }
      for (auto& v : g) v = rng.uniform() < 0.5 ? 0.0 : rng.uniform(-2, 2);
      sf.scan(f.data(), n);
      sg.scan(g.data(), n);
      REQUIRE(sf.count() == expected);
      for (const int i : sf) REQUIRE(f[static_cast<std::size_t>(i)] != 0.0);
      REQUIRE(std::is_sorted(sf.begin(), sf.end()));
      double q[kActionCount];
      q_values(w, f.data(), sf, q);
      for (int a = 0; a < kActionCount; ++a) {
        REQUIRE(q[a] == dense_q(w, a, f.data()));
        REQUIRE(q_value(w, a, f.data(), sf) == dense_q(w, a, f.data()));
      }
      const int a = static_cast<int>(rng.uniform_int(0, kActionCount - 1));
      const double q_sa = q[a];
      for (const Terminal mode : {Terminal::Bootstrap, Terminal::Proper}) {
        for (const bool terminal : {false, true}) {
          Weights dense = w, sparse = w;
          const double d1 =
              td_update(dense, f.data(), a, 0.5, g.data(), terminal, mode, 0.1, 0.9, q_sa);
          const double d2 =
              td_update(sparse, f.data(), sf, a, 0.5, g.data(), sg, terminal, mode, 0.1, 0.9, q_sa);
          REQUIRE(d1 == d2);
          REQUIRE(dense == sparse);
        }
      }
    }
    f.assign(f.size(), 1.0);
    f.back() = std::numeric_limits<double>::quiet_NaN();
    sf.scan(f.data(), n);
    REQUIRE(sf.count() == n);
  }
  Support small(4);
  const double too_long[6] = {};
  REQUIRE_THROWS_WITH(small.scan(too_long, 6), Catch::Contains("6 features, room for 4"));
  const int six[6] = {0, 1, 2, 3, 4, 5};
  REQUIRE_THROWS_WITH(small.assign({six, 6}), Catch::Contains("6 entries, room for 4"));
  small.assign({six + 1, 3});
  REQUIRE(small.count() == 3);
  REQUIRE(std::equal(small.begin(), small.end(), six + 1));
}

TEST_CASE("learning: greedy takes the lowest index among equal values", "[learning]") {
  const double ties[] = {1, 3, 3, 2, 3};
  REQUIRE(greedy(ties, 5) == 1);
  const double flat[] = {0, 0, 0, 0, 0};
  REQUIRE(greedy(flat, 5) == 0);
  const double last[] = {-5, -4, -3, -2, -1};
  REQUIRE(greedy(last, 5) == 4);
  const double neg_zero[] = {-0.0, 0.0};
  REQUIRE(greedy(neg_zero, 2) == 0);  // -0 == +0: a tie
}

TEST_CASE("learning: the TD update, bootstrapping and proper terminal handling", "[learning]") {
  const double f[] = {1, 0, 2};
  const double f_next[] = {0, 1, 0};
  const double alpha = 0.1, gamma = 0.9, reward = 1;
  Weights w = small_weights();
  const double q_sa = q_value(w, 0, f);  // 0.1 + 0.6
  REQUIRE(q_sa == 0.1 * 1 + 0.3 * 2);

  SECTION("non-terminal: target r + gamma * max Q(s', .) = 1 + 0.9 * 0.5") {
    const double delta =
        td_update(w, f, 0, reward, f_next, false, Terminal::Bootstrap, alpha, gamma, q_sa);
    const double expected_delta = (reward + gamma * 0.5) - q_sa;
    REQUIRE(delta == expected_delta);
    REQUIRE(delta == Approx(0.75));
    REQUIRE(w(0, 0) == 0.1 + (alpha * expected_delta) * 1);
    REQUIRE(w(0, 1) == 0.2);  // a zero feature leaves its weight
    REQUIRE(w(0, 2) == 0.3 + (alpha * expected_delta) * 2);
    REQUIRE(w.row(1) == small_weights().row(1));
  }
  SECTION("terminal, the authors' bootstrap: the same target") {
    Weights v = small_weights();
    td_update(v, f, 0, reward, f_next, false, Terminal::Bootstrap, alpha, gamma, q_sa);
    const double delta =
        td_update(w, f, 0, reward, f_next, true, Terminal::Bootstrap, alpha, gamma, q_sa);
    REQUIRE(delta == Approx(0.75));
    REQUIRE(w == v);
  }
  SECTION("terminal, proper: the target is the reward alone; f_next is not read") {
    const double delta =
        td_update(w, f, 0, reward, nullptr, true, Terminal::Proper, alpha, gamma, q_sa);
    REQUIRE(delta == reward - q_sa);
    REQUIRE(w(0, 2) == 0.3 + (alpha * (reward - q_sa)) * 2);
  }
  SECTION("proper, not terminal: bootstraps") {
    const double delta =
        td_update(w, f, 0, reward, f_next, false, Terminal::Proper, alpha, gamma, q_sa);
    REQUIRE(delta == Approx(0.75));
  }
  SECTION("the update of the second row") {
    const double q1 = q_value(w, 1, f);  // 0.4 + 1.2
    const double delta =
        td_update(w, f, 1, -2, f_next, false, Terminal::Bootstrap, alpha, gamma, q1);
    REQUIRE(delta == (-2 + gamma * 0.5) - q1);
    REQUIRE(w.row(0) == small_weights().row(0));
  }
}

TEST_CASE("learning: weight initialisation, row by row, in both ranges", "[learning]") {
  Weights w(kActionCount, 50);
  Rng rng(42), replay(42);
  init_weights(w, WeightInit::Code, rng);
  for (Eigen::Index a = 0; a < w.rows(); ++a) {
    for (Eigen::Index i = 0; i < w.cols(); ++i) {
      REQUIRE(w(a, i) == 0.0 + (0.01 - 0.0) * replay.uniform());
      REQUIRE((w(a, i) >= 0 && w(a, i) < 0.01));
    }
  }
  init_weights(w, WeightInit::Paper, rng);
  REQUIRE(w.minCoeff() >= 0.001);
  REQUIRE(w.maxCoeff() < 0.009);
  replay.uniform();  // w(0, 0); the draws go row by row
  REQUIRE(w(0, 1) == 0.001 + (0.009 - 0.001) * replay.uniform());
}

TEST_CASE("learning: epsilon decays linearly by repeated subtraction to its floor", "[learning]") {
  const EpsilonSchedule sched{1.0, 0.01, 25000};
  REQUIRE(sched.after(0) == 1.0);
  REQUIRE(sched.after(1) == 1.0 - 1.0 / 25000);
  REQUIRE(sched.after(2) == (1.0 - 1.0 / 25000) - 1.0 / 25000);
  REQUIRE(sched.after(12500) == Approx(0.5).margin(1e-9));
  double eps = 1.0;
  for (int e = 0; e < 1000; ++e) eps = sched.next(eps);
  REQUIRE(eps == sched.after(1000));
  REQUIRE(sched.after(24749) > 0.01);
  REQUIRE(sched.after(24750) == 0.01);  // the floor is reached after 24,750 episodes
  REQUIRE(sched.after(25000) == 0.01);
  REQUIRE(sched.next(0.01) == 0.01);
  const EpsilonSchedule short_run{1.0, 0.05, 10};
  REQUIRE(short_run.after(5) == Approx(0.5));
  REQUIRE(short_run.after(10) == 0.05);
}

TEST_CASE("learning: epsilon-greedy draws one uniform, and one integer when exploring",
          "[learning]") {
  const double q[] = {0, 2, 1, 2, 0};
  SECTION("epsilon 0: greedy, one draw") {
    Rng rng(1), replay(1);
    REQUIRE(epsilon_greedy(q, 5, 0.0, rng) == 1);
    replay.uniform();
    REQUIRE(rng == replay);
  }
  SECTION("epsilon 1: random, two draws") {
    Rng rng(1), replay(1);
    for (int t = 0; t < 100; ++t) {
      const int a = epsilon_greedy(q, 5, 1.0, rng);
      replay.uniform();
      REQUIRE(a == replay.uniform_int(0, 4));
    }
    REQUIRE(rng == replay);
  }
  SECTION("epsilon 0.3: the explore test is uniform() < eps") {
    Rng rng(8), replay(8);
    int explored = 0;
    for (int t = 0; t < 1000; ++t) {
      const int a = epsilon_greedy(q, 5, 0.3, rng);
      if (replay.uniform() < 0.3) {
        ++explored;
        REQUIRE(a == replay.uniform_int(0, 4));
      } else {
        REQUIRE(a == 1);
      }
    }
    REQUIRE(rng == replay);
    REQUIRE(explored > 240);
    REQUIRE(explored < 360);
  }
}
