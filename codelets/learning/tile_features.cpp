// learning.tile_features: tile coding (CMAC) of continuous percepts for the linear Q
// learner: binary features, few of them non-zero, so that the learner generalises between
// nearby states and a step costs the number of tilings, not the number of features.
//
//   vector    tiled jointly: `tilings` grids over the box [low, high], each dimension d cut
//             into tiles[d] tiles (one more when tilings > 1), tiling t shifted by t / tilings
//             of a tile; one feature per tile of each tiling (its conjunctions: the state
//             "hungry, food ahead, near" has a feature of its own);
//   vector2.. optional (vector2, vector3, vector4): more vectors of the same size, each tiled
//             the same way into a block of its own (one block per need: food and energy,
//             water and hydration);
//   separate  optional: each entry tiled on its own into `separate_tiles` tiles over
//             [separate_low, separate_high] (proximity rays: one feature per ray and band);
//   bias      a constant 1 last.
//
// Values outside the box count in its edge tiles. Features are 1 (active) or 0; `support`
// (optional) lists the active ones, ascending, for the selection and the learner.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class TileFeatures final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&TileFeatures::in_, 0, "vector", "the values tiled jointly"),
        input(&TileFeatures::in_, 1, "vector2", "a second vector of the same size, its own block",
              optional),
        input(&TileFeatures::in_, 2, "vector3", "a third", optional),
        input(&TileFeatures::in_, 3, "vector4", "a fourth", optional),
        input(&TileFeatures::separate_, "separate", "values tiled one by one", optional),
        output(&TileFeatures::out_, "features", "the binary tile features"),
        output(&TileFeatures::support_, "support", "the indices of the active features", optional));
  }
  static Manifest manifest() {
    return Manifest("learning.tile_features",
                    "Tile coding (CMAC) of continuous values: shifted grids over a box, one "
                    "binary feature per tile, few active",
                    "learning")
        .ports(ports())
        .param_doubles("low", std::vector<double>{0.0},
                       "the box's lower corner: one value per entry of `vector`, or one for all")
        .param_doubles("high", std::vector<double>{1.0},
                       "the box's upper corner: one value per entry, or one for all")
        .param_ints("tiles", std::vector<std::int64_t>{4},
                    "tiles per dimension (1 to 64): one value per entry, or one for all")
        .param_int("tilings", 1, "how many shifted grids", 1, 32)
        .param_int("separate_tiles", 4, "tiles of each entry of `separate`", 1, 64)
        .param_double("separate_low", 0.0, "the lower end of each `separate` entry's range")
        .param_double("separate_high", 1.0, "the upper end of each `separate` entry's range")
        .param_bool("bias", true, "append a constant feature 1");
  }
  explicit TileFeatures(const CodeletConfig& c) {
    bind_ports(*this, c);
    groups_ = compact_bound(in_);
    const auto d = static_cast<std::size_t>(in_[0]->size());
    for (int g = 1; g < groups_; ++g)
      if (static_cast<std::size_t>(in_[g]->size()) != d)
        throw std::invalid_argument(fmt::format(
            "'vector{}' has {} entries and 'vector' {}: every tiled vector has the same size",
            g + 1, in_[g]->size(), d));
    if (d == 0)
      throw std::invalid_argument(
          "'vector' has no entries when this codelet is built: declare "
          "the codelet that writes it before this one");
    auto spread = [&](const char* name, auto values) {
      if (values.size() == 1) values.assign(d, values[0]);
      if (values.size() != d)
        c.reject_param(
            name, fmt::format("{} values for a vector of {} entries", values.size(), d),
            fmt::format("1 or {} values (one per entry of '{}')", d, in_[0].memory().name()));
      return values;
    };
    low_ = spread("low", c.param<std::vector<double>>("low"));
    high_ = spread("high", c.param<std::vector<double>>("high"));
    const auto tiles = spread("tiles", c.param<std::vector<std::int64_t>>("tiles"));
    tilings_ = c.param<int>("tilings");
    double per_tiling = 1;
    for (std::size_t i = 0; i < d; ++i) {
      if (!(high_[i] > low_[i]))
        c.reject_param(
            "high", fmt::format("high[{}] = {} is not above low[{}] = {}", i, high_[i], i, low_[i]),
            "high above low in every dimension");
      if (tiles[i] < 1 || tiles[i] > 64)
        c.reject_param("tiles", fmt::format("tiles[{}] = {}", i, tiles[i]), "1 to 64 tiles");
      scale_.push_back(static_cast<double>(tiles[i]) / (high_[i] - low_[i]));
      cells_.push_back(static_cast<int>(tiles[i]) + (tilings_ > 1 ? 1 : 0));
      per_tiling *= cells_.back();
    }
    if (per_tiling * tilings_ > 1e6)
      c.reject_param("tiles",
                     fmt::format("{} tilings of {:.0f} tiles make {:.0f} features", tilings_,
                                 per_tiling, per_tiling * tilings_),
                     "at most 1000000 features (fewer tiles or dimensions)");
    per_tiling_ = static_cast<Eigen::Index>(per_tiling);
    sep_tiles_ = c.param<int>("separate_tiles");
    sep_low_ = c.param<double>("separate_low");
    sep_high_ = c.param<double>("separate_high");
    if (!(sep_high_ > sep_low_))
      c.reject_param("separate_high",
                     fmt::format("{} is not above separate_low {}", sep_high_, sep_low_),
                     "separate_high above separate_low");
    sep_count_ = separate_.bound() ? separate_->size() : 0;
    bias_ = c.param<bool>("bias");
    const Eigen::Index n =
        per_tiling_ * tilings_ * groups_ + sep_count_ * sep_tiles_ + (bias_ ? 1 : 0);
    active_ = tilings_ * groups_ + static_cast<int>(sep_count_) + (bias_ ? 1 : 0);
    if (support_.bound() && active_ > FeatureSupport::kCapacity)
      c.reject_param("tilings",
                     fmt::format("{} active features; the 'support' output holds at most {}",
                                 active_, FeatureSupport::kCapacity),
                     "fewer tilings or separate entries, or leave 'support' unbound");
    out_.ref() = Vector::Zero(n);
    out_.commit();
    index_.assign(static_cast<std::size_t>(active_), 0);
    if (support_.bound()) {
      support_.ref() = FeatureSupport{};
      support_.commit();
    }
  }
  void proc() override {
    Vector& f = out_.ref();
    // The active indices go straight into the support when it is bound (else index_); the
    // last cycle's are still there, to clear first.
    int* idx = support_.bound() ? support_.ref().index.data() : index_.data();
    for (int i = 0; i < active_; ++i) f[idx[i]] = 0.0;
    int k = 0;
    const std::size_t dims = low_.size();
    for (int g = 0; g < groups_; ++g) {
      const Vector& x = *in_[g];
      if (static_cast<std::size_t>(x.size()) != dims)
        throw std::logic_error("learning.tile_features: an input changed size since the start");
      const Eigen::Index block = per_tiling_ * tilings_ * g;
      for (int t = 0; t < tilings_; ++t) {
        const double shift = static_cast<double>(t) / static_cast<double>(tilings_);
        Eigen::Index cell = 0, stride = 1;
        for (std::size_t i = 0; i < dims; ++i) {
          // u in tiles: (x - low) * tiles / (high - low), x clamped into the box.
          const double u =
              (std::clamp(x[static_cast<Eigen::Index>(i)], low_[i], high_[i]) - low_[i]) *
              scale_[i];
          const int j = std::min(cells_[i] - 1, static_cast<int>(u + shift));
          cell += stride * j;
          stride *= cells_[i];
        }
        idx[k++] = static_cast<int>(block + per_tiling_ * t + cell);
      }
    }
    if (separate_.bound() && separate_->size() != sep_count_)
      throw std::logic_error("learning.tile_features: an input changed size since the start");
    const Eigen::Index base = per_tiling_ * tilings_ * groups_;
    for (Eigen::Index e = 0; e < sep_count_; ++e) {
      const double u =
          (std::clamp((*separate_)[e], sep_low_, sep_high_) - sep_low_) / (sep_high_ - sep_low_);
      const int j = std::min(sep_tiles_ - 1, static_cast<int>(u * sep_tiles_));
      idx[k++] = static_cast<int>(base + e * sep_tiles_ + j);
    }
    if (bias_) idx[k++] = static_cast<int>(f.size() - 1);
    for (int i = 0; i < active_; ++i) f[idx[i]] = 1.0;
    out_.commit();
    if (support_.bound()) {
      support_.ref().count = active_;
      support_.commit();
    }
  }

 private:
  std::array<Input<Vector>, 4> in_{};
  int groups_ = 1;
  Input<Vector> separate_;
  Output<Vector> out_;
  Output<FeatureSupport> support_;
  std::vector<double> low_, high_;
  std::vector<int> cells_;
  std::vector<double> scale_;  // tiles per unit of each dimension
  std::vector<int> index_;     // the active features, ascending
  Eigen::Index per_tiling_ = 1, sep_count_ = 0;
  int tilings_ = 1, sep_tiles_ = 4, active_ = 0;
  double sep_low_ = 0, sep_high_ = 1;
  bool bias_ = true;
};
void add_tile_features(Registry& registry) { registry.add_codelet<TileFeatures>(); }

}  // namespace mindgraph::codelets
