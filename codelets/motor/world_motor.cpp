// motor.world: executes the chosen action in any world that implements the World interface
// (mindgraph/world.hpp), which then advances one step; its output is the world's step
// counter, which the world's sensors read (so that they run after the world changed).
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::codelets {

class WorldMotor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&WorldMotor::action_, "action", "the action, 0 .. the world's action count - 1"),
        output(&WorldMotor::steps_, "world",
               "the world's steps since its reset (declare it external: true; the protocol "
               "sets it at each reset)"));
  }
  static Manifest manifest() {
    return Manifest("motor.world", "Executes the action: one step of the world (any world)",
                    "motor")
        .needs<World>("world (the World interface)")
        .not_thread_safe("it reaches the World object, which no memory lock guards")
        .ports(ports());
  }
  explicit WorldMotor(const CodeletConfig& c) : world_(&c.service<World>()) {
    bind_ports(*this, c);
    // A learner choosing among more actions than the world executes is a load-time error.
    const std::int64_t n = world_->action_count();
    c.declare_value_count(action_, n, CodeletConfig::ValueRole::Executes,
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
void add_world_motor(Registry& registry) { registry.add_codelet<WorldMotor>(); }

}  // namespace mindgraph::codelets
