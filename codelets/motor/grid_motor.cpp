// motor.grid: executes the chosen action in the grid world, which then advances one step in
// docs/model.md's order (move, decay, recharge, cap, death). The world's state is this codelet's
// output memory, updated in place. Slips (if the world has them) draw from the run's stream.
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::codelets {

class GridMotor final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("motor.grid", "Moves the agent: one step of the grid world", "motor")
        .needs<grid::GridWorldConfig>("grid world")
        .input<std::int64_t>("action", "0 Stop, 1 Up, 2 Down, 3 Left, 4 Right")
        .output<grid::GridState>("world", "the grid world's state (updated in place)");
  }
  explicit GridMotor(const CodeletConfig& c)
      : world_cfg_(&c.service<grid::GridWorldConfig>()),
        action_(c.input<std::int64_t>("action")),
        world_(c.output<grid::GridState>("world")) {
    // apply_action() takes 0 .. kActionCount-1 only: a learner with more actions is a
    // load-time error (CodeletConfig::declare_value_count), not a failure mid-run.
    c.declare_value_count("action", grid::kActionCount, CodeletConfig::ValueRole::Executes,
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
MINDGRAPH_REGISTER_CODELET(GridMotor);

}  // namespace mindgraph::codelets
