// drive.secondary: a secondary drive (CST's MotivationalCodelet with input drives and their
// relevance): fed by up to four other drives (primary, primary2 .. primary4), each with a weight
// w_i in [0, 1] (CST's relevance), it combines their activations (their memories' evaluations, as
// drive.motivational writes them) and values:
//   a          = min(1, sum_i w_i a_i)              a_i: drive i's activation
//   drive      = sum_i w_i D_i                      D_i: drive i's value
//   urgent, activation: as drive.motivational's, from a (motivation.hpp)
// The activation is the output's evaluation and the codelet's own.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "mindgraph/codelets/drive/motivation.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class SecondaryDrive final : public Codelet {
 public:
  static constexpr int kMaxDrives = 4;
  static constexpr auto ports() {
    return port_list(
        input(&SecondaryDrive::drives_, 0, "primary",
              "a primary drive (its evaluation is its activation)"),
        input(&SecondaryDrive::drives_, 1, "primary2", "a second primary drive", optional),
        input(&SecondaryDrive::drives_, 2, "primary3", "a third primary drive", optional),
        input(&SecondaryDrive::drives_, 3, "primary4", "a fourth primary drive", optional),
        output(&SecondaryDrive::drive_, "drive",
               "the weighted sum of the drives' values, its evaluation the activation"),
        output(&SecondaryDrive::activation_, "activation", "the activation, in [0, priority]",
               optional),
        output(&SecondaryDrive::urgent_, "urgent", "1 while urgent, else 0", optional));
  }
  static Manifest manifest() {
    return Manifest("drive.secondary",
                    "A secondary drive (CST's MotivationalCodelet over drives): a = min(1, sum "
                    "w_i a_i) of other drives' activations, with priority and urgency threshold",
                    "drive")
        .ports(ports())
        .param_doubles("weights", std::vector<double>{1.0},
                       "each drive's weight in [0, 1] (CST's relevance): one for all, or one "
                       "per bound drive (port order)",
                       0.0, 1.0)
        .param_double("priority", 1.0, "the drive's priority (> 0)", 0.0)
        .param_double_optional("urgency_threshold",
                               "a in [0, 1] at which the drive is urgent; left out: never", 0.0,
                               1.0);
  }
  explicit SecondaryDrive(const CodeletConfig& c) {
    bind_ports(*this, c);
    count_ = compact_bound(drives_);
    params_.priority = c.param<double>("priority");
    if (!(params_.priority > 0.0))
      c.reject_param("priority", fmt::format("priority {} is not above 0", params_.priority),
                     "a priority > 0");
    if (c.has("urgency_threshold"))
      params_.urgency_threshold = c.param<double>("urgency_threshold");
    std::vector<double> w = c.param<std::vector<double>>("weights");
    if (w.size() == 1) w.assign(static_cast<std::size_t>(count_), w.front());
    if (w.size() != static_cast<std::size_t>(count_))
      c.reject_param("weights", fmt::format("{} weights for {} bound drives", w.size(), count_),
                     "one weight, or one per bound drive");
    for (int i = 0; i < count_; ++i)
      weights_[static_cast<std::size_t>(i)] = w[static_cast<std::size_t>(i)];
  }
  void proc() override {
    double a = 0.0;
    double d = 0.0;
    for (int i = 0; i < count_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      a += weights_[k] * drives_[k].memory().evaluation();
      d += weights_[k] * *drives_[k];
    }
    const motivation::DriveState s = motivation::urgency(std::clamp(a, 0.0, 1.0), params_);
    set_activation(std::min(1.0, s.activation));
    drive_.set(d, s.activation);
    if (activation_.bound()) activation_.set(s.activation);
    if (urgent_.bound()) urgent_.set(s.urgent ? 1 : 0);
  }

 private:
  std::array<Input<double>, kMaxDrives> drives_{};
  int count_ = 0;
  std::array<double, kMaxDrives> weights_{};
  Output<double> drive_;
  Output<double> activation_;
  Output<std::int64_t> urgent_;
  motivation::DriveParams params_{};
};
void add_secondary_drive(Registry& registry) { registry.add_codelet<SecondaryDrive>(); }

}  // namespace mindgraph::codelets
