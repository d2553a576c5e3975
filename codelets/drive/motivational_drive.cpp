// drive.motivational: a drive of any world (CST's Drive and MotivationalCodelet): it reads a
// need's level from a double memory (a sensor of any world, or another drive: homeostasis 0)
// and knows the need's homeostatic level, so it needs no world. With priority, an urgency
// threshold and an emotional distortion E (an optional input: an appraisal's emotion, a mood)
// it computes, by the shared maths (motivation.hpp, docs/cst.md):
//   D = level - homeostasis, deficit = max(0, -D), f = max(0, 1 + distortion_gain E)
//   drive      = D f below homeostasis, D above       (the drive the learner sees)
//   a          = min(1, deficit f / scale)
//   urgent     = a >= urgency_threshold               (no threshold given: never)
//   activation = priority a (no threshold); priority a / 2, or priority (1/2 + a / 2) when
//                urgent (with one)
// The activation is the drive memory's evaluation and the codelet's own, so that a workspace
// (workspace.spotlight) or a goal codelet (goal.select) can compare drives by it. With the
// defaults (priority 1, no threshold, no distortion) the drive is the paper's D, bit for bit.
#include <fmt/format.h>

#include <cstdint>

#include "mindgraph/codelets/drive/motivation.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class MotivationalDrive final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&MotivationalDrive::level_, "level",
              "the need's level (any world's sensor; or a drive, with homeostasis 0)"),
        input(&MotivationalDrive::distortion_, "distortion",
              "the emotional distortion E (emotion.appraisal's emotion, emotion.distress, "
              "emotion.mood); unbound: E = 0",
              optional),
        output(&MotivationalDrive::drive_, "drive",
               "the drive D (D f below homeostasis), its evaluation the activation"),
        output(&MotivationalDrive::deficit_, "deficit", "the distorted deficit max(0, -drive)",
               optional),
        output(&MotivationalDrive::activation_, "activation", "the activation, in [0, priority]",
               optional),
        output(&MotivationalDrive::urgent_, "urgent",
               "1 while the drive is urgent (a >= urgency_threshold), else 0", optional));
  }
  static Manifest manifest() {
    return Manifest("drive.motivational",
                    "A drive of any world (CST's Drive): D = level - homeostasis with priority, "
                    "urgency threshold and emotional distortion; activation as evaluation",
                    "drive")
        .ports(ports())
        .param_double("homeostasis", 0.0,
                      "the need's homeostatic level (0 when the level read is a drive already)")
        .param_double("priority", 1.0, "the drive's priority (> 0; CST's priority)", 0.0)
        .param_double_optional("urgency_threshold",
                               "the normalised deficit a in [0, 1] at which the drive becomes "
                               "urgent; left out: never urgent",
                               0.0, 1.0)
        .param_double("scale", 1.0, "the deficit at which a reaches 1 (> 0)", 0.0)
        .param_double("distortion_gain", 1.0,
                      "the weight of the emotion E: f = max(0, 1 + distortion_gain E)");
  }
  explicit MotivationalDrive(const CodeletConfig& c) {
    bind_ports(*this, c);
    motivation::DriveParams p;
    p.priority = c.param<double>("priority");
    if (!(p.priority > 0.0))
      c.reject_param("priority", fmt::format("priority {} is not above 0", p.priority),
                     "a priority > 0 (CST's MotivationalCodelet refuses 0)");
    if (c.has("urgency_threshold")) p.urgency_threshold = c.param<double>("urgency_threshold");
    p.scale = c.param<double>("scale");
    if (!(p.scale > 0.0))
      c.reject_param("scale", fmt::format("scale {} is not above 0", p.scale),
                     "the deficit at which the activation is full, > 0");
    p.distortion_gain = c.param<double>("distortion_gain");
    core_ = motivation::DriveCore(c.param<double>("homeostasis"), p);
  }
  void proc() override {
    const motivation::DriveState s =
        core_.evaluate(*level_, distortion_.bound() ? *distortion_ : 0.0);
    set_activation(std::min(1.0, s.activation));
    drive_.set(s.drive, s.activation);
    if (deficit_.bound()) deficit_.set(s.deficit);
    if (activation_.bound()) activation_.set(s.activation);
    if (urgent_.bound()) urgent_.set(s.urgent ? 1 : 0);
  }

 private:
  Input<double> level_;
  Input<double> distortion_;
  Output<double> drive_;
  Output<double> deficit_;
  Output<double> activation_;
  Output<std::int64_t> urgent_;
  motivation::DriveCore core_;
};
void add_motivational_drive(Registry& registry) { registry.add_codelet<MotivationalDrive>(); }

}  // namespace mindgraph::codelets
