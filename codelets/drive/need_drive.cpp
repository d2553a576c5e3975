// drive.need: Hull's drive D = level - homeostasis for a named need of the grid world, the
// homeostatic level taken from the world's `needs:` entry (so that `--set
// world.needs[1].homeostasis=...` moves the drive too), with the deficit as a second
// output. Reads the need's level from a sensor (sensing.battery with `need: N`).
#include <stdexcept>
#include <string>

#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class NeedDrive final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&NeedDrive::level_, "level", "the need's level (sensing.battery with need: N)"),
        output(&NeedDrive::drive_, "drive", "the drive D"),
        output(&NeedDrive::deficit_, "deficit", "max(0, -D): how far the need is below homeostasis",
               optional));
  }
  static Manifest manifest() {
    return Manifest("drive.need",
                    "Drive D = level - homeostasis, the homeostasis of a named need of the "
                    "world",
                    "drive")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports())
        .param_string("need", std::string("energy"), "the need's name in world.needs");
  }
  explicit NeedDrive(const CodeletConfig& c) {
    bind_ports(*this, c);
    const auto& world = c.service<grid::GridWorldConfig>();
    try {
      const int need = motivation::need_index(world, c.param<std::string>("need"));
      core_ = motivation::DriveCore(world.needs[static_cast<std::size_t>(need)].homeostasis);
    } catch (const std::invalid_argument& e) {
      c.reject_param("need", e.what(), "the name of one of the world's needs");
    }
  }
  void proc() override {
    const double d = core_.value(*level_);
    drive_.set(d);
    if (deficit_.bound()) deficit_.set(d < 0.0 ? -d : 0.0);
  }

 private:
  Input<double> level_;
  Output<double> drive_;
  Output<double> deficit_;
  motivation::DriveCore core_{30.0};  // the shared drive maths (motivation.hpp), the paper's
};
void add_need_drive(Registry& registry) { registry.add_codelet<NeedDrive>(); }

}  // namespace mindgraph::codelets
