// reward.drive_plus_liking: M2's reward R2 = R1(D) + L_j, with the wanting (R1) and liking
// (L_j) parts also written apart so that runs can record them separately.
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
        .output<double>("like", "the liking part L_j", false);
  }
  explicit DrivePlusLikingReward(const CodeletConfig& c)
      : drive_(c.input<double>("drive")),
        liking_(c.input<double>("liking")),
        reward_(c.output<double>("reward")),
        want_(c.output<double>("want")),
        like_(c.output<double>("like")) {}
  void proc() override {
    const double like = *liking_;
    reward_.set(motivation::r2(*drive_, like));
    const double want = motivation::r1(*drive_);
    if (want_.bound()) want_.set(want);
    if (like_.bound()) like_.set(like);
  }

 private:
  Input<double> drive_;
  Input<double> liking_;
  Output<double> reward_;
  Output<double> want_;
  Output<double> like_;
};
MINDGRAPH_REGISTER_CODELET(DrivePlusLikingReward);

}  // namespace mindgraph::codelets
