// sensing.need: the level of one of the world's needs, by name (any world that implements
// the World interface), after each step and each reset.
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::codelets {

class NeedSensor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&NeedSensor::steps_, "world", "the world's step counter (motor.world's output)"),
        output(&NeedSensor::level_, "level", "the need's level"));
  }
  static Manifest manifest() {
    return Manifest("sensing.need", "The level of a named need of the world (any world)", "sensing")
        .needs<World>("world (the World interface)")
        .not_thread_safe("it reaches the World object, which no memory lock guards")
        .ports(ports())
        .param_string("need", std::string("energy"), "the need's name among the world's");
  }
  explicit NeedSensor(const CodeletConfig& c) : world_(&c.service<World>()) {
    bind_ports(*this, c);
    const std::string name = c.param<std::string>("need");
    const auto& needs = world_->needs();
    std::string known;
    for (std::size_t i = 0; i < needs.size(); ++i) {
      if (needs[i].name == name) index_ = i;
      known += (i > 0 ? ", " : "") + needs[i].name;
    }
    if (index_ == needs.size())
      c.reject_param(
          "need", "the world has no need '" + name + "'",
          needs.empty() ? std::string("a world with needs") : "one of the world's needs: " + known);
  }
  void proc() override { level_.set(world_->need_levels()[index_]); }

 private:
  World* world_;
  Input<std::int64_t> steps_;
  Output<double> level_;
  std::size_t index_ = ~std::size_t{0};
};
void add_need_sensor(Registry& registry) { registry.add_codelet<NeedSensor>(); }

}  // namespace mindgraph::codelets
