// emotion.modulator: turns an emotion into the value of a parameter of another codelet, for a
// modulable parameter bound to a memory (`alpha: {memory: learning_rate}`, docs/yaml-reference.md):
//   value = clamp(base * (1 + gain * E), min, max)
// E is any emotion signal: emotion.distress (in [0, 1]) or emotion.mood (in [-1, 1]). With
// gain 0 (or E = 0) the value is `base`, so the modulated codelet behaves as with the constant
// base. Distress raising the learning rate: base 0.0001, gain 9: ten times the rate at full
// distress. The output holds `base` from the start, before the first run, so that a reader
// with `previous: true` sees a defined value in the first cycle.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class EmotionModulator final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&EmotionModulator::emotion_, "emotion",
                           "the emotional state E (distress in [0, 1], mood in [-1, 1])"),
                     output(&EmotionModulator::value_, "value",
                            "the modulated value, for a parameter bound to this memory"));
  }
  static Manifest manifest() {
    return Manifest("emotion.modulator",
                    "value = clamp(base (1 + gain E), min, max): an emotion E as the value of a "
                    "modulable parameter (a learning rate, an exploration scale, a reward weight)",
                    "emotion")
        .ports(ports())
        .param_double("base", 1.0, "the value at E = 0")
        .param_double("gain", 1.0, "relative change of the value per unit of emotion")
        .param_double("min", 0.0, "lowest value")
        .param_double("max", 1e300, "highest value (the default: no bound)");
  }

  explicit EmotionModulator(const CodeletConfig& c)
      : base_(c.param<double>("base")),
        gain_(c.param<double>("gain")),
        min_(c.param<double>("min")),
        max_(c.param<double>("max")) {
    bind_ports(*this, c);
    if (!(min_ <= max_))
      throw std::invalid_argument("params.min (" + std::to_string(min_) +
                                  ") is greater than params.max (" + std::to_string(max_) + ")");
    value_.set(std::clamp(base_, min_, max_));
  }

  void proc() override { value_.set(std::clamp(base_ * (1.0 + gain_ * *emotion_), min_, max_)); }

 private:
  Input<double> emotion_;
  Output<double> value_;
  double base_;
  double gain_;
  double min_;
  double max_;
};
void add_modulator(Registry& registry) { registry.add_codelet<EmotionModulator>(); }

}  // namespace mindgraph::codelets
