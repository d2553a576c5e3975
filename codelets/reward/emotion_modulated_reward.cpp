// reward.emotion_modulated: M2's reward with an emotional state that changes the reward of
// drive reduction (and, optionally, of liking):
//   want   = want_weight * max(0, 1 + want_gain * E) * R1(D)
//   like   = like_weight * max(0, 1 + like_gain * E) * L          (0 without a liking input)
//   reward = want + like
// The gains and the weights are modulable (a memory can feed them); weights 1 (the
// defaults) leave the reward as it was without them, bit for bit.
// E is any emotion signal: emotion.distress (in [0, 1]) or emotion.mood (in [-1, 1]). With
// E = 0 (or both gains 0) this is exactly reward.drive_plus_liking (M2), or reward.drive (M1)
// without a liking input. The defaults are meant for distress: want_gain 2 (full distress
// triples the weight of the drive reward), like_gain -1 (full distress silences pleasure).
#include <algorithm>

#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class EmotionModulatedReward final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&EmotionModulatedReward::drive_, "drive", "the drive D1"),
        input(&EmotionModulatedReward::emotion_, "emotion",
              "the emotional state E (distress in [0, 1], mood in [-1, 1])"),
        input(&EmotionModulatedReward::liking_, "liking", "the hedonic value L_j (M2); optional",
              optional),
        output(&EmotionModulatedReward::reward_, "reward", "R = want + like"),
        output(&EmotionModulatedReward::want_, "want", "the modulated wanting part", optional),
        output(&EmotionModulatedReward::like_, "like", "the modulated liking part", optional));
  }
  static Manifest manifest() {
    return Manifest("reward.emotion_modulated",
                    "Reward R = max(0, 1 + want_gain E) R1(D) + max(0, 1 + like_gain E) L: an "
                    "emotion E modulates the reward of drive reduction (and of liking)",
                    "reward")
        .ports(ports())
        .param_double("want_gain", 2.0, "change of the weight of R1 per unit of emotion")
        .modulable()
        .param_double("like_gain", -1.0, "change of the weight of L per unit of emotion")
        .modulable()
        .param_double("want_weight", 1.0, "weight of the modulated wanting part")
        .modulable()
        .param_double("like_weight", 1.0, "weight of the modulated liking part")
        .modulable();
  }

  explicit EmotionModulatedReward(const CodeletConfig& c)
      : want_gain_(c.param_source("want_gain")),
        like_gain_(c.param_source("like_gain")),
        want_weight_(c.param_source("want_weight")),
        like_weight_(c.param_source("like_weight")) {
    bind_ports(*this, c);
  }

  void proc() override {
    const double e = *emotion_;
    const double want =
        want_weight_.get() * (std::max(0.0, 1.0 + want_gain_.get() * e) * motivation::r1(*drive_));
    const double like = liking_.bound() ? like_weight_.get() *
                                              (std::max(0.0, 1.0 + like_gain_.get() * e) * *liking_)
                                        : 0.0;
    reward_.set(want + like);
    if (want_.bound()) want_.set(want);
    if (like_.bound()) like_.set(like);
  }

 private:
  Input<double> drive_;
  Input<double> emotion_;
  Input<double> liking_;
  Output<double> reward_;
  Output<double> want_;
  Output<double> like_;
  ParamSource want_gain_;
  ParamSource like_gain_;
  ParamSource want_weight_;
  ParamSource like_weight_;
};
void add_emotion_modulated_reward(Registry& registry) {
  registry.add_codelet<EmotionModulatedReward>();
}

}  // namespace mindgraph::codelets
