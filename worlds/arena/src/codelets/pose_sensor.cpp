// sensing.arena_pose: where the robot is, as a vector [x, y, heading] (metres, radians), for
// recording (`--record pose`: test_record.csv's columns pose[0..2], the trajectories of
// docs/arena.md's figures). Not a percept the model learns from: the robot senses no position.
#include "mindgraph/arena/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::arena {

class PoseSensor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&PoseSensor::steps_, "world", "the world's step counter (motor.world's)"),
        output(&PoseSensor::pose_, "pose",
               "[x, y, heading]: metres from the lower-left corner, "
               "radians from +x"));
  }
  static Manifest manifest() {
    return Manifest("sensing.arena_pose",
                    "The arena robot's pose [x, y, heading], for recording trajectories", "sensing")
        .needs<ArenaWorld>("arena world")
        .not_thread_safe("it reads the arena world, which no memory lock guards")
        .ports(ports());
  }
  explicit PoseSensor(const CodeletConfig& c) : world_(&c.service<ArenaWorld>()) {
    bind_ports(*this, c);
    pose_.ref() = Vector::Zero(3);
    pose_.commit();
  }
  void proc() override {
    Vector& p = pose_.ref();
    p[0] = world_->position().x;
    p[1] = world_->position().y;
    p[2] = world_->heading();
    pose_.commit();
  }

 private:
  const ArenaWorld* world_;
  Input<std::int64_t> steps_;
  Output<Vector> pose_;
};
void add_pose_sensor(Registry& registry) { registry.add_codelet<PoseSensor>(); }

}  // namespace mindgraph::arena
