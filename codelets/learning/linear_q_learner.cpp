// learning.linear_q: Q-learning with a linear function approximator (docs/model.md section 8).
// Q(s, a) = w_a . f(s); after each step w_a += alpha (r + gamma max_a' Q(s', a') - Q(s, a)) f(s).
// The weights live in the output memory itself (updated in place, no copy per cycle), so
// the action selection reads them and the run protocol saves and loads them there.
//
// Cycle contract: in a cycle this codelet sees the action chosen and executed in the cycle,
// the reward of its outcome and the features of the new state s'; it keeps f(s) from the
// previous cycle itself. During Mind::settle() (episode start) it only records f(s0).
#include <algorithm>
#include <stdexcept>

#include "mindgraph/codelets/learning/linear_q.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"
#include "mindgraph/wiring.hpp"

namespace mindgraph::codelets {

class LinearQLearner final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&LinearQLearner::features_, "features", "f(s') of the state reached this cycle"),
        input(&LinearQLearner::support_in_, "support",
              "the non-zero entries of `features` (learning.grid_features' "
              "`support`); unbound: the learner finds them",
              optional),
        input(&LinearQLearner::reward_, "reward", "the reward of this cycle's step"),
        input(&LinearQLearner::action_, "action", "the action executed this cycle"),
        input(&LinearQLearner::q_in_, "q_values",
              "Q(s, .) from this cycle's selection (action.epsilon_greedy's "
              "`q_values`, same features and weights): Q(s, a) is taken from it. "
              "Used only when it was written this cycle, after the last update, "
              "and the learner ran the cycle before; else (unbound, threaded mode) "
              "the learner computes Q(s, a)",
              optional),
        input(&LinearQLearner::world_, "world",
              "for terminal handling: the step was terminal when "
              "the agent died",
              optional),
        output(&LinearQLearner::weights_, "weights",
               "the weights, actions x features (updated in place)"),
        output(&LinearQLearner::td_error_, "td_error", "the TD error of the last update",
               optional));
  }
  static Manifest manifest() {
    return Manifest("learning.linear_q",
                    "Q-learning with a linear function approximator (Eigen), TD(0)", "learning")
        .ports(ports())
        .param_double("alpha", 0.0001, "learning rate", 0.0, 1.0)
        .modulable()
        .param_double("gamma", 0.9, "discount factor", 0.0, 1.0)
        .param_int("actions", grid::kActionCount, "number of actions (weight rows)", 1, 64)
        .param_choice("init", "paper", {"paper", "code", "zero"},
                      "weight initialisation: paper U(0.001, 0.009), code U(0, 0.01), zero")
        .param_choice("terminal", "bootstrap", {"bootstrap", "proper"},
                      "dying step: bootstrap from s' as the authors' code (default), or "
                      "proper terminal (target = r)");
  }

  explicit LinearQLearner(const CodeletConfig& c)
      : alpha_(c.param_source("alpha")),
        gamma_(c.param<double>("gamma")),
        terminal_(c.param<std::string>("terminal") == "proper" ? learning::Terminal::Proper
                                                               : learning::Terminal::Bootstrap) {
    bind_ports(*this, c);
    const auto n_features = features_->size();
    if (n_features == 0)
      throw std::invalid_argument(
          "the features memory '" + features_.memory().name() +
          "' is empty: declare the codelet that writes it before this learner");
    check_feature_sizes(c, n_features);
    const int actions = c.param<int>("actions");
    // The selection picks among the weights' rows: the motor must execute as many actions.
    c.declare_value_count(action_, actions, CodeletConfig::ValueRole::Chooses,
                          "learns " + std::to_string(actions) + " actions (params.actions)");
    Matrix& w = weights_.ref();
    w.resize(actions, n_features);
    const std::string init = c.param<std::string>("init");
    if (init == "zero") {
      w.setZero();
    } else {
      learning::init_weights(
          w, init == "code" ? learning::WeightInit::Code : learning::WeightInit::Paper,
          c.mind().rng());
    }
    weights_.commit();
    previous_ = Vector::Zero(n_features);
    supports_[0] = learning::Support(n_features);
    supports_[1] = learning::Support(n_features);
  }

  void on_episode_begin() override { primed_ = false; }

  /// The codelets this learner works with, already built, must agree on the number of
  /// features: the writer of `support` and of `q_values`, and every codelet reading this
  /// learner's weights, each has a `features` input of its own (learning.grid_features'
  /// output, the selection's input). A vector of another size there (a memory with
  /// `initial: [1, 2, 3]` wired to `features`) is an input error when the file is loaded,
  /// at this learner's `features` wiring, never a failure in the middle of a run.
  void check_feature_sizes(const CodeletConfig& c, Eigen::Index n_features) const {
    const Mind& mind = c.mind();
    const Memory* own = &features_.memory();
    const auto where = [&]() -> SourceLocation {
      if (c.wiring_ != nullptr)
        for (const PortBinding& b : c.wiring_->inputs)
          if (b.port == "features" && !b.where.file.empty()) return b.where;
      return c.wiring_ != nullptr ? c.wiring_->where : SourceLocation{};
    }();
    const auto check = [&](const CodeletNode& other, const std::string& relation) {
      const Memory* theirs = other.port("features");
      if (theirs == nullptr || theirs == own) return;
      const auto* v = dynamic_cast<const MemoryOf<Vector>*>(theirs);
      if (v == nullptr || v->value.size() == n_features || v->value.size() == 0) return;
      Diagnostic d;  // (field by field: GCC 12 warns about the aggregate form)
      d.where = where;
      d.message = "codelet '" + c.name() + "' (learning.linear_q): input `features` is memory '" +
                  own->name() + "' of " + std::to_string(n_features) + " entries, but codelet '" +
                  other.codelet->name() + "' (" + other.codelet->type_name() + "), " + relation +
                  ", has features '" + theirs->name() + "' of " + std::to_string(v->value.size()) +
                  " entries";
      d.expected = "a features vector of " + std::to_string(v->value.size()) +
                   " entries: the same memory as codelet '" + other.codelet->name() +
                   "' (`features: " + theirs->name() + "`), or that codelet rewired too";
      throw InputError(std::move(d));
    };
    if (support_in_.bound())
      if (const CodeletNode* w = mind.writer_of(support_in_.memory()))
        check(*w, "which writes its `support` ('" + support_in_.memory().name() + "')");
    if (q_in_.bound())
      if (const CodeletNode* w = mind.writer_of(q_in_.memory()))
        check(*w, "which writes its `q_values` ('" + q_in_.memory().name() + "')");
    const Memory* weights = &weights_.memory();
    for (const CodeletNode& node : mind.nodes()) {
      const bool reads =
          std::find(node.reads.begin(), node.reads.end(), weights) != node.reads.end() ||
          std::find(node.previous_reads.begin(), node.previous_reads.end(), weights) !=
              node.previous_reads.end();
      if (reads) check(node, "which reads its weights ('" + weights->name() + "')");
    }
  }

  // The selection's Q(s, .) is this learner's Q(s, .) when the selection ran this cycle
  // with the weights as this learner left them, on the features this learner kept last
  // cycle. (In the threaded mode the cycle does not advance, so this is never true there.)
  bool selection_q_fresh() const {
    const std::uint64_t now = context().cycle;
    return q_in_.bound() && last_cycle_ + 1 == now && q_in_.memory().timestamp() == now &&
           weights_.memory().timestamp() < now;
  }

  // The weights are in the output memory (saved with the memories). f(s) of the last cycle
  // and the primed flag are reset at every episode start; they are saved anyway, so that a
  // checkpoint restores this codelet exactly wherever it is taken.
  void save_state(std::ostream& out) const override {
    state_io::put(out, primed_);
    state_io::put_dense(out, previous_);
  }
  void load_state(std::istream& in) override {
    state_io::get(in, primed_);
    state_io::get_dense(in, previous_);
    kept().scan(previous_.data(), previous_.size());
  }

  void proc() override {
    const Vector& f = *features_;
    learning::Support& support = kept();
    learning::Support& support_next = next();
    if (f.size() != previous_.size())
      throw std::logic_error("feature vector has " + std::to_string(f.size()) +
                             " entries, the weights " + std::to_string(previous_.size()));
    // Each feature vector is scanned for its non-zero entries once: as f(s') now, and as
    // f(s) (the kept support) in the next cycle.
    if (support_in_.bound()) {
      support_next.assign(checked_support(*support_in_, f.size()));
    } else {
      support_next.scan(f.data(), f.size());
    }
    if (primed_ && !context().settling && context().learning) {
      Matrix& w = weights_.ref();
      const std::int64_t action = *action_;
      // The action indexes the weights' rows: a value from a memory the selection does not
      // write (an `initial: 99`) is an input error naming it, never a write out of bounds.
      if (action < 0 || action >= w.rows()) [[unlikely]]
        throw InputError(diagnostic_at(
            "codelet '" + name() + "'",
            "input 'action' (memory '" + action_.memory().name() + "') is " +
                std::to_string(action) + ", outside the weights' rows 0 .. " +
                std::to_string(w.rows() - 1),
            "the action of the selection that reads these weights (action.epsilon_greedy's), "
            "or a memory whose values stay in 0 .. " +
                std::to_string(w.rows() - 1)));
      const int a = static_cast<int>(action);
      const double q_sa = selection_q_fresh() && a < q_in_->size()
                              ? (*q_in_)[a]  // the same sums in the same order: the same bits
                              : learning::q_value(w, a, previous_.data(), support);
      const bool terminal = world_.bound() && world_->dead;
      const double delta =
          learning::td_update(w, previous_.data(), support, a, *reward_, f.data(), support_next,
                              terminal, terminal_, alpha_.get(), gamma_, q_sa);
      weights_.commit();
      if (td_error_.bound()) td_error_.set(delta);
    }
    // previous_ becomes f: only the entries of the two supports can differ (the rest are
    // zeros in both), so they are the only ones written; -0.0 entries become +0.0, which no
    // kernel can tell apart (they skip zeros).
    for (const int i : support) previous_[i] = 0.0;
    for (const int i : support_next) previous_[i] = f[i];
    kept_ ^= 1;  // f(s') is next cycle's f(s): the two supports change roles, nothing moves
    primed_ = true;
    last_cycle_ = context().cycle;
  }

 private:
  Input<Vector> features_;
  Input<FeatureSupport> support_in_;
  Input<double> reward_;
  Input<std::int64_t> action_;
  Input<Vector> q_in_;
  Input<grid::GridState> world_;
  Output<Matrix> weights_;
  Output<double> td_error_;
  ParamSource alpha_;  // a constant, or a memory (an emotion's learning rate)
  double gamma_;
  learning::Terminal terminal_;
  Vector previous_;
  // The non-zero entries of previous_ (supports_[kept_]) and of this cycle's f(s') (the
  // other). Their roles flip each cycle; swapping the two vectors instead stored their
  // pointers back every cycle, a measurable share of the learner's time.
  learning::Support supports_[2];
  int kept_ = 0;
  learning::Support& kept() { return supports_[kept_]; }
  learning::Support& next() { return supports_[kept_ ^ 1]; }
  bool primed_ = false;
  std::uint64_t last_cycle_ = ~std::uint64_t{0};  // cycle of the last run (none: never)
};
void add_linear_q_learner(Registry& registry) { registry.add_codelet<LinearQLearner>(); }

}  // namespace mindgraph::codelets
