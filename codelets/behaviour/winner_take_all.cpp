// behaviour.winner_take_all: CST's BehaviorsWTA over behaviour proposals in a container.
// Each behaviour (a behaviour.proposal, a behaviour.network's `proposal`, any codelet
// writing an int action with an evaluation) owns one member of an int container; a
// proposal's activation is its member's evaluation. Each run the proposal with the highest
// activation wins (ties: the first member, in the order the writers were wired, which is
// the architecture's codelet order); proposals whose activation is below `threshold` (when
// given) do not compete. The winner's action is written to `action`, its member index to
// `winner` (-1 and `idle_action` when nothing competes). Deterministic, no allocation.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class WinnerTakeAll final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&WinnerTakeAll::proposals_, "proposals",
              "an int container: each member one behaviour's proposed action, its evaluation "
              "the behaviour's activation"),
        output(&WinnerTakeAll::action_, "action",
               "the winning proposal's action (`idle_action` when none competes)"),
        output(&WinnerTakeAll::winner_, "winner",
               "the winning proposal's member index (0-based, the writers' order), -1 when none",
               optional),
        output(&WinnerTakeAll::activation_, "activation", "the winner's activation", optional));
  }
  static Manifest manifest() {
    return Manifest("behaviour.winner_take_all",
                    "Winner-take-all over behaviour proposals in a container (CST's "
                    "BehaviorsWTA): the highest activation wins, ties to the first",
                    "action")
        .ports(ports())
        .param_double_optional("threshold",
                               "proposals with a lower activation do not compete (none given: "
                               "all compete)")
        .param_int("idle_action", 0, "the action written when no proposal competes", 0);
  }

  explicit WinnerTakeAll(const CodeletConfig& c)
      : idle_action_(c.param<std::int64_t>("idle_action")) {
    bind_ports(*this, c);
    if (!proposals_.memory().is_container())
      throw std::invalid_argument(
          "port 'proposals': memory '" + proposals_.memory().name() +
          "' is not a container; declare it `{type: int, container: POLICY}` and let each "
          "behaviour write its proposal to it");
    container_ = static_cast<const MemoryContainer*>(&proposals_.memory());
    if (c.has("threshold")) {
      has_threshold_ = true;
      threshold_ = c.param<double>("threshold");
    }
  }

  void proc() override {
    int best = -1;
    double best_a = 0.0;
    const std::size_t n = container_->size();
    for (std::size_t i = 0; i < n; ++i) {
      const Memory& m = container_->member(i);
      const double a = m.evaluation();
      if (has_threshold_ && a < threshold_) continue;
      if (best < 0 || a > best_a) {
        best = static_cast<int>(i);
        best_a = a;
      }
    }
    if (best >= 0) {
      action_.set(container_->member(static_cast<std::size_t>(best)).get<std::int64_t>());
      if (activation_.bound()) activation_.set(best_a);
    } else {
      action_.set(idle_action_);
    }
    if (winner_.bound()) winner_.set(static_cast<std::int64_t>(best));
  }

 private:
  Input<std::int64_t> proposals_;
  Output<std::int64_t> action_;
  Output<std::int64_t> winner_;
  Output<double> activation_;
  const MemoryContainer* container_ = nullptr;
  std::int64_t idle_action_;
  bool has_threshold_ = false;
  double threshold_ = 0.0;
};
void add_winner_take_all(Registry& registry) { registry.add_codelet<WinnerTakeAll>(); }

}  // namespace mindgraph::codelets
