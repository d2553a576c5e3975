// emotion.distress: an emotional state that rises when a drive is urgent (the paper's future
// work: "an emotional model whose state changes the reward of drive reduction"; CST's
// emotional codelets). Distress is a number in [0, 1]:
//   deficit_i = max(0, -D_i)                       for each bound drive (drive, drive2..drive4)
//   target_i  = clamp((deficit_i - onset_i) / (saturation_i - onset_i), 0, 1)
//   target    = max_i target_i                     the most distressing drive
//   distress <- distress + rate * (target - distress)   each cycle (rate 1: no inertia)
// It starts at 0 in each episode. A modulating reward codelet (reward.emotion_modulated) turns
// it into a change of the reward.
#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::codelets {

class Distress final : public Codelet {
 public:
  static constexpr int kMaxDrives = 4;
  static constexpr auto ports() {
    return port_list(input(&Distress::drives_, 0, "drive", "a drive D (energy)"),
                     input(&Distress::drives_, 1, "drive2", "a second drive", optional),
                     input(&Distress::drives_, 2, "drive3", "a third drive", optional),
                     input(&Distress::drives_, 3, "drive4", "a fourth drive", optional),
                     output(&Distress::distress_, "distress", "the distress level in [0, 1]"));
  }
  static Manifest manifest() {
    return Manifest("emotion.distress",
                    "Distress in [0, 1]: rises from 0 at deficit onset to 1 at deficit "
                    "saturation of the most deprived drive (deficit = max(0, -D)), with "
                    "inertia rate",
                    "emotion")
        .ports(ports())
        .param_doubles("onset", std::vector<double>{10.0},
                       "deficit at which distress starts; one value for every drive or one per "
                       "drive (port order)",
                       0.0)
        .param_doubles("saturation", std::vector<double>{25.0},
                       "deficit at which distress is 1 (> onset); one value or one per drive", 0.0)
        .param_double("rate", 1.0,
                      "per cycle, distress moves this fraction of the way to its target "
                      "(1: follows the drive at once; smaller: emotional inertia)",
                      0.0, 1.0);
  }

  explicit Distress(const CodeletConfig& c) : rate_(c.param<double>("rate")) {
    bind_ports(*this, c);
    count_ = compact_bound(drives_);  // drive, then those of drive2..drive4 that are bound
    const auto onset = per_drive(c.param<std::vector<double>>("onset"), "onset");
    const auto saturation = per_drive(c.param<std::vector<double>>("saturation"), "saturation");
    for (int i = 0; i < count_; ++i) {
      if (!(saturation[i] > onset[i]))
        throw std::invalid_argument("params.saturation (" + std::to_string(saturation[i]) +
                                    ") must be greater than params.onset (" +
                                    std::to_string(onset[i]) + ") for drive " +
                                    std::to_string(i + 1));
      onset_[i] = onset[i];
      span_[i] = saturation[i] - onset[i];
    }
  }

  void on_episode_begin() override {
    level_ = 0.0;
    distress_.set(0.0);
  }

  void proc() override {
    double target = 0.0;
    for (int i = 0; i < count_; ++i) {
      const double d = *drives_[i];
      const double deficit = d < 0.0 ? -d : 0.0;
      target = std::max(target, std::clamp((deficit - onset_[i]) / span_[i], 0.0, 1.0));
    }
    // While settling (episode start) the state is brought up to date without inertia.
    level_ = context().settling ? target : level_ + rate_ * (target - level_);
    distress_.set(level_);
  }

  // Checkpoints: the distress level (reset at every episode start; saved for exactness).
  void save_state(std::ostream& out) const override { state_io::put(out, level_); }
  void load_state(std::istream& in) override { state_io::get(in, level_); }

 private:
  std::vector<double> per_drive(std::vector<double> v, const char* name) const {
    if (v.size() == 1) v.assign(static_cast<std::size_t>(count_), v.front());
    if (v.size() != static_cast<std::size_t>(count_))
      throw std::invalid_argument(
          std::string("params.") + name + " has " + std::to_string(v.size()) + " values for " +
          std::to_string(count_) + " bound drives: give one value, or one per drive");
    return v;
  }

  std::array<Input<double>, kMaxDrives> drives_{};
  int count_ = 0;
  Output<double> distress_;
  double rate_;
  std::array<double, kMaxDrives> onset_{};
  std::array<double, kMaxDrives> span_{};
  double level_ = 0.0;
};
void add_distress(Registry& registry) { registry.add_codelet<Distress>(); }

}  // namespace mindgraph::codelets
