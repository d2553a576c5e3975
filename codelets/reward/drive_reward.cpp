// reward.drive: M1's reward R1, from the drive alone (docs/model.md section 6): D when D < 0, 1 in
// homeostasis (0 <= D < 1), -0.5 D above. The "want" output repeats it for recorders that
// keep the parts of M2's reward apart.
#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class DriveReward final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&DriveReward::drive_, "drive", "the drive D1"),
                     output(&DriveReward::reward_, "reward", "R1"),
                     output(&DriveReward::want_, "want", "the wanting part (= R1 here)", optional));
  }
  static Manifest manifest() {
    return Manifest("reward.drive", "M1's reward R1(D): drive reduction only", "reward")
        .ports(ports());
  }
  explicit DriveReward(const CodeletConfig& c) { bind_ports(*this, c); }
  void proc() override {
    const double r = motivation::r1(*drive_);
    reward_.set(r);
    if (want_.bound()) want_.set(r);
  }

 private:
  Input<double> drive_;
  Output<double> reward_;
  Output<double> want_;
};
void add_drive_reward(Registry& registry) { registry.add_codelet<DriveReward>(); }

}  // namespace mindgraph::codelets
