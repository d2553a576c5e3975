// reward.drive_plus_liking: M2's reward R2 = R1(D) + L_j, with the wanting (R1) and liking
// (L_j) parts also written apart so that runs can record them separately. Each part has a
// weight (want = want_weight R1, like = like_weight L), modulable so that a memory (an
// emotion) can reweigh wanting against liking; weights 1 (the defaults) are M2 bit for bit.
#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::codelets {

class DrivePlusLikingReward final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("reward.drive_plus_liking", "M2's reward R2 = R1(D) + L (wanting + liking)",
                    "reward")
        .input<double>("drive", "the drive D1")
        .input<double>("liking", "the hedonic value L_j")
        .output<double>("reward", "R2")
        .output<double>("want", "the wanting part R1", false)
        .output<double>("like", "the liking part L_j", false)
        .param_double("want_weight", 1.0, "weight of the wanting part R1")
        .modulable()
        .param_double("like_weight", 1.0, "weight of the liking part L_j")
        .modulable();
  }
  explicit DrivePlusLikingReward(const CodeletConfig& c)
      : drive_(c.input<double>("drive")),
        liking_(c.input<double>("liking")),
        reward_(c.output<double>("reward")),
        want_(c.output<double>("want")),
        like_(c.output<double>("like")),
        want_weight_(c.param_source("want_weight")),
        like_weight_(c.param_source("like_weight")) {}
  void proc() override {
    const auto parts =
        motivation::r2_parts(*drive_, *liking_, want_weight_.get(), like_weight_.get());
    const double want = parts.want;
    const double like = parts.like;
    reward_.set(parts.reward());
    if (want_.bound()) want_.set(want);
    if (like_.bound()) like_.set(like);
  }

 private:
  Input<double> drive_;
  Input<double> liking_;
  Output<double> reward_;
  Output<double> want_;
  Output<double> like_;
  ParamSource want_weight_;
  ParamSource like_weight_;
};
MINDGRAPH_REGISTER_CODELET(DrivePlusLikingReward);

}  // namespace mindgraph::codelets
