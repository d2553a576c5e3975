// goal.select: the current goal (CST's GoalCodelet): which drive to serve. Up to eight drives
// (double memories whose evaluation is the drive's activation, as drive.motivational and
// drive.secondary write them; an urgent drive's activation is at least priority / 2) compete:
//   best = the drive of highest activation (ties: the first, port order)
//   goal = best, unless the current goal's activation + hysteresis >= best's (then it stays)
//   goal = -1 when best's activation < min_activation (no drive worth serving)
// `goal` is an int memory (the drive's port index: drive is 0, drive2 is 1, ...), recordable;
// `goal_state` (optional) is a vector with 1 at the goal's place among the bound drives and
// `activation` (optional) the goal's activation. The goal is -1 at each episode start.
#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <stdexcept>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::codelets {

class GoalSelect final : public Codelet {
 public:
  static constexpr int kMaxDrives = 8;
  static constexpr auto ports() {
    return port_list(
        input(&GoalSelect::drives_, 0, "drive", "a drive (its evaluation is its activation)",
              optional),
        input(&GoalSelect::drives_, 1, "drive2", "a second drive", optional),
        input(&GoalSelect::drives_, 2, "drive3", "a third drive", optional),
        input(&GoalSelect::drives_, 3, "drive4", "a fourth drive", optional),
        input(&GoalSelect::drives_, 4, "drive5", "a fifth drive", optional),
        input(&GoalSelect::drives_, 5, "drive6", "a sixth drive", optional),
        input(&GoalSelect::drives_, 6, "drive7", "a seventh drive", optional),
        input(&GoalSelect::drives_, 7, "drive8", "an eighth drive", optional),
        output(&GoalSelect::goal_, "goal",
               "the drive to serve: its port index (drive is 0, drive2 is 1, ...), -1 for none"),
        output(&GoalSelect::activation_, "activation", "the goal's activation (0 for none)",
               optional),
        output(&GoalSelect::state_, "goal_state",
               "1 at the goal's place among the bound drives (port order), 0 elsewhere", optional));
  }
  static Manifest manifest() {
    return Manifest("goal.select",
                    "The current goal (CST's GoalCodelet): the drive of highest activation "
                    "(urgent drives first), with hysteresis; an int memory, recordable",
                    "goal")
        .ports(ports())
        .param_double("hysteresis", 0.0,
                      "the current goal stays unless another drive's activation exceeds its "
                      "own by more than this (>= 0)",
                      0.0)
        .param_double("min_activation", 0.0,
                      "below this best activation there is no goal (-1); 0: always a goal");
  }
  explicit GoalSelect(const CodeletConfig& c)
      : hysteresis_(c.param<double>("hysteresis")),
        min_activation_(c.param<double>("min_activation")) {
    bind_ports(*this, c);
    for (int i = 0; i < kMaxDrives; ++i)
      if (drives_[static_cast<std::size_t>(i)].bound()) port_of_[count_++] = i;
    count_ = compact_bound(drives_);
    if (count_ == 0)
      throw std::invalid_argument(
          "a goal codelet with no drives: bind at least one of drive, drive2, ... drive8 to a "
          "drive's memory (drive.motivational's or drive.secondary's output)");
    if (state_.bound()) state_.ref().setZero(count_);  // once: no per-run allocation
  }
  void on_episode_begin() override {
    current_ = -1;
    publish(0.0);
  }
  void proc() override {
    int best = 0;
    double best_a = drives_[0].memory().evaluation();
    for (int i = 1; i < count_; ++i) {
      const double a = drives_[static_cast<std::size_t>(i)].memory().evaluation();
      if (a > best_a) {
        best = i;
        best_a = a;
      }
    }
    if (best_a < min_activation_) {
      current_ = -1;
      publish(0.0);
      return;
    }
    if (current_ >= 0 && current_ != best) {
      const double kept = drives_[static_cast<std::size_t>(current_)].memory().evaluation();
      if (kept + hysteresis_ >= best_a && kept >= min_activation_) {
        publish(kept);
        return;
      }
    }
    current_ = best;
    publish(best_a);
  }
  void save_state(std::ostream& out) const override { state_io::put(out, current_); }
  void load_state(std::istream& in) override { state_io::get(in, current_); }

 private:
  void publish(double activation) {
    goal_.set(current_ < 0 ? -1 : port_of_[static_cast<std::size_t>(current_)]);
    if (activation_.bound()) activation_.set(activation);
    if (state_.bound()) {
      Vector& v = state_.ref();
      v.setZero();
      if (current_ >= 0) v[current_] = 1.0;
      state_.commit();
    }
  }

  std::array<Input<double>, kMaxDrives> drives_{};
  std::array<std::int64_t, kMaxDrives> port_of_{};
  int count_ = 0;
  Output<std::int64_t> goal_;
  Output<double> activation_;
  Output<Vector> state_;
  double hysteresis_;
  double min_activation_;
  int current_ = -1;
};
void add_goal(Registry& registry) { registry.add_codelet<GoalSelect>(); }

}  // namespace mindgraph::codelets
