// drive.homeostatic: Hull's drive, D = level - homeostasis (docs/model.md section 5: D1 =
// S_b - 30). Negative below the homeostatic level, positive above.
#include "mindgraph/grid/motivation.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::codelets {

class HomeostaticDrive final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("drive.homeostatic",
                    "Drive D = level - homeostasis (the survival drive D1 = S_b - 30)", "drive")
        .input<double>("level", "the need's level (battery sensor)")
        .output<double>("drive", "the drive D")
        .param_double("homeostasis", 30.0, "the homeostatic level of the need");
  }
  explicit HomeostaticDrive(const CodeletConfig& c)
      : level_(c.input<double>("level")),
        drive_(c.output<double>("drive")),
        homeostasis_(c.param<double>("homeostasis")) {}
  void proc() override { drive_.set(grid::drive(*level_, homeostasis_)); }

 private:
  Input<double> level_;
  Output<double> drive_;
  double homeostasis_;
};
MINDGRAPH_REGISTER_CODELET(HomeostaticDrive);

}  // namespace mindgraph::codelets
