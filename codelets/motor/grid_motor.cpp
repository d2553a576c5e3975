// motor.grid: executes the chosen action in the grid world, which then advances one step in
// docs/model.md's order (move, decay, recharge, cap, death). The world's state is this codelet's
// output memory, updated in place. Slips (if the world has them) draw from the run's stream.
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class GridMotor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&GridMotor::action_, "action", "0 Stop, 1 Up, 2 Down, 3 Left, 4 Right"),
        output(&GridMotor::world_, "world", "the grid world's state (updated in place)"));
  }
  static Manifest manifest() {
    return Manifest("motor.grid", "Moves the agent: one step of the grid world", "motor")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports());
  }
  explicit GridMotor(const CodeletConfig& c) : world_cfg_(&c.service<grid::GridWorldConfig>()) {
    bind_ports(*this, c);
    // apply_action() takes 0 .. kActionCount-1 only: a learner with more actions is a
    // load-time error (CodeletConfig::declare_value_count), not a failure mid-run.
    c.declare_value_count(action_, grid::kActionCount, CodeletConfig::ValueRole::Executes,
                          "executes 5 actions (0 Stop, 1 Up, 2 Down, 3 Left, 4 Right)");
  }
  void proc() override {
    grid::apply_action(*world_cfg_, world_.ref(), static_cast<int>(*action_),
                       world_cfg_->slip_probability > 0 ? &rng() : nullptr);
    world_.commit();
  }

 private:
  const grid::GridWorldConfig* world_cfg_;
  Input<std::int64_t> action_;
  Output<grid::GridState> world_;
};
void add_grid_motor(Registry& registry) { registry.add_codelet<GridMotor>(); }

}  // namespace mindgraph::codelets
