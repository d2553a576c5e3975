// learning.concat_features: the learner's features followed by a block of extra features
// (e.g. perception.agents' block in a shared world), with the support of the whole
// vector, so that an M1/M2 learner and selection take other agents into account without a
// new feature codelet. The base layout (and a weight file's first columns) is unchanged:
// the block's columns come after it.
#include <stdexcept>
#include <string>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class ConcatFeatures final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&ConcatFeatures::base_, "base", "the base features (e.g. learning.grid_features')"),
        input(&ConcatFeatures::base_support_, "base_support", "the base features' support",
              optional),
        input(&ConcatFeatures::block_, "block",
              "the extra features, appended (e.g. perception.agents')"),
        output(&ConcatFeatures::features_, "features", "base then block"),
        output(&ConcatFeatures::support_, "support", "the indices of the non-zero features",
               optional));
  }
  static Manifest manifest() {
    return Manifest("learning.concat_features",
                    "Features = the base features followed by a block (both vectors), with "
                    "the support of the whole (for the selection and the learner)",
                    "learning")
        .ports(ports());
  }
  explicit ConcatFeatures(const CodeletConfig& c) {
    bind_ports(*this, c);
    // The learner sizes its weights from this vector when it is built: the codelets
    // writing `base` and `block` must be declared (built) before this one.
    base_size_ = static_cast<int>(base_->size());
    block_size_ = static_cast<int>(block_->size());
    if (base_size_ == 0 || block_size_ == 0)
      throw std::invalid_argument(
          "'base' has " + std::to_string(base_size_) + " features and 'block' " +
          std::to_string(block_size_) +
          " when this codelet is built: declare the codelets that write them before it");
    const int size = base_size_ + block_size_;
    if (support_.bound() && size > FeatureSupport::kCapacity)
      throw std::invalid_argument("the 'support' output holds at most " +
                                  std::to_string(FeatureSupport::kCapacity) + " features, " +
                                  "base and block have " + std::to_string(size) +
                                  ": leave 'support' unbound");
    features_.ref() = Vector::Zero(size);
    features_.commit();
  }

  void proc() override {
    const Vector& base = *base_;
    const Vector& block = *block_;
    if (base.size() != base_size_ || block.size() != block_size_)
      throw std::logic_error("the base features or the block changed size since the start");
    Vector& f = features_.ref();
    f.head(base_size_) = base;
    f.tail(block_size_) = block;
    features_.commit();
    if (!support_.bound()) return;
    FeatureSupport& s = support_.ref();
    int k = 0;
    if (base_support_.bound()) {
      const FeatureSupport& b = *base_support_;
      const learning::SupportView view = checked_support(b, base_size_);
      for (int i = 0; i < view.count; ++i) s.index[static_cast<std::size_t>(k++)] = view.index[i];
    } else {
      for (int i = 0; i < base_size_; ++i)
        if (base[i] != 0) s.index[static_cast<std::size_t>(k++)] = i;
    }
    for (int i = 0; i < block_size_; ++i)
      if (block[i] != 0) s.index[static_cast<std::size_t>(k++)] = base_size_ + i;
    s.count = k;
    support_.commit();
  }

 private:
  Input<Vector> base_;
  Input<FeatureSupport> base_support_;
  Input<Vector> block_;
  Output<Vector> features_;
  Output<FeatureSupport> support_;
  int base_size_ = 0;
  int block_size_ = 0;
};
void add_concat_features(Registry& registry) { registry.add_codelet<ConcatFeatures>(); }

}  // namespace mindgraph::codelets
