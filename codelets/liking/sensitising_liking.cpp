// liking.sensitising: liking that changes with use the way addiction does. One station is
// the "drug" (param `drug`). Incentive sensitisation (Robinson & Berridge 1993): repeated
// consumption makes the drug's reward larger, durably; computationally, as in Zhang,
// Berridge, Tindell, Smith & Aldridge 2009 (PLoS Comput Biol 5(7) e1000437), the reward r
// is multiplied by a physiological factor kappa, here one that grows with consumption.
// Withdrawal (the opponent process of Solomon & Corbit 1974; the allostatic shift of
// Koob & Le Moal 2001): as kappa grows, every other place loses pleasure, the hedonic
// baseline outside the drug falling below 0. On each step that ends in the drug station:
//   liking = L_drug * kappa                          (the value before this step's update)
//   kappa <- kappa + sensitisation * (kappa_max - kappa)
// on every other step (in another station k, or outside every station, L = 0 there):
//   liking = L_k - withdrawal * (kappa - 1)
//   kappa <- 1 + (kappa - 1) * (1 - recovery)        (recovery 0: sensitisation lasts)
// kappa starts at 1: then this is liking.station_pleasure. It is reset at each episode
// start (reset: episode) or carries over the whole run (reset: never, the default:
// sensitisation is long-lasting). The optional `kappa` output is kappa after the step.
#include <stdexcept>
#include <string>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::codelets {

class SensitisingLiking final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&SensitisingLiking::percept_, "percept", "the station percepts"),
                     output(&SensitisingLiking::liking_, "liking", "the hedonic value of the step"),
                     output(&SensitisingLiking::kappa_out_, "kappa",
                            "the sensitisation factor after the step", optional));
  }
  static Manifest manifest() {
    return Manifest("liking.sensitising",
                    "Addiction: the drug station's pleasure L kappa grows with consumption "
                    "(sensitisation, kappa -> kappa_max); elsewhere L_k - withdrawal (kappa - "
                    "1) (withdrawal)",
                    "liking")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports())
        .param_string("drug", std::nullopt, "the name of the addictive station")
        .param_double("sensitisation", 0.001,
                      "fraction of (kappa_max - kappa) gained per step in the drug station", 0.0,
                      1.0)
        .param_double("kappa_max", 4.0, "the largest sensitisation factor", 1.0, 1e6)
        .param_double("withdrawal", 0.5, "pleasure lost elsewhere per unit of (kappa - 1)", 0.0,
                      1e6)
        .param_double("recovery", 0.0, "fraction of (kappa - 1) lost per step away", 0.0, 1.0)
        .param_double("scale", 1.0,
                      "multiplies every station's pleasure L (as "
                      "liking.station_pleasure's scale)",
                      0.0, 1e6)
        .param_choice("reset", "never", {"episode", "never"},
                      "when kappa returns to 1: at each episode start, or never");
  }

  explicit SensitisingLiking(const CodeletConfig& c)
      : sensitisation_(c.param<double>("sensitisation")),
        kappa_max_(c.param<double>("kappa_max")),
        withdrawal_(c.param<double>("withdrawal")),
        recovery_(c.param<double>("recovery")),
        per_episode_(c.param<std::string>("reset") == "episode") {
    bind_ports(*this, c);
    const auto& world = c.service<grid::GridWorldConfig>();
    const std::string drug = c.param<std::string>("drug");
    const double scale = c.param<double>("scale");
    const std::size_t n = world.stations.size();
    if (n > static_cast<std::size_t>(kMaxStations))
      throw std::invalid_argument("the world has " + std::to_string(n) +
                                  " stations; this codelet handles at most " +
                                  std::to_string(kMaxStations));
    std::vector<std::string> names;
    for (std::size_t j = 0; j < n; ++j) {
      base_[j] = scale * world.stations[j].pleasure;
      names.push_back(world.stations[j].name);
      if (world.stations[j].name == drug) drug_ = static_cast<int>(j);
    }
    if (drug_ < 0)
      c.reject_param(
          "drug", "the world has no station '" + drug + "'",
          "the name of one of its stations: " + [&] {
            std::string all;
            for (const auto& s : names) all += (all.empty() ? "" : ", ") + s;
            return all;
          }());
  }

  void on_episode_begin() override {
    if (per_episode_) kappa_ = 1.0;
  }

  void proc() override {
    const int j = percept_->inside;
    const double liking = value(j);
    if (!context().settling) {  // episode start: perception only, no consumption yet
      if (j == drug_)
        kappa_ += sensitisation_ * (kappa_max_ - kappa_);
      else
        kappa_ = 1.0 + (kappa_ - 1.0) * (1.0 - recovery_);
    }
    liking_.set(liking);
    if (kappa_out_.bound()) kappa_out_.set(kappa_);
  }

  // Checkpoints: the sensitisation (carried across episodes unless reset: episode).
  void save_state(std::ostream& out) const override { state_io::put(out, kappa_); }
  void load_state(std::istream& in) override { state_io::get(in, kappa_); }

 private:
  double value(int j) const {
    if (j == drug_) return base_[static_cast<std::size_t>(j)] * kappa_;
    const double here = j >= 0 ? base_[static_cast<std::size_t>(j)] : 0.0;
    return here - withdrawal_ * (kappa_ - 1.0);
  }

  Input<StationPercept> percept_;
  Output<double> liking_;
  Output<double> kappa_out_;
  double sensitisation_;
  double kappa_max_;
  double withdrawal_;
  double recovery_;
  bool per_episode_;
  int drug_ = -1;
  double kappa_ = 1.0;
  std::array<double, kMaxStations> base_{};
};
void add_sensitising_liking(Registry& registry) { registry.add_codelet<SensitisingLiking>(); }

}  // namespace mindgraph::codelets
