// reward.drive_plus_liking: M2's reward R2 = R1(D) + L_j, with the wanting (R1) and liking
// (L_j) parts also written apart so that runs can record them separately. Each part has a
// weight (want = want_weight R1, like = like_weight L), modulable so that a memory (an
// emotion) can reweigh wanting against liking; weights 1 (the defaults) are M2 bit for bit.
#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class DrivePlusLikingReward final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&DrivePlusLikingReward::drive_, "drive", "the drive D1"),
        input(&DrivePlusLikingReward::liking_, "liking", "the hedonic value L_j"),
        output(&DrivePlusLikingReward::reward_, "reward", "R2"),
        output(&DrivePlusLikingReward::want_, "want", "the wanting part R1", optional),
        output(&DrivePlusLikingReward::like_, "like", "the liking part L_j", optional));
  }
  static Manifest manifest() {
    return Manifest("reward.drive_plus_liking", "M2's reward R2 = R1(D) + L (wanting + liking)",
                    "reward")
        .ports(ports())
        .param_double("want_weight", 1.0, "weight of the wanting part R1")
        .modulable()
        .param_double("like_weight", 1.0, "weight of the liking part L_j")
        .modulable();
  }
  explicit DrivePlusLikingReward(const CodeletConfig& c)
      : want_weight_(c.param_source("want_weight")), like_weight_(c.param_source("like_weight")) {
    bind_ports(*this, c);
  }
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
void add_drive_plus_liking_reward(Registry& registry) {
  registry.add_codelet<DrivePlusLikingReward>();
}

}  // namespace mindgraph::codelets
