// learning.rbf_features: radial-basis features over any vector (an observation), for the
// linear Q learner off the grid. The vector's box [low, high] is covered by a grid of
// `centers` Gaussian bumps per dimension; feature k is the product over dimensions of
// exp(-((x_d - c_d) / (width * spacing_d))^2 / 2), so nearby states share features and the
// learner generalises between them. With `bias`, a constant 1 comes last.
#include <fmt/format.h>

#include <cmath>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class RbfFeatures final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(
        input(&RbfFeatures::in_, "vector", "the values to encode (sensing.observation's)"),
        output(&RbfFeatures::out_, "features", "centers^dimensions features (+1 with bias)"));
  }
  static Manifest manifest() {
    return Manifest("learning.rbf_features",
                    "Radial-basis features over any vector (a grid of Gaussian bumps over "
                    "the box [low, high])",
                    "learning")
        .ports(ports())
        .param_doubles("low", std::nullopt, "the box's lower corner, one value per dimension")
        .param_doubles("high", std::nullopt, "the box's upper corner, one value per dimension")
        .param_int("centers", 5, "bumps per dimension (evenly spaced, the ends included)", 2, 64)
        .param_double("width", 1.0, "a bump's standard deviation, in center spacings", 1e-3, 100.0)
        .param_bool("bias", true, "append a constant feature 1");
  }
  explicit RbfFeatures(const CodeletConfig& c) {
    bind_ports(*this, c);
    low_ = c.param<std::vector<double>>("low");
    high_ = c.param<std::vector<double>>("high");
    const auto d = static_cast<std::size_t>(in_->size());
    if (low_.size() != d)
      c.reject_param("low", fmt::format("{} values for a vector of {} entries", low_.size(), d),
                     fmt::format("{} values (one per entry of '{}')", d, in_.memory().name()));
    if (high_.size() != d)
      c.reject_param("high", fmt::format("{} values for a vector of {} entries", high_.size(), d),
                     fmt::format("{} values (one per entry of '{}')", d, in_.memory().name()));
    for (std::size_t i = 0; i < d; ++i)
      if (!(high_[i] > low_[i]))
        c.reject_param(
            "high", fmt::format("high[{}] = {} is not above low[{}] = {}", i, high_[i], i, low_[i]),
            "high above low in every dimension");
    centers_ = c.param<int>("centers");
    double count = 1;
    for (std::size_t i = 0; i < d; ++i) count *= centers_;
    if (count > 100000)
      c.reject_param("centers",
                     fmt::format("{} bumps per dimension over {} dimensions make {:.0f} "
                                 "features",
                                 centers_, d, count),
                     "at most 100000 features (fewer centers, or fewer dimensions)");
    width_ = c.param<double>("width");
    bias_ = c.param<bool>("bias");
    bumps_.resize(d * static_cast<std::size_t>(centers_));
    const auto n = static_cast<Eigen::Index>(count) + (bias_ ? 1 : 0);
    out_.ref() = Vector::Zero(n);
    out_.commit();
  }
  void proc() override {
    const Vector& x = *in_;
    const auto d = low_.size();
    const auto m = static_cast<std::size_t>(centers_);
    // Per dimension, the m bumps' values; then their products over the grid of centers.
    for (std::size_t i = 0; i < d; ++i) {
      const double spacing = (high_[i] - low_[i]) / static_cast<double>(m - 1);
      const double sigma = width_ * spacing;
      for (std::size_t k = 0; k < m; ++k) {
        const double z =
            (x[static_cast<Eigen::Index>(i)] - (low_[i] + spacing * static_cast<double>(k))) /
            sigma;
        bumps_[i * m + k] = std::exp(-0.5 * z * z);
      }
    }
    Vector& f = out_.ref();
    const Eigen::Index grid = f.size() - (bias_ ? 1 : 0);
    for (Eigen::Index j = 0; j < grid; ++j) {
      double v = 1.0;
      auto rest = static_cast<std::size_t>(j);
      for (std::size_t i = 0; i < d; ++i) {
        v *= bumps_[i * m + rest % m];
        rest /= m;
      }
      f[j] = v;
    }
    if (bias_) f[grid] = 1.0;
    out_.commit();
  }

 private:
  Input<Vector> in_;
  Output<Vector> out_;
  std::vector<double> low_, high_;
  int centers_ = 5;
  double width_ = 1.0;
  bool bias_ = true;
  std::vector<double> bumps_;  // dimensions x centers, sized once
};
void add_rbf_features(Registry& registry) { registry.add_codelet<RbfFeatures>(); }

}  // namespace mindgraph::codelets
