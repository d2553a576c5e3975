// curiosity.count_bonus: an intrinsic "curiosity" bonus for the grid agent, built as a plugin
// outside the mindgraph tree. It counts the steps that ended in each cell and gives
//   bonus = beta / sqrt(1 + n(x, y))
// n(x, y) the visits of the current cell before this step (count-based exploration). Feed it
// into a reward codelet (here: the liking port of reward.drive_plus_liking, so that runs
// record it as the `like` part of the reward).
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <mindgraph/codelets/percepts.hpp>  // GridPosition, the position sensor's memory type
#include <mindgraph/grid/world.hpp>          // GridWorldConfig, the world service
#include <mindgraph/mind.hpp>
#include <mindgraph/plugin.hpp>
#include <mindgraph/state_io.hpp>       // checkpoints: save_state / load_state

namespace curiosity {

using mindgraph::codelets::GridPosition;

class CountBonus final : public mindgraph::Codelet {
 public:
  // Each port once: name, member (its type is the port's), doc. input(), output() and
  // port_list() are mindgraph's, found from the member types (argument-dependent lookup).
  static constexpr auto ports() {
    return port_list(input(&CountBonus::position_, "position", "the agent's cell"),
                     output(&CountBonus::bonus_, "bonus", "the curiosity bonus"),
                     output(&CountBonus::visits_, "visits",
                            "n(x, y) of the current cell before this step", mindgraph::optional));
  }
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("curiosity.count_bonus",
                               "Curiosity bonus beta / sqrt(1 + n(x, y)), n the visits of the "
                               "cell (example plugin)",
                               "reward")
        .needs<mindgraph::grid::GridWorldConfig>("grid world")  // its size, for the counts
        .ports(ports())
        .param_double("beta", 0.5, "the bonus of a cell never visited", 0.0)
        .param_choice("reset", "never", {"never", "episode"},
                      "when the counts return to 0: never (the whole run) or at each episode");
  }

  explicit CountBonus(const mindgraph::CodeletConfig& c)
      : beta_(c.param<double>("beta")), per_episode_(c.param<std::string>("reset") == "episode") {
    bind_ports(*this, c);
    const auto& world = c.service<mindgraph::grid::GridWorldConfig>();
    height_ = world.height;
    counts_.assign(static_cast<std::size_t>(world.width * world.height), 0.0);
  }

  void on_episode_begin() override {
    if (per_episode_) counts_.assign(counts_.size(), 0.0);
  }

  void proc() override {
    const GridPosition& p = *position_;
    double& n = counts_[static_cast<std::size_t>(p.x * height_ + p.y)];
    bonus_.set(beta_ / std::sqrt(1.0 + n));
    if (visits_.bound()) visits_.set(n);
    if (!context().settling) n += 1.0;  // the episode start is not a step
  }

  // The counts persist across episodes (reset: never): a checkpoint of `mindgraph run` must
  // save them (docs/robustness.md).
  void save_state(std::ostream& out) const override {
    mindgraph::state_io::put<std::int64_t>(out, static_cast<std::int64_t>(counts_.size()));
    for (double n : counts_) mindgraph::state_io::put(out, n);
  }
  void load_state(std::istream& in) override {
    if (mindgraph::state_io::get<std::int64_t>(in) != static_cast<std::int64_t>(counts_.size()))
      throw std::runtime_error("curiosity.count_bonus: the saved counts are for another grid");
    for (double& n : counts_) mindgraph::state_io::get(in, n);
  }

 private:
  mindgraph::Input<GridPosition> position_;
  mindgraph::Output<double> bonus_;
  mindgraph::Output<double> visits_;
  double beta_;
  bool per_episode_;
  int height_ = 0;
  std::vector<double> counts_;
};
}  // namespace curiosity

// The plugin's one entry point: the loader calls it with the registry (nothing registers
// from static initialisers in a plugin).
MINDGRAPH_PLUGIN(registry) { registry.add_codelet<curiosity::CountBonus>(); }
