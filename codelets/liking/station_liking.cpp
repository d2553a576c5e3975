// liking.station_pleasure: M2's liking, the fixed hedonic value L_j of the station the agent
// is in (0 outside). Unrelated to need satisfaction: a closed station is still liked.
#include "mindgraph/codelets/liking/liking.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class StationLiking final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&StationLiking::percept_, "percept", "the station percepts"),
                     output(&StationLiking::liking_, "liking", "the hedonic value L_j"));
  }
  static Manifest manifest() {
    return Manifest("liking.station_pleasure",
                    "Liking L_j: the pleasure of the station the agent is in (world's "
                    "pleasure values), 0 outside",
                    "liking")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports())
        .param_double("scale", 1.0, "multiplies every pleasure value", 0.0);
  }
  explicit StationLiking(const CodeletConfig& c)
      : world_(&c.service<grid::GridWorldConfig>()), scale_(c.param<double>("scale")) {
    bind_ports(*this, c);
  }
  void proc() override { liking_.set(motivation::liking(*world_, percept_->inside, scale_)); }

 private:
  const grid::GridWorldConfig* world_;
  Input<StationPercept> percept_;
  Output<double> liking_;
  double scale_;
};
void add_station_liking(Registry& registry) { registry.add_codelet<StationLiking>(); }

}  // namespace mindgraph::codelets
