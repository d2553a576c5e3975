// sensing.station_detector: the distance from the agent to each station's centre, with the
// "at the station counts as 0" rule of docs/model.md section 4 (Euclidean or Manhattan).
#include <stdexcept>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/perception.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class StationDetector final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&StationDetector::position_, "position", "the agent's cell"),
                     output(&StationDetector::distances_, "distances",
                            "distance to each station, in station order"));
  }
  static Manifest manifest() {
    return Manifest("sensing.station_detector",
                    "Distances from the agent's cell to every station (world's measure)", "sensing")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports());
  }
  explicit StationDetector(const CodeletConfig& c)
      : world_(&c.service<grid::GridWorldConfig>()), table_(*world_) {
    bind_ports(*this, c);
    if (world_->stations.size() > static_cast<std::size_t>(kMaxStations))
      throw std::invalid_argument("the world has " + std::to_string(world_->stations.size()) +
                                  " stations; this codelet handles at most " +
                                  std::to_string(kMaxStations));
  }
  void proc() override {
    StationDistances& out = distances_.ref();
    const GridPosition& p = *position_;
    out.count = table_.stations();
    table_.at(p.x, p.y, out.distance.data());
    distances_.commit();
  }

 private:
  const grid::GridWorldConfig* world_;
  Input<GridPosition> position_;
  Output<StationDistances> distances_;
  grid::DistanceTable table_;  // the distances of every cell, computed once
};
void add_station_detector(Registry& registry) { registry.add_codelet<StationDetector>(); }

}  // namespace mindgraph::codelets
