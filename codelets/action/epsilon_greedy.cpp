// action.epsilon_greedy: epsilon-greedy over Q(s, .) = W f(s) (docs/model.md section 8), with the
// linear decay: epsilon starts at `start` and after each training episode drops by
// 1 / episodes (floor `floor`). Greedy (no random draw) when the run is not exploring
// (the test phase). Ties go to the lowest action index.
//
// The exploration rate a step uses is min(1, epsilon_scale * epsilon): `epsilon_scale` is
// modulable, so a memory (an emotion) can raise or lower exploration from cycle to cycle
// while the schedule keeps annealing it across episodes. Scale 1 (the default) is the
// schedule alone, bit for bit. The `epsilon` output is the schedule's value.
//
// It reads the features and the weights of the previous cycle (declare both inputs with
// `previous: true`): it chooses the action of this cycle from the state reached by the last.
#include <algorithm>
#include <array>
#include <stdexcept>

#include "mindgraph/codelets/learning/exploration.hpp"
#include "mindgraph/codelets/learning/linear_q.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"
#include "mindgraph/wiring.hpp"

namespace mindgraph::codelets {

class EpsilonGreedy final : public Codelet {
 public:
  static constexpr int kMaxActions = 64;
  static constexpr auto ports() {
    return port_list(
        input(&EpsilonGreedy::features_, "features", "f(s) (previous-cycle read)"),
        input(&EpsilonGreedy::weights_, "weights", "the learner's weights (previous-cycle read)"),
        input(&EpsilonGreedy::support_, "support",
              "the non-zero entries of `features` (previous-cycle read, as "
              "`features`); unbound: the selection finds them",
              optional),
        output(&EpsilonGreedy::action_, "action", "the chosen action"),
        output(&EpsilonGreedy::q_out_, "q_values",
               "Q(s, .) as this cycle's selection computed it (learning.linear_q "
               "reads it for Q(s, a) instead of computing it again)",
               optional),
        output(&EpsilonGreedy::epsilon_, "epsilon", "the exploration rate of the current episode",
               optional));
  }
  static Manifest manifest() {
    return Manifest("action.epsilon_greedy",
                    "Epsilon-greedy action selection with linear epsilon decay", "action")
        .ports(ports())
        .param_double("start", 1.0, "epsilon at the first episode", 0.0, 1.0)
        .param_double("floor", 0.01, "lowest epsilon", 0.0, 1.0)
        .param_double("epsilon_scale", 1.0,
                      "factor on the scheduled epsilon, read each step; the step explores "
                      "with min(1, epsilon_scale * epsilon)",
                      0.0)
        .modulable()
        .param_int("decay_episodes", 0,
                   "epsilon drops by 1/decay_episodes per episode; 0: the episodes the run "
                   "plans (docs/model.md section 8)",
                   0);
  }

  explicit EpsilonGreedy(const CodeletConfig& c)
      : epsilon_value_(c.param<double>("start")),
        floor_(c.param<double>("floor")),
        decay_episodes_(c.param<int>("decay_episodes")),
        scale_(c.param_source("epsilon_scale")) {
    bind_ports(*this, c);
    if (epsilon_.bound()) epsilon_.set(epsilon_value_);
    // Weights already sized by their learner (declared before this codelet) must fit the
    // features: another size is an input error at load, not a failure in cycle 0. (A
    // learner declared after this codelet checks the same from its side.)
    const Matrix& w = *weights_;
    const Eigen::Index n_features = features_->size();
    if (w.cols() > 0 && n_features > 0 && w.cols() != n_features) {
      Diagnostic d;  // (field by field: GCC 12 warns about the aggregate form)
      d.where = c.wiring_ != nullptr ? c.wiring_->where : SourceLocation{};
      if (c.wiring_ != nullptr)
        for (const PortBinding& b : c.wiring_->inputs)
          if (b.port == "features" && !b.where.file.empty()) d.where = b.where;
      d.message = "codelet '" + c.name() +
                  "' (action.epsilon_greedy): input `features` is memory '" +
                  features_.memory().name() + "' of " + std::to_string(n_features) +
                  " entries, but its `weights` ('" + weights_.memory().name() + "') are " +
                  std::to_string(w.rows()) + " x " + std::to_string(w.cols()) +
                  " (the learner's features have " + std::to_string(w.cols()) + " entries)";
      d.expected = "the features vector of " + std::to_string(w.cols()) +
                   " entries the weights' learner reads";
      throw InputError(std::move(d));
    }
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
    const int a = context().exploring
                      ? learning::epsilon_greedy(
                            q, n, learning::scaled_epsilon(epsilon_value_, scale_.get()), rng())
                      : learning::greedy(q, n);
    if (q_out_.bound()) q_out_.commit();
    action_.set(a);
  }

  void on_episode_end() override {
    if (!context().exploring) return;
    const long total = learning::decay_length(decay_episodes_, context().episodes_planned);
    if (total <= 0) return;
    learning::EpsilonSchedule schedule{1.0, floor_, total};
    epsilon_value_ = schedule.next(epsilon_value_);
    if (epsilon_.bound()) epsilon_.set(epsilon_value_);
  }

  // The schedule's current epsilon is the one value kept across episodes (checkpoints).
  void save_state(std::ostream& out) const override { state_io::put(out, epsilon_value_); }
  void load_state(std::istream& in) override {
    state_io::get(in, epsilon_value_);
    if (epsilon_.bound()) epsilon_.set(epsilon_value_);
  }

 private:
  Input<Vector> features_;
  Input<Matrix> weights_;
  Input<FeatureSupport> support_;
  Output<std::int64_t> action_;
  Output<Vector> q_out_;
  Output<double> epsilon_;
  double epsilon_value_;
  double floor_;
  int decay_episodes_;
  ParamSource scale_;
  std::array<double, kMaxActions> q_{};
};
void add_epsilon_greedy(Registry& registry) { registry.add_codelet<EpsilonGreedy>(); }

}  // namespace mindgraph::codelets
