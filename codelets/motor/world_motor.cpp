// motor.world: executes the chosen action in any world that implements the World interface
// (mindgraph/world.hpp), which then advances one step; its output is the world's step
// counter, which the world's sensors read (so that they run after the world changed).
#include "mindgraph/mind.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::codelets {

class WorldMotor final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("motor.world", "Executes the action: one step of the world (any world)",
                    "motor")
        .needs<World>("world (the World interface)")
        .input<std::int64_t>("action", "the action, 0 .. the world's action count - 1")
        .output<std::int64_t>("world", "the world's steps since its reset (declare it "
                                       "external: true; the protocol sets it at each reset)");
  }
  explicit WorldMotor(const CodeletConfig& c)
      : world_(&c.service<World>()),
        action_(c.input<std::int64_t>("action")),
        steps_(c.output<std::int64_t>("world")) {
    // A learner choosing among more actions than the world executes is a load-time error.
    const std::int64_t n = world_->action_count();
    c.declare_value_count("action", n, CodeletConfig::ValueRole::Executes,
                          "executes " + std::to_string(n) + " actions (the world's)");
  }
  void proc() override {
    world_->step(*action_);  // throws std::out_of_range naming an action outside the range
    steps_.set(world_->steps());
  }

 private:
  World* world_;
  Input<std::int64_t> action_;
  Output<std::int64_t> steps_;
};
MINDGRAPH_REGISTER_CODELET(WorldMotor);

}  // namespace mindgraph::codelets
