// action.boltzmann: Boltzmann (softmax) selection over Q(s, .) = W f(s), CST's other
// QLearning policy beside epsilon-greedy: action a with probability proportional to
// exp(Q(s, a) / temperature). High temperatures explore almost uniformly, low ones almost
// greedily; `temperature` is modulable, so a memory (an emotion, a mood, a schedule of one's
// own) can set it from cycle to cycle. In the test phase (not exploring) it is greedy, as
// action.epsilon_greedy is, unless `test: softmax`.
//
// Like action.epsilon_greedy it reads the features and the weights of the previous cycle
// (declare both inputs with `previous: true`), and publishes Q(s, .) for the learner.
#include <array>
#include <stdexcept>
#include <string>

#include "mindgraph/codelets/learning/exploration.hpp"
#include "mindgraph/codelets/learning/linear_q.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class BoltzmannSelection final : public Codelet {
 public:
  static constexpr int kMaxActions = 64;
  static constexpr auto ports() {
    return port_list(
        input(&BoltzmannSelection::features_, "features", "f(s) (previous-cycle read)"),
        input(&BoltzmannSelection::weights_, "weights",
              "the learner's weights (previous-cycle read)"),
        input(&BoltzmannSelection::support_, "support",
              "the non-zero entries of `features` (previous-cycle read, as `features`); "
              "unbound: the selection finds them",
              optional),
        output(&BoltzmannSelection::action_, "action", "the chosen action"),
        output(&BoltzmannSelection::q_out_, "q_values",
               "Q(s, .) as this cycle's selection computed it (learning.linear_q reads it "
               "for Q(s, a) instead of computing it again)",
               optional));
  }
  static Manifest manifest() {
    return Manifest("action.boltzmann",
                    "Boltzmann (softmax) action selection over Q(s, .), temperature modulable",
                    "action")
        .ports(ports())
        .param_double("temperature", 1.0,
                      "softmax temperature, read each step: P(a) is proportional to "
                      "exp(Q(s, a) / temperature)",
                      1e-9)
        .modulable()
        .param_choice("test", "greedy", {"greedy", "softmax"},
                      "the test phase (not exploring): greedy (no random draw), or softmax "
                      "as in training");
  }

  explicit BoltzmannSelection(const CodeletConfig& c)
      : temperature_(c.param_source("temperature")),
        softmax_in_test_(c.param<std::string>("test") == "softmax") {
    bind_ports(*this, c);
  }

  void proc() override {
    const Matrix& w = *weights_;
    const int n = static_cast<int>(w.rows());
    if (n > kMaxActions || w.cols() != features_->size())
      throw std::logic_error("weights are " + std::to_string(w.rows()) + " x " +
                             std::to_string(w.cols()) + " but the features have " +
                             std::to_string(features_->size()) + " entries");
    double* q = q_.data();
    if (q_out_.bound()) {
      Vector& out = q_out_.ref();
      if (out.size() != n) out.resize(n);  // once: the weights keep their shape
      q = out.data();
    }
    if (support_.bound()) {
      learning::q_values(w, features_->data(), checked_support(*support_, w.cols()), q);
    } else {
      learning::q_values(w, features_->data(), q);
    }
    // A memory's value is clamped into the parameter's range (param_source.hpp): never 0.
    const double temperature = temperature_.get();
    const int a = context().exploring || softmax_in_test_
                      ? learning::boltzmann(q, n, temperature, rng())
                      : learning::greedy(q, n);
    if (q_out_.bound()) q_out_.commit();
    action_.set(a);
  }

 private:
  Input<Vector> features_;
  Input<Matrix> weights_;
  Input<FeatureSupport> support_;
  Output<std::int64_t> action_;
  Output<Vector> q_out_;
  ParamSource temperature_;  // a constant, or a memory
  bool softmax_in_test_;
  std::array<double, kMaxActions> q_{};
};
void add_boltzmann(Registry& registry) { registry.add_codelet<BoltzmannSelection>(); }

}  // namespace mindgraph::codelets
