// attention.bottom_up: bottom-up salience (CST's BottomUpFM, for one scalar feature): how much
// an input stands out by its change since the last run and by its intensity,
//   salience = min(1, (change_weight |x - x_prev| + intensity_weight |x|) / scale)
// (the change is 0 on the first run of an episode). The codelet forwards the input as a
// candidate content for a workspace (workspace.spotlight) with the salience as the content
// memory's evaluation, its activation in the competition, and sets its own activation to
// the salience, as CST's attention codelets do.
#include <algorithm>
#include <cmath>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class BottomUpAttention final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&BottomUpAttention::signal_, "signal", "the feature attended to"),
        output(&BottomUpAttention::content_, "content",
               "the signal as a candidate content, its evaluation the salience"),
        output(&BottomUpAttention::salience_, "salience", "the salience, in [0, 1]", optional));
  }
  static Manifest manifest() {
    return Manifest("attention.bottom_up",
                    "Bottom-up salience of a signal (CST's BottomUpFM): min(1, (change_weight "
                    "|x - x_prev| + intensity_weight |x|) / scale), as the evaluation of a "
                    "candidate content for a workspace",
                    "attention")
        .ports(ports())
        .param_double("change_weight", 1.0, "weight of the change since the last run", 0.0)
        .param_double("intensity_weight", 0.0, "weight of the signal's magnitude", 0.0)
        .param_double("scale", 1.0, "the weighted sum at which the salience reaches 1", 1e-12);
  }
  explicit BottomUpAttention(const CodeletConfig& c)
      : change_weight_(c.param<double>("change_weight")),
        intensity_weight_(c.param<double>("intensity_weight")),
        scale_(c.param<double>("scale")) {
    bind_ports(*this, c);
  }
  void proc() override {
    const double x = *signal_;
    const double change = has_previous_ ? std::fabs(x - previous_) : 0.0;
    previous_ = x;
    has_previous_ = true;
    const double raw = (change_weight_ * change + intensity_weight_ * std::fabs(x)) / scale_;
    const double s = std::isnan(raw) ? raw : std::min(1.0, raw);  // NaN: set_activation fails
    set_activation(s);
    content_.set(x, s);
    if (salience_.bound()) salience_.set(s);
  }
  void on_episode_begin() override { has_previous_ = false; }

 private:
  Input<double> signal_;
  Output<double> content_;
  Output<double> salience_;
  double change_weight_;
  double intensity_weight_;
  double scale_;
  double previous_ = 0.0;
  bool has_previous_ = false;
};
void add_bottom_up(Registry& registry) { registry.add_codelet<BottomUpAttention>(); }

}  // namespace mindgraph::codelets
