// sensing.arena_rays: the robot's proximity rays as a vector, ray i's proximity
// 1 - d_i / range (0: nothing within range, 1: touching), rays from the right edge of the
// field of view to the left. Sized once (the world's rays.count).
#include "mindgraph/arena/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::arena {

class RaysSensor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&RaysSensor::steps_, "world", "the world's step counter (motor.world's)"),
        output(&RaysSensor::rays_, "rays", "one proximity per ray, in [0, 1]"));
  }
  static Manifest manifest() {
    return Manifest("sensing.arena_rays",
                    "The arena robot's proximity rays: 1 - distance / range per ray (0 clear)",
                    "sensing")
        .needs<ArenaWorld>("arena world")
        .not_thread_safe("it reads the arena world, which no memory lock guards")
        .ports(ports());
  }
  explicit RaysSensor(const CodeletConfig& c) : world_(&c.service<ArenaWorld>()) {
    bind_ports(*this, c);
    rays_.ref() = Vector::Zero(static_cast<Eigen::Index>(world_->config().rays.count));
    rays_.commit();
  }
  void proc() override {
    const double range = world_->config().rays.range;
    Vector& out = rays_.ref();
    const auto d = world_->ray_distances();
    for (Eigen::Index i = 0; i < out.size(); ++i)
      out[i] = 1.0 - d[static_cast<std::size_t>(i)] / range;
    rays_.commit();
  }

 private:
  const ArenaWorld* world_;
  Input<std::int64_t> steps_;
  Output<Vector> rays_;
};
void add_rays_sensor(Registry& registry) { registry.add_codelet<RaysSensor>(); }

}  // namespace mindgraph::arena
