// attention.top_down: top-down salience (CST's TopDownFM, for one scalar content): how
// relevant a content is to a drive, by how far the drive is below homeostasis,
//   salience = min(1, priority * max(0, -D) / scale) + bias, clamped into [0, 1]
// (D the drive the content serves; scale the deficit at which a drive of priority 1 is fully
// relevant, like CST's urgency threshold). The content is forwarded as a candidate for a
// workspace (workspace.spotlight) with the salience as its memory's evaluation, and the
// codelet's own activation is set to the salience.
#include <algorithm>
#include <cmath>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class TopDownAttention final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&TopDownAttention::signal_, "signal",
              "the content (a drive itself, a percept, a reward part)"),
        input(&TopDownAttention::drive_, "drive", "the drive D the content is relevant to"),
        output(&TopDownAttention::content_, "content",
               "the signal as a candidate content, its evaluation the salience"),
        output(&TopDownAttention::salience_, "salience", "the salience, in [0, 1]", optional));
  }
  static Manifest manifest() {
    return Manifest("attention.top_down",
                    "Top-down salience (CST's TopDownFM): relevance of a content to a drive, "
                    "min(1, priority max(0, -D) / scale) + bias in [0, 1], as the evaluation "
                    "of a candidate content for a workspace",
                    "attention")
        .ports(ports())
        .param_double("priority", 1.0, "the drive's priority", 0.0)
        .modulable()
        .param_double("scale", 1.0, "the deficit max(0, -D) at which the salience reaches 1", 1e-12)
        .param_double("bias", 0.0, "added to the salience before clamping into [0, 1]");
  }
  explicit TopDownAttention(const CodeletConfig& c)
      : priority_(c.param_source("priority")),
        scale_(c.param<double>("scale")),
        bias_(c.param<double>("bias")) {
    bind_ports(*this, c);
  }
  void proc() override {
    const double d = *drive_;
    const double deficit = d < 0.0 ? -d : 0.0;
    const double raw = std::min(1.0, priority_.get() * deficit / scale_) + bias_;
    const double s = std::isnan(raw) ? raw : std::clamp(raw, 0.0, 1.0);  // NaN: fails the run
    set_activation(s);
    content_.set(*signal_, s);
    if (salience_.bound()) salience_.set(s);
  }

 private:
  Input<double> signal_;
  Input<double> drive_;
  Output<double> content_;
  Output<double> salience_;
  ParamSource priority_;
  double scale_;
  double bias_;
};
void add_top_down(Registry& registry) { registry.add_codelet<TopDownAttention>(); }

}  // namespace mindgraph::codelets
