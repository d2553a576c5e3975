// drive.need: Hull's drive D = level - homeostasis for a named need of the grid world, the
// homeostatic level taken from the world's `needs:` entry (so that `--set
// world.needs[1].homeostasis=...` moves the drive too; drive.homeostatic takes it as a
// parameter instead). Reads the need's level from a sensor (sensing.battery with `need: N`).
#include <stdexcept>
#include <string>

#include "mindgraph/grid/motivation.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::codelets {

class NeedDrive final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("drive.need",
                    "Drive D = level - homeostasis, the homeostasis of a named need of the "
                    "world",
                    "drive")
        .input<double>("level", "the need's level (sensing.battery with need: N)")
        .output<double>("drive", "the drive D")
        .output<double>("deficit", "max(0, -D): how far the need is below homeostasis", false)
        .param_string("need", std::string("energy"), "the need's name in world.needs");
  }
  explicit NeedDrive(const CodeletConfig& c)
      : level_(c.input<double>("level")),
        drive_(c.output<double>("drive")),
        deficit_(c.output<double>("deficit")) {
    const auto& world = c.service<grid::GridWorldConfig>();
    const std::string need = c.param<std::string>("need");
    std::string names;
    for (const auto& n : world.needs) {
      if (n.name == need) {
        homeostasis_ = n.homeostasis;
        return;
      }
      names += (names.empty() ? "" : ", ") + n.name;
    }
    throw std::invalid_argument("params.need is '" + need + "', but the world's needs are " +
                                names);
  }
  void proc() override {
    const double d = grid::drive(*level_, homeostasis_);
    drive_.set(d);
    if (deficit_.bound()) deficit_.set(d < 0.0 ? -d : 0.0);
  }

 private:
  Input<double> level_;
  Output<double> drive_;
  Output<double> deficit_;
  double homeostasis_ = 30.0;
};
MINDGRAPH_REGISTER_CODELET(NeedDrive);

}  // namespace mindgraph::codelets
