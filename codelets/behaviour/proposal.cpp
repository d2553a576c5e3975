// behaviour.proposal: one behaviour's proposal for a behaviour.winner_take_all: writes its
// action with its activation as the evaluation (to its member of an int container). The
// activation is modulable: a memory (a drive's deficit, an attention codelet's salience)
// can feed it each cycle. The codelet's own activation is set to it as well.
#include <cstdint>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class BehaviourProposal final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(output(&BehaviourProposal::proposal_, "proposal",
                            "the proposed action, its evaluation the activation (a member of "
                            "an int container)"));
  }
  static Manifest manifest() {
    return Manifest("behaviour.proposal",
                    "A behaviour's proposal: an action with an activation, for "
                    "behaviour.winner_take_all",
                    "action")
        .ports(ports())
        .param_int("action", std::nullopt, "the proposed action", 0)
        .param_double("activation", 1.0, "the proposal's activation, read each cycle")
        .modulable();
  }
  explicit BehaviourProposal(const CodeletConfig& c)
      : action_(c.param<std::int64_t>("action")), activation_(c.param_source("activation")) {
    bind_ports(*this, c);
  }
  void proc() override { proposal_.set(action_, activation_.get()); }

 private:
  Output<std::int64_t> proposal_;
  std::int64_t action_;
  ParamSource activation_;
};
void add_proposal(Registry& registry) { registry.add_codelet<BehaviourProposal>(); }

}  // namespace mindgraph::codelets
