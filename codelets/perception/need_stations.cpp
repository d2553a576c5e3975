// perception.need_stations: motivated attention for agents with several needs. The same
// station percepts as perception.stations (inside, See bits), except that the nearest station,
// MinDist and the direction bits refer to the stations serving the need that presses most:
//   score_i = priority_i * max(0, -D_i)        for each need i (drive port i: drive -> need 0,
//                                              drive2 -> need 1, ...: world order)
//   attended = argmax_i score_i (ties: the lower index); while it is not strictly larger than
//              the current need's score + hysteresis, attention stays on the current need
//   nearest  = the nearest station (first strictly smaller distance) serving the attended need
// With every need at or above its homeostasis (all scores 0) attention stays where it was
// (at the start of an episode: need 0). The learner's features (learning.grid_features) then
// point the agent at the station it needs, so a linear policy "follow the direction bits,
// stop when they are all 0" serves every need.
#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/perception.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::codelets {

class NeedStations final : public Codelet {
 public:
  static constexpr int kMaxDrives = grid::kMaxNeeds;
  static constexpr auto ports() {
    return port_list(
        input(&NeedStations::position_, "position", "the agent's cell"),
        input(&NeedStations::distances_, "distances", "distance to each station"),
        input(&NeedStations::drives_, 0, "drive", "the drive of need 0 (energy)"),
        input(&NeedStations::drives_, 1, "drive2", "the drive of need 1", optional),
        input(&NeedStations::drives_, 2, "drive3", "the drive of need 2", optional),
        input(&NeedStations::drives_, 3, "drive4", "the drive of need 3", optional),
        output(&NeedStations::percept_, "percept", "the station percepts, attention applied"),
        output(&NeedStations::attended_, "attended", "the index of the attended need", optional));
  }
  static Manifest manifest() {
    return Manifest("perception.need_stations",
                    "Station percepts whose nearest station, MinDist and direction bits refer "
                    "to the stations of the need that presses most (priority x deficit, with "
                    "hysteresis): motivated attention",
                    "perception")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports())
        .param_doubles("priority", std::vector<double>{},
                       "weight of each need's deficit, drive port order; [] = all 1", 0.0)
        .param_double("hysteresis", 2.0,
                      "attention moves to another need only when its score exceeds the "
                      "current need's by more than this",
                      0.0);
  }

  explicit NeedStations(const CodeletConfig& c)
      : world_(&c.service<grid::GridWorldConfig>()),
        stations_(*world_),
        hysteresis_(c.param<double>("hysteresis")) {
    bind_ports(*this, c);
    count_ = compact_bound(drives_);  // drive, then those of drive2..drive4 that are bound
    if (count_ > static_cast<int>(world_->needs.size()))
      throw std::invalid_argument(std::to_string(count_) + " drives are bound but the world has " +
                                  std::to_string(world_->needs.size()) + " needs");
    const auto priority = c.param<std::vector<double>>("priority");
    if (!priority.empty() && priority.size() != static_cast<std::size_t>(count_))
      throw std::invalid_argument("params.priority has " + std::to_string(priority.size()) +
                                  " values for " + std::to_string(count_) +
                                  " bound drives: give one per drive, or []");
    for (int i = 0; i < count_; ++i) priority_[i] = priority.empty() ? 1.0 : priority[i];
  }

  void on_episode_begin() override { current_ = 0; }

  void proc() override {
    std::array<double, kMaxDrives> score{};
    int best = current_;
    for (int i = 0; i < count_; ++i) {
      const double d = *drives_[i];
      score[i] = priority_[i] * (d < 0.0 ? -d : 0.0);
      if (score[i] > score[best]) best = i;
    }
    if (best != current_ && score[best] > score[current_] + hysteresis_) current_ = best;

    const auto serves_attended = [&](int j) {
      return world_->stations[static_cast<std::size_t>(j)].need == current_;
    };
    fill_station_percept(*world_, stations_, *position_, *distances_, serves_attended,
                         percept_.ref());
    percept_.commit();
    if (attended_.bound()) attended_.set(current_);
  }

  // Checkpoints (docs/robustness.md): the attended need.
  void save_state(std::ostream& out) const override { state_io::put(out, current_); }
  void load_state(std::istream& in) override { state_io::get(in, current_); }

 private:
  const grid::GridWorldConfig* world_;
  grid::StationMap stations_;  // the station of every cell, computed once
  Input<GridPosition> position_;
  Input<StationDistances> distances_;
  std::array<Input<double>, kMaxDrives> drives_{};
  int count_ = 0;
  Output<StationPercept> percept_;
  Output<std::int64_t> attended_;
  double hysteresis_;
  std::array<double, kMaxDrives> priority_{};
  int current_ = 0;
};
void add_need_stations(Registry& registry) { registry.add_codelet<NeedStations>(); }

}  // namespace mindgraph::codelets
