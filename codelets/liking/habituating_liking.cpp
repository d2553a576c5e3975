// liking.habituating: learned liking, hedonic values that change with experience (the paper's
// future work: "hedonic values that change with experience and context"). Each station j has a
// habituation factor h_j in [floor, 1], 1 at the start. On each step that ends in station j:
//   liking = L_j * h_j                         (the value before this step's habituation)
//   h_j   <- h_j - habituation * (h_j - floor) (habituation: the pleasure wears off)
// and every other station k recovers:
//   h_k   <- h_k + recovery * (1 - h_k)
// Outside every station liking is 0 and every station recovers. L_j are the world's pleasure
// values (or `values`). With habituation 0 this is liking.station_pleasure. The factors start
// at 1 in each episode (reset: episode) or once per run (reset: never: habituation carries
// over between episodes). The optional `satiety` output is 1 - h_j of the station the agent
// is in after the step (0 outside): a feature the learner can be given (learning.grid_features
// takes it as a drive input) so that its policy can depend on habituation.
#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::codelets {

class HabituatingLiking final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&HabituatingLiking::percept_, "percept", "the station percepts"),
        output(&HabituatingLiking::liking_, "liking", "the hedonic value L_j h_j (0 outside)"),
        output(&HabituatingLiking::satiety_, "satiety",
               "1 - h_j of the occupied station after the step (0 outside)", optional));
  }
  static Manifest manifest() {
    return Manifest("liking.habituating",
                    "Liking with habituation and recovery: L_j h_j in station j, h_j falls by "
                    "habituation (h_j - floor) per step inside and recovers by recovery (1 - "
                    "h_j) per step away",
                    "liking")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports())
        .param_doubles("values", std::vector<double>{},
                       "base hedonic value L_j per station, in station order; [] = the world's "
                       "pleasure values")
        .param_double("habituation", 0.01, "fraction of (h_j - floor) lost per step inside j", 0.0,
                      1.0)
        .param_double("recovery", 0.002, "fraction of (1 - h_j) regained per step away from j", 0.0,
                      1.0)
        .param_double("floor", 0.0, "lowest habituation factor (0: pleasure can vanish)", 0.0, 1.0)
        .param_choice("reset", "episode", {"episode", "never"},
                      "when every h_j returns to 1: at each episode start, or never");
  }

  explicit HabituatingLiking(const CodeletConfig& c)
      : habituation_(c.param<double>("habituation")),
        recovery_(c.param<double>("recovery")),
        floor_(c.param<double>("floor")),
        per_episode_(c.param<std::string>("reset") == "episode") {
    bind_ports(*this, c);
    const auto& world = c.service<grid::GridWorldConfig>();
    const auto values = c.param<std::vector<double>>("values");
    const std::size_t n = world.stations.size();
    if (n > static_cast<std::size_t>(kMaxStations))
      throw std::invalid_argument("the world has " + std::to_string(n) +
                                  " stations; this codelet handles at most " +
                                  std::to_string(kMaxStations));
    if (!values.empty() && values.size() != n)
      throw std::invalid_argument("params.values has " + std::to_string(values.size()) +
                                  " values but the world has " + std::to_string(n) +
                                  " stations: give one per station, in station order, or []");
    count_ = static_cast<int>(n);
    for (int j = 0; j < count_; ++j)
      base_[j] = values.empty() ? world.stations[static_cast<std::size_t>(j)].pleasure
                                : values[static_cast<std::size_t>(j)];
    h_.fill(1.0);
  }

  void on_episode_begin() override {
    if (per_episode_) h_.fill(1.0);
  }

  void proc() override {
    const int j = percept_->inside;
    if (context().settling) {  // episode start: perception only, no experience yet
      liking_.set(j >= 0 ? base_[j] * h_[j] : 0.0);
      if (satiety_.bound()) satiety_.set(j >= 0 ? 1.0 - h_[j] : 0.0);
      return;
    }
    const double liking = j >= 0 ? base_[j] * h_[j] : 0.0;
    for (int k = 0; k < count_; ++k) {
      if (k == j)
        h_[k] -= habituation_ * (h_[k] - floor_);
      else
        h_[k] += recovery_ * (1.0 - h_[k]);
    }
    liking_.set(liking);
    if (satiety_.bound()) satiety_.set(j >= 0 ? 1.0 - h_[j] : 0.0);
  }

  // Checkpoints: the habituation of each station (carried across episodes unless
  // per_episode).
  void save_state(std::ostream& out) const override { state_io::put(out, h_); }
  void load_state(std::istream& in) override { state_io::get(in, h_); }

 private:
  Input<StationPercept> percept_;
  Output<double> liking_;
  Output<double> satiety_;
  double habituation_;
  double recovery_;
  double floor_;
  bool per_episode_;
  int count_ = 0;
  std::array<double, kMaxStations> base_{};
  std::array<double, kMaxStations> h_{};
};
void add_habituating_liking(Registry& registry) { registry.add_codelet<HabituatingLiking>(); }

}  // namespace mindgraph::codelets
