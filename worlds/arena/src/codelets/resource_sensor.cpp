// sensing.arena_resources: what the robot's resource sensor reports of some kinds, as a
// vector: per kind (in `kinds` order) seen (0/1), bearing (0.5 ahead, 1 at the left edge of
// the field of view, 0 at the right; 0.5 when unseen) and closeness 1 - d / range (0 when
// unseen: "none"); then, with `levels`, the level / max of each need these kinds feed, in
// the world's order. One such vector per kind is what a joint tiling per need learns over.
#include <fmt/format.h>

#include <algorithm>

#include "mindgraph/arena/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::arena {

class ResourcesSensor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&ResourcesSensor::steps_, "world", "the world's step counter (motor.world's)"),
        output(&ResourcesSensor::out_, "percept",
               "3 entries per kind (seen, bearing, closeness), then the fed needs' levels"));
  }
  static Manifest manifest() {
    return Manifest("sensing.arena_resources",
                    "The nearest patch of each kind (seen, bearing, closeness) and the levels "
                    "of the needs they feed, each in [0, 1]",
                    "sensing")
        .needs<ArenaWorld>("arena world")
        .not_thread_safe("it reads the arena world, which no memory lock guards")
        .ports(ports())
        .param_strings("kinds", std::vector<std::string>{},
                       "the kinds to report, in this order; [] = every kind of the world")
        .param_bool("levels", true, "append the levels (/ max) of the needs these kinds feed");
  }
  explicit ResourcesSensor(const CodeletConfig& c) : world_(&c.service<ArenaWorld>()) {
    bind_ports(*this, c);
    const ArenaConfig& a = world_->config();
    auto kinds = c.param<std::vector<std::string>>("kinds");
    if (kinds.empty()) kinds = a.kinds;
    std::string known;
    for (const auto& k : a.kinds) known += (known.empty() ? "" : ", ") + k;
    for (const auto& k : kinds) {
      const auto it = std::find(a.kinds.begin(), a.kinds.end(), k);
      if (it == a.kinds.end())
        c.reject_param("kinds", fmt::format("the arena has no resource of kind '{}'", k),
                       "kinds among the world's: " + known);
      kinds_.push_back(static_cast<int>(it - a.kinds.begin()));
    }
    if (c.param<bool>("levels"))
      for (std::size_t n = 0; n < a.needs.size(); ++n)
        if (std::find(kinds_.begin(), kinds_.end(), a.needs[n].kind_index) != kinds_.end())
          needs_.push_back(static_cast<int>(n));
    half_fov_ = 0.5 * a.sensor.fov * 3.14159265358979323846 / 180.0;
    range_ = a.sensor.range;
    out_.ref() = Vector::Zero(static_cast<Eigen::Index>(3 * kinds_.size() + needs_.size()));
    out_.commit();
  }
  void proc() override {
    Vector& out = out_.ref();
    const auto percepts = world_->kind_percepts();
    Eigen::Index j = 0;
    for (const int k : kinds_) {
      const KindPercept& p = percepts[static_cast<std::size_t>(k)];
      out[j++] = p.seen ? 1.0 : 0.0;
      out[j++] = p.seen ? std::clamp(0.5 + 0.5 * p.bearing / half_fov_, 0.0, 1.0) : 0.5;
      out[j++] = p.seen ? 1.0 - p.distance / range_ : 0.0;
    }
    const auto levels = world_->need_levels();
    const auto& needs = world_->config().needs;
    for (const int n : needs_)
      out[j++] = levels[static_cast<std::size_t>(n)] / needs[static_cast<std::size_t>(n)].max;
    out_.commit();
  }

 private:
  const ArenaWorld* world_;
  Input<std::int64_t> steps_;
  Output<Vector> out_;
  std::vector<int> kinds_, needs_;
  double half_fov_ = 0, range_ = 1;
};
void add_resource_sensor(Registry& registry) { registry.add_codelet<ResourcesSensor>(); }

}  // namespace mindgraph::arena
