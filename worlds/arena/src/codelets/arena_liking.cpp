// liking.arena_pleasure: M2's liking off the grid, the hedonic value of the resource patch
// the robot is on (its `pleasure`), 0 elsewhere: as liking.station_pleasure on the grid,
// unrelated to need satisfaction (a depleted patch is still liked) unless `when: consuming`,
// which counts it only in the steps the robot consumed from it (Lewis and Canamero's
// "consummatory" pleasure).
#include "mindgraph/arena/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::arena {

class ArenaLiking final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&ArenaLiking::steps_, "world", "the world's step counter (motor.world's)"),
        output(&ArenaLiking::liking_, "liking", "the hedonic value L"));
  }
  static Manifest manifest() {
    return Manifest("liking.arena_pleasure",
                    "Liking L: scale * the pleasure of the arena patch the robot is on (or "
                    "consumed from), 0 elsewhere",
                    "liking")
        .needs<ArenaWorld>("arena world")
        .not_thread_safe("it reads the arena world, which no memory lock guards")
        .ports(ports())
        .param_double("scale", 1.0, "multiplies every pleasure value", 0.0)
        .param_choice("when", "on", {"on", "consuming"},
                      "on: whenever the robot is on the patch; consuming: only in steps it "
                      "consumed from it");
  }
  explicit ArenaLiking(const CodeletConfig& c)
      : world_(&c.service<ArenaWorld>()),
        scale_(c.param<double>("scale")),
        consuming_(c.param<std::string>("when") == "consuming") {
    bind_ports(*this, c);
  }
  void proc() override {
    const int patch = consuming_ ? world_->consumed_patch() : world_->place();
    const double l =
        patch >= 0 ? scale_ * world_->config().patches[static_cast<std::size_t>(patch)].pleasure
                   : 0.0;
    liking_.set(l);
  }

 private:
  const ArenaWorld* world_;
  Input<std::int64_t> steps_;
  Output<double> liking_;
  double scale_;
  bool consuming_;
};
void add_arena_liking(Registry& registry) { registry.add_codelet<ArenaLiking>(); }

}  // namespace mindgraph::arena
