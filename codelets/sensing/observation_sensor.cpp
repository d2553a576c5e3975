// sensing.observation: the world's observation vector (any world that implements the World
// interface), copied into a vector memory after each step and each reset. Sized once.
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::codelets {

class ObservationSensor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&ObservationSensor::steps_, "world",
                           "the world's step counter (motor.world's output)"),
                     output(&ObservationSensor::observation_, "observation",
                            "the observation, observation_size() entries"));
  }
  static Manifest manifest() {
    return Manifest("sensing.observation",
                    "The world's observation vector (any world with the World interface)",
                    "sensing")
        .needs<World>("world (the World interface)")
        .not_thread_safe("it reaches the World object, which no memory lock guards")
        .ports(ports());
  }
  explicit ObservationSensor(const CodeletConfig& c) : world_(&c.service<World>()) {
    bind_ports(*this, c);
    // Sized now, so that later codelets (features) see the observation's size at build.
    observation_.ref() = Vector::Zero(static_cast<Eigen::Index>(world_->observation_size()));
    observation_.commit();
  }
  void proc() override {
    const Vector& o = world_->observation();
    Vector& out = observation_.ref();
    if (o.size() != out.size())
      throw std::logic_error("the world's observation has " + std::to_string(o.size()) +
                             " entries, its observation_size() " + std::to_string(out.size()));
    out = o;  // same size: no allocation
    observation_.commit();
  }

 private:
  World* world_;
  Input<std::int64_t> steps_;
  Output<Vector> observation_;
};
void add_observation_sensor(Registry& registry) { registry.add_codelet<ObservationSensor>(); }

}  // namespace mindgraph::codelets
