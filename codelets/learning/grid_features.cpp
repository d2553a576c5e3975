// learning.grid_features: the learner's state features (docs/model.md section 7), in the order that
// fixes the weight files: the drive(s), MinDist, Up/Down/Left/Right, See bits, one-hot Y,
// one-hot X. Each group can be switched off (the published M1 weights: no See bits, 46).
// The values equal grid::fill() for the same state, bit for bit (a test checks it).
#include <cmath>
#include <stdexcept>
#include <vector>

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
        .output<FeatureSupport>("support",
                                "the indices of the non-zero features (for the selection and "
                                "the learner, which then need not scan the vector)",
                                false)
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
        support_(c.output<FeatureSupport>("support")),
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
    if (support_.bound() && size_ > FeatureSupport::kCapacity)
      throw std::invalid_argument(
          "the 'support' output holds at most " + std::to_string(FeatureSupport::kCapacity) +
          " features, this "
          "layout has " +
          std::to_string(size_) + ": leave 'support' unbound (the readers then scan)");
    features_.ref() = Vector::Zero(size_);
    features_.commit();
    if (support_.bound()) {
      support_.ref() = FeatureSupport{};
      support_.commit();
      support_index_ = support_.ref().index.data();
    } else {
      scratch_.resize(static_cast<std::size_t>(size_));
      support_index_ = scratch_.data();
    }
  }

  // The one-hot blocks are cleared at the last hot cell only, so the codelet must know
  // where that was. A restored checkpoint brings back the memory but not this knowledge:
  // clear the whole blocks once (nothing to save).
  void load_state(std::istream& /*in*/) override { last_y_ = last_x_ = -1; }

  void proc() override {
    double* f = features_.ref().data();
    // The support is built with the values: each index is written, and the count moves on
    // past a non-zero value (no branch on the values).
    int* nz = support_index_;
    int k = 0;
    const auto put = [&](int i, double v) {
      f[i] = v;
      nz[k] = i;
      k += v != 0.0 ? 1 : 0;
    };
    // The bits (direction, See) change as the agent moves: converted, not branched on.
    const auto put_bit = [&](int i, bool b) {
      f[i] = static_cast<double>(b);
      nz[k] = i;
      k += static_cast<int>(b);
    };
    int i = 0;
    for (int d = 0; d < drive_count_; ++d, ++i) {
      const double v = *drives_[d];
      put(i, absolute_ ? std::fabs(v) : v);
    }
    const StationPercept& p = *percept_;
    if (min_dist_) put(i++, p.min_dist);
    if (direction_) {
      put_bit(i++, p.up);
      put_bit(i++, p.down);
      put_bit(i++, p.left);
      put_bit(i++, p.right);
    }
    if (see_)
      for (int j = 0; j < p.count; ++j) put_bit(i++, p.sees[j]);
    const GridPosition& pos = *position_;
    if (onehot_y_) {
      move_hot(f + i, world_->height, last_y_, pos.y);
      nz[k++] = i + pos.y;
      i += world_->height;
    }
    if (onehot_x_) {
      move_hot(f + i, world_->width, last_x_, pos.x);
      nz[k++] = i + pos.x;
    }
    features_.commit();
    if (support_.bound()) {
      support_.ref().count = k;
      support_.commit();
    }
  }

 private:
  const grid::GridWorldConfig* world_;
  std::array<Input<double>, kMaxDrives> drives_{};
  int drive_count_ = 0;
  Input<StationPercept> percept_;
  Input<GridPosition> position_;
  Output<Vector> features_;
  Output<FeatureSupport> support_;
  bool absolute_ = false;
  bool min_dist_, direction_, see_, onehot_y_, onehot_x_;
  int size_ = 0;
  // Where the indices go: the support memory when bound, else a scratch array (the unbound
  // case never reads them; the same code keeps one path).
  std::vector<int> scratch_;
  int* support_index_ = nullptr;
  int last_y_ = -1, last_x_ = -1;  // the hot cells of the last write; -1: unknown

  /// Moves the 1 of a one-hot block from `last` to `hot`; clears the block when `last` is
  /// unknown.
  static void move_hot(double* block, int n, int& last, int hot) {
    if (last < 0) {
      for (int j = 0; j < n; ++j) block[j] = 0.0;
    } else {
      block[last] = 0.0;
    }
    block[hot] = 1.0;
    last = hot;
  }
};
MINDGRAPH_REGISTER_CODELET(GridFeatures);

}  // namespace mindgraph::codelets
