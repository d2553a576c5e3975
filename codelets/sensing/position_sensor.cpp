// sensing.position: the localisation sensor, the agent's cell (x, y).
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::codelets {

class PositionSensor final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("sensing.position", "Localisation sensor: the agent's cell (x, y)", "sensing")
        .input<grid::GridState>("world", "the grid world's state")
        .output<GridPosition>("position", "the agent's cell");
  }
  explicit PositionSensor(const CodeletConfig& c)
      : world_(c.input<grid::GridState>("world")), position_(c.output<GridPosition>("position")) {}
  void proc() override { position_.set(GridPosition{world_->x, world_->y}); }

 private:
  Input<grid::GridState> world_;
  Output<GridPosition> position_;
};
MINDGRAPH_REGISTER_CODELET(PositionSensor);

}  // namespace mindgraph::codelets
