#pragma once
// The drive maths of the motivational subsystem (docs/cst.md, "The motivational subsystem"),
// world-free: a drive reads a need's level (a number) and knows its homeostatic level. Written
// once: the paper's grid drives (drive.homeostatic, drive.need, drive.world_need), the general
// drive (drive.motivational), the secondary drive (drive.secondary) and the fused benchmark
// loop call these.
//
//   D          = level - homeostasis                    Hull's drive, the paper's D1 = S_b - 30
//   deficit    = max(0, -D)
//   f          = max(0, 1 + distortion_gain E)          E: an emotion or mood (0: none)
//   D'         = D f  when D < 0, else D                the drive as distorted by E (output)
//   a          = min(1, deficit f / scale)              the normalised (distorted) deficit
//   urgent     = a >= urgency_threshold                 (no threshold: never)
//   activation = priority a                             without a threshold
//              = priority (a / 2)         not urgent    with one (CST's MotivationalCodelet
//              = priority (1/2 + a / 2)   urgent         halves; urgent is at least 1/2)
//
// The paper's drive is priority 1, no urgency threshold, no distortion (E = 0, f = 1): then
// D' = D bit for bit (D f = D * 1 and -(-D) are exact), which is what the grid drives output
// (DriveCore::value computes only that part).
#include <algorithm>
#include <limits>

namespace mindgraph::motivation {

/// D = level - homeostasis: negative below the homeostatic level, positive above (docs/model.md's
/// survival drive D1 = S_b - 30).
inline double drive(double level, double homeostasis) { return level - homeostasis; }

/// No urgency threshold: the drive is never urgent.
inline constexpr double kNoUrgency = std::numeric_limits<double>::infinity();

/// A drive's constants. The defaults are the paper's drive.
struct DriveParams {
  double priority = 1.0;                  // > 0 (CST's priority)
  double urgency_threshold = kNoUrgency;  // in [0, 1], or kNoUrgency
  double scale = 1.0;                     // > 0: the deficit at which a reaches 1
  double distortion_gain = 1.0;           // the weight of the emotion E in f
};

/// A drive's state in one cycle.
struct DriveState {
  double drive = 0.0;       // D' (D when undistorted)
  double deficit = 0.0;     // max(0, -D'), the distorted deficit
  double activation = 0.0;  // in [0, priority]
  bool urgent = false;
};

/// The activation and urgency of a normalised deficit a in [0, 1] (the formulas above).
inline DriveState urgency(double a, const DriveParams& p) {
  DriveState s;
  if (p.urgency_threshold == kNoUrgency) {
    s.activation = p.priority * a;
  } else {
    s.urgent = a >= p.urgency_threshold;
    s.activation = p.priority * (s.urgent ? 0.5 + 0.5 * a : 0.5 * a);
  }
  return s;
}

/// A drive of a need: its homeostatic level and constants. value() is the paper's D (all the
/// grid drives output); evaluate() the whole state with the distortion E.
class DriveCore {
 public:
  DriveCore() = default;
  explicit DriveCore(double homeostasis, DriveParams params = {})
      : homeostasis_(homeostasis), params_(params) {}
  double homeostasis() const { return homeostasis_; }
  const DriveParams& params() const { return params_; }

  /// The undistorted drive D = level - homeostasis.
  double value(double level) const { return drive(level, homeostasis_); }

  /// D', its deficit, activation and urgency, E the distortion (0: none).
  DriveState evaluate(double level, double distortion = 0.0) const {
    const double d = value(level);
    const double f = std::max(0.0, 1.0 + params_.distortion_gain * distortion);
    const double deficit = d < 0.0 ? -d * f : 0.0;
    DriveState s = urgency(std::min(1.0, deficit / params_.scale), params_);
    s.drive = d < 0.0 ? -deficit : d;
    s.deficit = deficit;
    return s;
  }

 private:
  double homeostasis_ = 0.0;
  DriveParams params_{};
};

}  // namespace mindgraph::motivation
