// perception.stations: the station percepts P_A..P_D (docs/model.md section 4): the station the
// agent is in, which stations it sees (distance <= field of view), the nearest one (first
// strictly smaller distance), its distance (MinDist) and the direction bits toward it.
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/perception.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class StationPercepts final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&StationPercepts::position_, "position", "the agent's cell"),
                     input(&StationPercepts::distances_, "distances", "distance to each station"),
                     output(&StationPercepts::percept_, "percept", "the station percepts"));
  }
  static Manifest manifest() {
    return Manifest("perception.stations",
                    "Station percepts: inside which station, which are visible, the nearest "
                    "one, its distance and direction",
                    "perception")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports());
  }
  explicit StationPercepts(const CodeletConfig& c)
      : world_(&c.service<grid::GridWorldConfig>()), stations_(*world_) {
    bind_ports(*this, c);
  }

  void proc() override {
    const auto every_station = [](int) { return true; };
    fill_station_percept(*world_, stations_, *position_, *distances_, every_station,
                         percept_.ref());
    percept_.commit();
  }

 private:
  const grid::GridWorldConfig* world_;
  grid::StationMap stations_;  // the station of every cell, computed once
  Input<GridPosition> position_;
  Input<StationDistances> distances_;
  Output<StationPercept> percept_;
};
void add_station_percepts(Registry& registry) { registry.add_codelet<StationPercepts>(); }

}  // namespace mindgraph::codelets
