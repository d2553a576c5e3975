// learning.grid_features: the learner's state features (spec section 6), in the order that
// fixes the weight files: the drive(s), MinDist, Up/Down/Left/Right, See bits, one-hot Y,
// one-hot X. Each group can be switched off (the published M1 weights: no See bits, 46).
// The values equal grid::fill() for the same state, bit for bit (a test checks it).
#include <cmath>
#include <stdexcept>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::codelets {

class GridFeatures final : public Codelet {
 public:
  static constexpr int kMaxDrives = 4;
  static Manifest manifest() {
    return Manifest("learning.grid_features",
                    "State features: drives, MinDist, direction bits, See bits, one-hot Y, "
                    "one-hot X (selectable groups)",
                    "learning")
        .input<double>("drive", "the drive D1 (feature 1)")
        .input<double>("drive2", "a second drive (multi-drive agents)", false)
        .input<double>("drive3", "a third drive", false)
        .input<double>("drive4", "a fourth drive", false)
        .input<StationPercept>("percept", "the station percepts")
        .input<GridPosition>("position", "the agent's cell")
        .output<Vector>("features", "the feature vector f(s)")
        .param_choice("drive_mode", "signed", {"signed", "absolute", "off"},
                      "drive features: signed D (authors' code, default), |D| (paper's text), "
                      "or none")
        .param_bool("min_dist", true, "include MinDist")
        .param_bool("direction", true, "include the direction bits Up, Down, Left, Right")
        .param_bool("see", true, "include the See bits (one per station)")
        .param_bool("onehot_y", true, "include one-hot Y (one per row)")
        .param_bool("onehot_x", true, "include one-hot X (one per column)");
  }

  explicit GridFeatures(const CodeletConfig& c)
      : world_(&c.service<grid::GridWorldConfig>()),
        percept_(c.input<StationPercept>("percept")),
        position_(c.input<GridPosition>("position")),
        features_(c.output<Vector>("features")),
        min_dist_(c.param<bool>("min_dist")),
        direction_(c.param<bool>("direction")),
        see_(c.param<bool>("see")),
        onehot_y_(c.param<bool>("onehot_y")),
        onehot_x_(c.param<bool>("onehot_x")) {
    const std::string mode = c.param<std::string>("drive_mode");
    absolute_ = mode == "absolute";
    if (mode != "off") {
      drives_[drive_count_++] = c.input<double>("drive");
      for (const char* port : {"drive2", "drive3", "drive4"})
        if (c.bound(port)) drives_[drive_count_++] = c.input<double>(port);
    }
    size_ = drive_count_ + (min_dist_ ? 1 : 0) + (direction_ ? 4 : 0) +
            (see_ ? static_cast<int>(world_->stations.size()) : 0) +
            (onehot_y_ ? world_->height : 0) + (onehot_x_ ? world_->width : 0);
    features_.ref() = Vector::Zero(size_);
    features_.commit();
  }

  void proc() override {
    double* f = features_.ref().data();
    int i = 0;
    for (int d = 0; d < drive_count_; ++d) {
      const double v = *drives_[d];
      f[i++] = absolute_ ? std::fabs(v) : v;
    }
    const StationPercept& p = *percept_;
    if (min_dist_) f[i++] = p.min_dist;
    if (direction_) {
      f[i++] = p.up ? 1.0 : 0.0;
      f[i++] = p.down ? 1.0 : 0.0;
      f[i++] = p.left ? 1.0 : 0.0;
      f[i++] = p.right ? 1.0 : 0.0;
    }
    if (see_)
      for (int j = 0; j < p.count; ++j) f[i++] = p.sees[j] ? 1.0 : 0.0;
    const GridPosition& pos = *position_;
    if (onehot_y_) {
      for (int y = 0; y < world_->height; ++y) f[i + y] = 0.0;
      f[i + pos.y] = 1.0;
      i += world_->height;
    }
    if (onehot_x_) {
      for (int x = 0; x < world_->width; ++x) f[i + x] = 0.0;
      f[i + pos.x] = 1.0;
    }
    features_.commit();
  }

 private:
  const grid::GridWorldConfig* world_;
  std::array<Input<double>, kMaxDrives> drives_{};
  int drive_count_ = 0;
  Input<StationPercept> percept_;
  Input<GridPosition> position_;
  Output<Vector> features_;
  bool absolute_ = false;
  bool min_dist_, direction_, see_, onehot_y_, onehot_x_;
  int size_ = 0;
};
MINDGRAPH_REGISTER_CODELET(GridFeatures);

}  // namespace mindgraph::codelets
