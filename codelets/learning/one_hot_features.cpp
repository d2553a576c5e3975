// learning.one_hot_features: a discrete state as a one-hot feature vector, so that the
// linear Q learner (learning.linear_q) over it IS tabular Q-learning: with f(s) = e_s,
// Q(s, a) = w_a . e_s = w[a][s], and the TD update w_a += alpha delta f(s) changes w[a][s]
// alone, by alpha (r + gamma max_a' w[a'][s'] - w[a][s]): CST's QLearning (tabular) with the
// selections of action.epsilon_greedy or action.boltzmann, and the weights, checkpoints and
// weight files of every other learner. A state outside 0 .. states - 1 is an error naming
// the codelet, the memory and the value.
#include <fmt/format.h>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::codelets {

class OneHotFeatures final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&OneHotFeatures::state_, "state", "the state's index, 0 .. states - 1"),
        output(&OneHotFeatures::features_, "features", "e_state: 1 at the state, 0 elsewhere"),
        output(&OneHotFeatures::support_, "support",
               "the one non-zero entry (for the selection and the learner)", optional));
  }
  static Manifest manifest() {
    return Manifest("learning.one_hot_features",
                    "A discrete state as a one-hot vector: learning.linear_q over it is "
                    "tabular Q-learning",
                    "learning")
        .ports(ports())
        .param_int("states", std::nullopt, "the number of states (the vector's size)", 1,
                   FeatureSupport::kCapacity * 4096);
  }
  explicit OneHotFeatures(const CodeletConfig& c) : states_(c.param<int>("states")) {
    bind_ports(*this, c);
    features_.ref() = Vector::Zero(states_);
    features_.commit();
    if (support_.bound()) {
      support_.ref().count = 0;
      support_.commit();
    }
  }
  void proc() override {
    const std::int64_t s = *state_;
    if (s < 0 || s >= states_) [[unlikely]]
      throw InputError(
          diagnostic_at("codelet '" + name() + "'",
                        fmt::format("input 'state' (memory '{}') is {}, outside 0 .. {}",
                                    state_.memory().name(), s, states_ - 1),
                        fmt::format("a state index below params.states ({})", states_)));
    Vector& f = features_.ref();
    if (last_ >= 0) f[last_] = 0.0;
    f[s] = 1.0;
    last_ = s;
    features_.commit();
    if (support_.bound()) {
      FeatureSupport& sup = support_.ref();
      sup.index[0] = static_cast<int>(s);
      sup.count = 1;
      support_.commit();
    }
  }

  // Where the 1 is: the features memory is restored with the mind, and this must agree with
  // it so that the next cycle clears the right entry.
  void save_state(std::ostream& out) const override { state_io::put(out, last_); }
  void load_state(std::istream& in) override { state_io::get(in, last_); }

 private:
  Input<std::int64_t> state_;
  Output<Vector> features_;
  Output<FeatureSupport> support_;
  int states_;
  std::int64_t last_ = -1;  // where the 1 is (the rest are zeros)
};
void add_one_hot_features(Registry& registry) { registry.add_codelet<OneHotFeatures>(); }

}  // namespace mindgraph::codelets
