// drive.world_need: Hull's drive D = level - homeostasis for a named need of any world that
// implements the World interface (its WorldNeed's homeostasis), with the deficit as a second
// output: the motivational model's drive off the grid.
#include "mindgraph/codelets/drive/drive.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/world.hpp"

namespace mindgraph::codelets {

class WorldNeedDrive final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&WorldNeedDrive::level_, "level", "the need's level (sensing.need)"),
                     output(&WorldNeedDrive::drive_, "drive", "the drive D"),
                     output(&WorldNeedDrive::deficit_, "deficit",
                            "max(0, -D): how far the need is below homeostasis", optional));
  }
  static Manifest manifest() {
    return Manifest("drive.world_need",
                    "Drive D = level - homeostasis of a named need of the world (any world)",
                    "drive")
        .needs<World>("world (the World interface)")
        .not_thread_safe("it reaches the World object, which no memory lock guards")
        .ports(ports())
        .param_string("need", std::string("energy"), "the need's name among the world's");
  }
  explicit WorldNeedDrive(const CodeletConfig& c) {
    bind_ports(*this, c);
    const std::string name = c.param<std::string>("need");
    std::string known;
    bool found = false;
    for (const WorldNeed& n : c.service<World>().needs()) {
      if (n.name == name) {
        core_ = motivation::DriveCore(n.homeostasis);
        found = true;
      }
      known += (known.empty() ? "" : ", ") + n.name;
    }
    if (!found)
      c.reject_param(
          "need", "the world has no need '" + name + "'",
          known.empty() ? std::string("a world with needs") : "one of the world's needs: " + known);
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
  motivation::DriveCore core_;  // the shared drive maths (motivation.hpp), the paper's drive
};
void add_world_need_drive(Registry& registry) { registry.add_codelet<WorldNeedDrive>(); }

}  // namespace mindgraph::codelets
