// emotion.mood: a mood that integrates recent rewards (an exponential moving average), in
// [-1, 1]:
//   m    <- (1 - rate) m + rate r        one update per cycle, r the reward input
//   mood =  tanh(m / scale)
// Read the reward with `previous: true` when the mood feeds the reward it integrates (the
// reward of the last cycle; that is the feedback loop made explicit). The first cycle of an
// episode is not integrated (the value read then is the previous episode's last reward);
// m starts at `initial` in each episode (reset: episode) or once per run (reset: never).
#include <cmath>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::codelets {

class Mood final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&Mood::reward_, "reward", "the reward to integrate (usually previous: true)"),
        output(&Mood::mood_, "mood", "the mood in [-1, 1]"));
  }
  static Manifest manifest() {
    return Manifest("emotion.mood",
                    "Mood in [-1, 1]: tanh(m / scale), m an exponential moving average of the "
                    "reward (m <- (1 - rate) m + rate r)",
                    "emotion")
        .ports(ports())
        .param_double("rate", 0.05, "weight of the newest reward (about 1/rate cycles of memory)",
                      0.0, 1.0)
        .param_double("scale", 5.0, "reward size that gives a mood of tanh(1) = 0.76", 1e-9)
        .param_double("initial", 0.0, "m at the start")
        .param_choice("reset", "episode", {"episode", "never"},
                      "when m returns to initial: at each episode start, or never (the mood "
                      "carries over between episodes)");
  }

  explicit Mood(const CodeletConfig& c)
      : rate_(c.param<double>("rate")),
        scale_(c.param<double>("scale")),
        initial_(c.param<double>("initial")),
        per_episode_(c.param<std::string>("reset") == "episode"),
        m_(initial_) {
    bind_ports(*this, c);
    mood_.set(std::tanh(m_ / scale_));
  }

  void on_episode_begin() override {
    if (per_episode_) m_ = initial_;
    mood_.set(std::tanh(m_ / scale_));
    fresh_ = true;
  }

  void proc() override {
    if (!context().settling && !fresh_) m_ = (1.0 - rate_) * m_ + rate_ * *reward_;
    if (!context().settling) fresh_ = false;
    mood_.set(std::tanh(m_ / scale_));
  }

  // Checkpoints: the running mood (carried across episodes unless per_episode).
  void save_state(std::ostream& out) const override {
    state_io::put(out, m_);
    state_io::put(out, fresh_);
  }
  void load_state(std::istream& in) override {
    state_io::get(in, m_);
    state_io::get(in, fresh_);
  }

 private:
  Input<double> reward_;
  Output<double> mood_;
  double rate_;
  double scale_;
  double initial_;
  bool per_episode_;
  double m_;
  bool fresh_ = true;
};
void add_mood(Registry& registry) { registry.add_codelet<Mood>(); }

}  // namespace mindgraph::codelets
