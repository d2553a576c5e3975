// sensing.station_detector: the distance from the agent to each station's centre, with the
// spec's "at the station counts as 0" rule (Euclidean or Manhattan, as the world says).
#include <stdexcept>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/perception.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::codelets {

class StationDetector final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("sensing.station_detector",
                    "Distances from the agent's cell to every station (world's measure)",
                    "sensing")
        .input<GridPosition>("position", "the agent's cell")
        .output<StationDistances>("distances", "distance to each station, in station order");
  }
  explicit StationDetector(const CodeletConfig& c)
      : world_(&c.service<grid::GridWorldConfig>()),
        position_(c.input<GridPosition>("position")),
        distances_(c.output<StationDistances>("distances")) {
    if (world_->stations.size() > static_cast<std::size_t>(kMaxStations))
      throw std::invalid_argument("the world has " + std::to_string(world_->stations.size()) +
                                  " stations; this codelet handles at most " +
                                  std::to_string(kMaxStations));
  }
  void proc() override {
    StationDistances& out = distances_.ref();
    const GridPosition& p = *position_;
    out.count = static_cast<int>(world_->stations.size());
    for (int j = 0; j < out.count; ++j)
      out.distance[j] = grid::distance_to(*world_, world_->stations[j], p.x, p.y);
    distances_.commit();
  }

 private:
  const grid::GridWorldConfig* world_;
  Input<GridPosition> position_;
  Output<StationDistances> distances_;
};
MINDGRAPH_REGISTER_CODELET(StationDetector);

}  // namespace mindgraph::codelets
