// drive.homeostatic: Hull's drive, D = level - homeostasis (docs/model.md section 5: D1 =
// S_b - 30). Negative below the homeostatic level, positive above. The homeostatic level is
// the world's need's (world.energy.homeostasis, world.needs[i].homeostasis): one source, so
// an override of the world moves the drive, and the test phase's "at homeostasis" start
// (the run protocol reads the same need), together.
#include <fmt/format.h>

#include <stdexcept>

#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class HomeostaticDrive final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&HomeostaticDrive::level_, "level", "the need's level (battery sensor)"),
                     output(&HomeostaticDrive::drive_, "drive", "the drive D"));
  }
  static Manifest manifest() {
    return Manifest("drive.homeostatic",
                    "Drive D = level - homeostasis (the survival drive D1 = S_b - 30), the "
                    "homeostasis of the world's need",
                    "drive")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports())
        .param_string("need", std::string(),
                      "the need's name in world.needs; empty: the first need (docs/model.md's "
                      "energy)")
        .param_double_optional("homeostasis",
                               "a check, not a setting: the homeostatic level is the need's "
                               "(world.energy.homeostasis); a value given here must equal it, "
                               "else the architecture does not load");
  }
  explicit HomeostaticDrive(const CodeletConfig& c) {
    bind_ports(*this, c);
    const auto& world = c.service<grid::GridWorldConfig>();
    const std::string need_name = c.param<std::string>("need");
    int need = 0;
    try {
      need = motivation::need_index(world, need_name);
    } catch (const std::invalid_argument& e) {
      c.reject_param("need", e.what(), "the name of one of the world's needs");
    }
    const grid::Need& n = world.needs[static_cast<std::size_t>(need)];
    core_ = motivation::DriveCore(n.homeostasis);  // the paper's: priority 1, no urgency
    if (c.has("homeostasis") && c.param<double>("homeostasis") != core_.homeostasis())
      c.reject_param("homeostasis",
                     fmt::format("{} disagrees with the homeostasis of the world's need '{}', {}",
                                 c.param<double>("homeostasis"), n.name, core_.homeostasis()),
                     "no homeostasis here (the drive takes the need's; set it in the world, "
                     "e.g. world.energy.homeostasis), or the need's value");
  }
  void proc() override { drive_.set(core_.value(*level_)); }

 private:
  Input<double> level_;
  Output<double> drive_;
  motivation::DriveCore core_;  // the shared drive maths (motivation.hpp), the paper's drive
};
void add_homeostatic_drive(Registry& registry) { registry.add_codelet<HomeostaticDrive>(); }

}  // namespace mindgraph::codelets
