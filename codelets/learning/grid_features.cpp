// learning.grid_features: the learner's state features (docs/model.md section 7), in the order that
// fixes the weight files: the drive(s), MinDist, Up/Down/Left/Right, See bits, one-hot Y,
// one-hot X. Each group can be switched off (the published M1 weights: no See bits, 46).
// The values are learning::write_features() of its inputs (codelets/learning/features.hpp,
// the one definition, which the fused benchmark loop calls too).
#include <stdexcept>
#include <vector>

#include "mindgraph/codelets/learning/features.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class GridFeatures final : public Codelet {
 public:
  static constexpr int kMaxDrives = 4;
  static constexpr auto ports() {
    return port_list(
        input(&GridFeatures::drives_, 0, "drive", "the drive D1 (feature 1)"),
        input(&GridFeatures::drives_, 1, "drive2", "a second drive (multi-drive agents)", optional),
        input(&GridFeatures::drives_, 2, "drive3", "a third drive", optional),
        input(&GridFeatures::drives_, 3, "drive4", "a fourth drive", optional),
        input(&GridFeatures::percept_, "percept", "the station percepts"),
        input(&GridFeatures::position_, "position", "the agent's cell"),
        output(&GridFeatures::features_, "features", "the feature vector f(s)"),
        output(&GridFeatures::support_, "support",
               "the indices of the non-zero features (for the selection and "
               "the learner, which then need not scan the vector)",
               optional));
  }
  static Manifest manifest() {
    return Manifest("learning.grid_features",
                    "State features: drives, MinDist, direction bits, See bits, one-hot Y, "
                    "one-hot X (selectable groups)",
                    "learning")
        .needs<grid::GridWorldConfig>("grid world")
        .ports(ports())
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
      : world_(&c.service<grid::GridWorldConfig>()), layout_(learning::feature_layout(c)) {
    bind_ports(*this, c);
    // drive, then those of drive2..drive4 that are bound; none without drive features.
    if (layout_.drive) drive_count_ = compact_bound(drives_);
    size_ = layout_.size(drive_count_, static_cast<int>(world_->stations.size()), world_->width,
                         world_->height);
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
  void load_state(std::istream& /*in*/) override { hot_ = {}; }

  void proc() override {
    const GridPosition& pos = *position_;
    const int k = learning::write_features(
        layout_, world_->width, world_->height, [&](int d) { return *drives_[d]; }, drive_count_,
        *percept_, pos.x, pos.y, features_.ref().data(), support_index_, hot_);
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
  learning::FeatureLayout layout_;  // from the parameters, as learning::feature_layout reads them
  int size_ = 0;
  // Where the indices go: the support memory when bound, else a scratch array (the unbound
  // case never reads them; the same code keeps one path).
  std::vector<int> scratch_;
  int* support_index_ = nullptr;
  learning::HotCells hot_;  // where the last write put the one-hot 1s
};
void add_grid_features(Registry& registry) { registry.add_codelet<GridFeatures>(); }

}  // namespace mindgraph::codelets
