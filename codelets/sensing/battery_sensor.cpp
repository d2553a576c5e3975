// sensing.battery: the battery sensor S_b, the level of one need of the grid world.
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class BatterySensor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&BatterySensor::world_, "world", "the grid world's state"),
        output(&BatterySensor::level_, "level", "the need's level (energy in [0, 50])"));
  }
  static Manifest manifest() {
    return Manifest("sensing.battery", "Battery sensor S_b: the level of a need (energy)",
                    "sensing")
        .ports(ports())
        .param_int("need", 0, "index of the need to read (0: energy)", 0, grid::kMaxNeeds - 1);
  }
  explicit BatterySensor(const CodeletConfig& c) : need_(c.param<int>("need")) {
    bind_ports(*this, c);
  }
  void proc() override { level_.set(world_->level[need_]); }

 private:
  Input<grid::GridState> world_;
  Output<double> level_;
  int need_;
};
void add_battery_sensor(Registry& registry) { registry.add_codelet<BatterySensor>(); }

}  // namespace mindgraph::codelets
