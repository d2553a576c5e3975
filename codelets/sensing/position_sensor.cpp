// sensing.position: the localisation sensor, the agent's cell (x, y).
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class PositionSensor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&PositionSensor::world_, "world", "the grid world's state"),
                     output(&PositionSensor::position_, "position", "the agent's cell"));
  }
  static Manifest manifest() {
    return Manifest("sensing.position", "Localisation sensor: the agent's cell (x, y)", "sensing")
        .ports(ports());
  }
  explicit PositionSensor(const CodeletConfig& c) { bind_ports(*this, c); }
  void proc() override { position_.set(GridPosition{world_->x, world_->y}); }

 private:
  Input<grid::GridState> world_;
  Output<GridPosition> position_;
};
void add_position_sensor(Registry& registry) { registry.add_codelet<PositionSensor>(); }

}  // namespace mindgraph::codelets
