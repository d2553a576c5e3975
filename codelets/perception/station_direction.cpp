// perception.station_direction: the station percept as numbers a behaviour network's
// propositions can compare: `direction`, the grid action that moves toward the nearest
// station (1 Up, 2 Down, 3 Left, 4 Right; the vertical one first when both are needed;
// 0 inside a station), `inside` (1 inside a station, else 0) and `distance` (MinDist).
#include <cstdint>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class StationDirection final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&StationDirection::percept_, "percept", "the station percepts (perception.stations)"),
        output(&StationDirection::direction_, "direction",
               "the action toward the nearest station: 1 Up, 2 Down, 3 Left, 4 Right (vertical "
               "first), 0 inside a station or when there is none"),
        output(&StationDirection::inside_, "inside", "1 inside a station, else 0", optional),
        output(&StationDirection::distance_, "distance", "the nearest station's distance",
               optional));
  }
  static Manifest manifest() {
    return Manifest("perception.station_direction",
                    "The direction (as a grid action) toward the nearest station, whether the "
                    "agent is inside one, and its distance",
                    "perception")
        .ports(ports());
  }
  explicit StationDirection(const CodeletConfig& c) { bind_ports(*this, c); }
  void proc() override {
    const StationPercept& p = *percept_;
    std::int64_t d = 0;
    if (p.inside < 0) d = p.up ? 1 : p.down ? 2 : p.left ? 3 : p.right ? 4 : 0;
    direction_.set(d);
    if (inside_.bound()) inside_.set(std::int64_t{p.inside >= 0 ? 1 : 0});
    if (distance_.bound()) distance_.set(p.min_dist);
  }

 private:
  Input<StationPercept> percept_;
  Output<std::int64_t> direction_;
  Output<std::int64_t> inside_;
  Output<double> distance_;
};
void add_station_direction(Registry& registry) { registry.add_codelet<StationDirection>(); }

}  // namespace mindgraph::codelets
