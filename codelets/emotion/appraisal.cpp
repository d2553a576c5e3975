// emotion.appraisal: an appraisal of the situation into emotions (CST's AppraisalCodelet, in
// the manner of OCC's appraisal by desirability and likelihood), for one drive D of any world:
//   change       = D - D_prev                   (0 on an episode's first run)
//   desirability = clamp(change / change_scale, -1, 1)   the event: the need improves (> 0)
//                                                         or worsens (< 0)
//   likelihood   = min(1, max(0, -D) / deficit_scale)    how near the bad outcome is
//   fear         = likelihood max(0, -desirability)      the need worsening while deprived
//   distress     = likelihood                            the deprivation itself
//   joy          = max(0, desirability)                  the need improving
// Each emotion e moves toward its target t by e <- e + rate (t - e) (rate 1: no inertia),
// from 0 at each episode start. `emotion` is the one named by `kind`, also the codelet's
// activation; fear, distress, joy and desirability are optional outputs. Its emotion can
// distort a drive (drive.motivational's `distortion`) or modulate a parameter
// (emotion.modulator).
#include <algorithm>
#include <array>
#include <string>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::codelets {

class Appraisal final : public Codelet {
 public:
  enum Kind { Fear = 0, Distress = 1, Joy = 2 };
  static constexpr auto ports() {
    return port_list(
        input(&Appraisal::drive_, "drive", "the drive D appraised (any world's)"),
        output(&Appraisal::emotion_, "emotion", "the emotion named by kind, in [0, 1]"),
        output(&Appraisal::outs_, 0, "fear", "fear, in [0, 1]", optional),
        output(&Appraisal::outs_, 1, "distress", "distress, in [0, 1]", optional),
        output(&Appraisal::outs_, 2, "joy", "joy, in [0, 1]", optional),
        output(&Appraisal::desirability_, "desirability", "the event's desirability, in [-1, 1]",
               optional));
  }
  static Manifest manifest() {
    return Manifest("emotion.appraisal",
                    "Appraisal (CST's AppraisalCodelet) of a drive's change and level into "
                    "fear, distress and joy in [0, 1] by desirability and likelihood",
                    "emotion")
        .ports(ports())
        .param_choice("kind", "fear", {"fear", "distress", "joy"},
                      "the emotion written to `emotion` (and the codelet's activation)")
        .param_double("change_scale", 1.0,
                      "the change of D per cycle at which the desirability is -1 or 1 (> 0)", 0.0)
        .param_double("deficit_scale", 1.0,
                      "the deficit max(0, -D) at which the likelihood is 1 (> 0)", 0.0)
        .param_double("rate", 1.0,
                      "per cycle, each emotion moves this fraction of the way to its target "
                      "(1: at once; smaller: emotional inertia)",
                      0.0, 1.0);
  }
  explicit Appraisal(const CodeletConfig& c)
      : change_scale_(c.param<double>("change_scale")),
        deficit_scale_(c.param<double>("deficit_scale")),
        rate_(c.param<double>("rate")) {
    bind_ports(*this, c);
    const std::string kind = c.param<std::string>("kind");
    kind_ = kind == "fear" ? Fear : kind == "distress" ? Distress : Joy;
    if (!(change_scale_ > 0.0))
      c.reject_param("change_scale", "change_scale is not above 0", "a change of D, > 0");
    if (!(deficit_scale_ > 0.0))
      c.reject_param("deficit_scale", "deficit_scale is not above 0", "a deficit, > 0");
  }
  void on_episode_begin() override {
    fresh_ = true;
    levels_ = {};
    write(0.0);
  }
  void proc() override {
    const double d = *drive_;
    const double change = fresh_ ? 0.0 : d - previous_;
    previous_ = d;
    if (!context().settling) fresh_ = false;
    const double u = std::clamp(change / change_scale_, -1.0, 1.0);
    const double deficit = d < 0.0 ? -d : 0.0;
    const double p = std::min(1.0, deficit / deficit_scale_);
    const std::array<double, 3> target{p * std::max(0.0, -u), p, std::max(0.0, u)};
    // While settling (episode start) the state is brought up to date without inertia.
    for (std::size_t i = 0; i < levels_.size(); ++i)
      levels_[i] = context().settling ? target[i] : levels_[i] + rate_ * (target[i] - levels_[i]);
    write(u);
  }
  void save_state(std::ostream& out) const override {
    for (double v : levels_) state_io::put(out, v);
    state_io::put(out, previous_);
    state_io::put(out, fresh_);
  }
  void load_state(std::istream& in) override {
    for (double& v : levels_) state_io::get(in, v);
    state_io::get(in, previous_);
    state_io::get(in, fresh_);
  }

 private:
  void write(double u) {
    const double e = levels_[static_cast<std::size_t>(kind_)];
    set_activation(e);
    emotion_.set(e);
    for (std::size_t i = 0; i < outs_.size(); ++i)
      if (outs_[i].bound()) outs_[i].set(levels_[i]);
    if (desirability_.bound()) desirability_.set(u);
  }

  Input<double> drive_;
  Output<double> emotion_;
  std::array<Output<double>, 3> outs_{};
  Output<double> desirability_;
  double change_scale_;
  double deficit_scale_;
  double rate_;
  Kind kind_ = Fear;
  std::array<double, 3> levels_{};
  double previous_ = 0.0;
  bool fresh_ = true;
};
void add_appraisal(Registry& registry) { registry.add_codelet<Appraisal>(); }

}  // namespace mindgraph::codelets
