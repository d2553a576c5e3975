// reward.multi_drive: the reward of an agent with two to four drives (the paper's future work:
// "more needs and drives at once"), each drive with a CST-style priority and urgency threshold.
//
// For each drive i (ports drive, drive2, drive3, drive4, in this order):
//   r_i       = R1(D_i)                      the drive reward (docs/model.md section 6), per drive
//   deficit_i = max(0, -D_i)                 how far the need is below its homeostasis
//   urgent_i  = deficit_i >= urgency_threshold_i
//   w_i       = priority_i                   when no drive is urgent
// When at least one drive is urgent:
//   urgency: boost     w_i = priority_i * urgency_boost for the urgent drives, priority_i for
//                      the others (urgent drives weigh more)
//   urgency: dominate  w_i = priority_i for the urgent drives, 0 for the others (CST: an urgent
//                      drive takes over; the other drives do not count until it is relieved)
// Then
//   want = want_weight * sum_i w_i r_i,   like = like_weight * L (the optional liking input,
//   0 when unbound),   reward = want + like.
// want_weight and like_weight are modulable (a memory can feed them); 1 (the defaults) leaves
// the reward as it was without them, bit for bit.
// `dominant` (optional output) is the index (0-based, port order) of the drive with the largest
// deficit_i / urgency_threshold_i among the urgent ones, -1 when none is urgent.
#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "mindgraph/codelets/reward/reward.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class MultiDriveReward final : public Codelet {
 public:
  static constexpr int kMaxDrives = 4;
  static constexpr auto ports() {
    return port_list(
        input(&MultiDriveReward::drives_, 0, "drive", "the first drive D1 (energy)"),
        input(&MultiDriveReward::drives_, 1, "drive2", "the second drive D2"),
        input(&MultiDriveReward::drives_, 2, "drive3", "a third drive", optional),
        input(&MultiDriveReward::drives_, 3, "drive4", "a fourth drive", optional),
        input(&MultiDriveReward::liking_, "liking",
              "a hedonic value added to the reward (M2-style), optional", optional),
        output(&MultiDriveReward::reward_, "reward", "R = sum_i w_i R1(D_i) + L"),
        output(&MultiDriveReward::want_, "want", "the drive part sum_i w_i R1(D_i)", optional),
        output(&MultiDriveReward::like_, "like", "the liking part L (0 without a liking input)",
               optional),
        output(&MultiDriveReward::dominant_, "dominant",
               "index of the most urgent drive (largest deficit / threshold "
               "among the urgent ones), -1 when none is urgent",
               optional));
  }
  static Manifest manifest() {
    return Manifest("reward.multi_drive",
                    "Reward of several drives: sum_i w_i R1(D_i) (+ liking), w_i = priority_i, "
                    "boosted (urgency: boost, w_i = priority_i * urgency_boost) or alone "
                    "(urgency: dominate, the other w_i = 0) when deficit_i = max(0, -D_i) >= "
                    "urgency_threshold_i",
                    "reward")
        .ports(ports())
        .param_doubles("priority", std::vector<double>{},
                       "priority (weight) of each drive, in port order; [] = all 1", 0.0)
        .param_doubles("urgency_threshold", std::vector<double>{},
                       "deficit (homeostasis - level) at which each drive becomes urgent, in "
                       "port order; [] = no drive is ever urgent",
                       0.0)
        .param_choice("urgency", "dominate", {"dominate", "boost"},
                      "what an urgent drive does: dominate (the non-urgent drives weigh 0) or "
                      "boost (its priority is multiplied by urgency_boost)")
        .param_double("urgency_boost", 2.0,
                      "factor on the priority of an urgent drive "
                      "(urgency: boost)",
                      1.0)
        .param_double("want_weight", 1.0, "weight of the drive part")
        .modulable()
        .param_double("like_weight", 1.0, "weight of the liking part")
        .modulable();
  }

  explicit MultiDriveReward(const CodeletConfig& c)
      : dominate_(c.param<std::string>("urgency") == "dominate"),
        boost_(c.param<double>("urgency_boost")),
        want_weight_(c.param_source("want_weight")),
        like_weight_(c.param_source("like_weight")) {
    bind_ports(*this, c);
    count_ = compact_bound(drives_);  // drive, drive2, then those of drive3, drive4 bound
    const auto priority = c.param<std::vector<double>>("priority");
    const auto threshold = c.param<std::vector<double>>("urgency_threshold");
    check_length("priority", priority.size());
    check_length("urgency_threshold", threshold.size());
    for (int i = 0; i < count_; ++i) {
      priority_[i] = priority.empty() ? 1.0 : priority[i];
      has_threshold_[i] = !threshold.empty();
      threshold_[i] = threshold.empty() ? 0.0 : threshold[i];
    }
  }

  void proc() override {
    std::array<double, kMaxDrives> r{};
    std::array<bool, kMaxDrives> urgent{};
    bool any_urgent = false;
    int dominant = -1;
    double dominant_ratio = -1.0;
    for (int i = 0; i < count_; ++i) {
      const double d = *drives_[i];
      r[i] = motivation::r1(d);
      const double deficit = d < 0.0 ? -d : 0.0;
      urgent[i] = has_threshold_[i] && deficit >= threshold_[i];
      if (!urgent[i]) continue;
      any_urgent = true;
      // Threshold 0 makes a drive urgent whenever it is at or below homeostasis: rank by the
      // deficit itself then.
      const double ratio = threshold_[i] > 0.0 ? deficit / threshold_[i] : deficit;
      if (ratio > dominant_ratio) {
        dominant_ratio = ratio;
        dominant = i;
      }
    }
    double want = 0.0;
    for (int i = 0; i < count_; ++i) {
      double w = priority_[i];
      if (any_urgent) {
        if (urgent[i])
          w = dominate_ ? w : w * boost_;
        else if (dominate_)
          w = 0.0;
      }
      want += w * r[i];
    }
    want *= want_weight_.get();
    const double like = liking_.bound() ? like_weight_.get() * *liking_ : 0.0;
    reward_.set(want + like);
    if (want_.bound()) want_.set(want);
    if (like_.bound()) like_.set(like);
    if (dominant_.bound()) dominant_.set(dominant);
  }

 private:
  void check_length(const char* name, std::size_t n) const {
    if (n != 0 && n != static_cast<std::size_t>(count_))
      throw std::invalid_argument(std::string("params.") + name + " has " + std::to_string(n) +
                                  " values, but " + std::to_string(count_) +
                                  " drives are bound (drive, drive2" +
                                  (count_ > 2 ? ", drive3" : "") + (count_ > 3 ? ", drive4" : "") +
                                  "): give one value per drive, in port order, or []");
  }

  std::array<Input<double>, kMaxDrives> drives_{};
  int count_ = 0;
  Input<double> liking_;
  Output<double> reward_;
  Output<double> want_;
  Output<double> like_;
  Output<std::int64_t> dominant_;
  bool dominate_;
  double boost_;
  ParamSource want_weight_;
  ParamSource like_weight_;
  std::array<double, kMaxDrives> priority_{};
  std::array<double, kMaxDrives> threshold_{};
  std::array<bool, kMaxDrives> has_threshold_{};
};
void add_multi_drive_reward(Registry& registry) { registry.add_codelet<MultiDriveReward>(); }

}  // namespace mindgraph::codelets
