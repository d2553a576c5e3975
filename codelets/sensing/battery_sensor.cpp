// sensing.battery: the battery sensor S_b, the level of one need of the grid world.
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::codelets {

class BatterySensor final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("sensing.battery", "Battery sensor S_b: the level of a need (energy)",
                    "sensing")
        .input<grid::GridState>("world", "the grid world's state")
        .output<double>("level", "the need's level (energy in [0, 50])")
        .param_int("need", 0, "index of the need to read (0: energy)", 0, grid::kMaxNeeds - 1);
  }
  explicit BatterySensor(const CodeletConfig& c)
      : world_(c.input<grid::GridState>("world")),
        level_(c.output<double>("level")),
        need_(c.param<int>("need")) {}
  void proc() override { level_.set(world_->level[need_]); }

 private:
  Input<grid::GridState> world_;
  Output<double> level_;
  int need_;
};
MINDGRAPH_REGISTER_CODELET(BatterySensor);

}  // namespace mindgraph::codelets
