// attention.combined: a combined feature map (CST's CFM, for scalar saliences): the
// saliences of several attention codelets' contents (their memories' evaluations, as
// attention.bottom_up and attention.top_down write them) weighed into one,
//   salience = clamp(sum_i w_i s_i / sum_i w_i, 0, 1)
// over the bound inputs. The content forwarded is the first input's value (the signal the
// maps attend to), with the combined salience as its evaluation, so a workspace
// (workspace.spotlight) lets the combined map compete; the codelet's activation is the
// salience, as for the other attention codelets. CST's CFM sums feature maps cell by cell
// with weights; here every map is one cell.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class CombinedAttention final : public Codelet {
 public:
  static constexpr int kMaxMaps = 4;

  static constexpr auto ports() {
    return port_list(
        input(&CombinedAttention::maps_, 0, "map",
              "an attention codelet's content; its evaluation is that map's salience"),
        input(&CombinedAttention::maps_, 1, "map2", "a second map", optional),
        input(&CombinedAttention::maps_, 2, "map3", "a third map", optional),
        input(&CombinedAttention::maps_, 3, "map4", "a fourth map", optional),
        output(&CombinedAttention::content_, "content",
               "the first map's value as a candidate content, its evaluation the combined "
               "salience"),
        output(&CombinedAttention::salience_, "salience", "the combined salience, in [0, 1]",
               optional));
  }
  static Manifest manifest() {
    return Manifest("attention.combined",
                    "Combined feature map (CST's CFM): the weighted mean of several attention "
                    "contents' saliences, clamped to [0, 1], as the evaluation of a candidate "
                    "content for a workspace",
                    "attention")
        .ports(ports())
        .param_double("weight", 1.0, "weight of `map`", 0.0)
        .modulable()
        .param_double("weight2", 1.0, "weight of `map2`", 0.0)
        .modulable()
        .param_double("weight3", 1.0, "weight of `map3`", 0.0)
        .modulable()
        .param_double("weight4", 1.0, "weight of `map4`", 0.0)
        .modulable();
  }

  explicit CombinedAttention(const CodeletConfig& c) {
    bind_ports(*this, c);
    static constexpr std::array<const char*, kMaxMaps> names{"weight", "weight2", "weight3",
                                                             "weight4"};
    // The weights follow their maps when compact_bound() moves the bound ones forward.
    for (int i = 0; i < kMaxMaps; ++i)
      if (maps_[static_cast<std::size_t>(i)].bound())
        weights_[static_cast<std::size_t>(count_++)] =
            c.param_source(names[static_cast<std::size_t>(i)]);
    compact_bound(maps_);
  }

  void proc() override {
    double sum = 0.0;
    double total = 0.0;
    for (int i = 0; i < count_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double w = weights_[k].get();
      sum += w * maps_[k].memory().evaluation();
      total += w;
    }
    // All weights 0 (a modulating memory can set them so): no salience at all.
    const double raw = total > 0.0 ? sum / total : 0.0;
    const double s = std::isnan(raw) ? raw : std::clamp(raw, 0.0, 1.0);  // NaN: activation fails
    set_activation(s);
    content_.set(*maps_[0], s);
    if (salience_.bound()) salience_.set(s);
  }

 private:
  std::array<Input<double>, kMaxMaps> maps_;
  Output<double> content_;
  Output<double> salience_;
  std::array<ParamSource, kMaxMaps> weights_;
  int count_ = 0;
};
void add_combined(Registry& registry) { registry.add_codelet<CombinedAttention>(); }

}  // namespace mindgraph::codelets
