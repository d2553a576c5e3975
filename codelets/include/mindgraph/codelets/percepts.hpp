#pragma once
// Memory types that the grid codelets exchange: where the agent is, how far each station
// is, and what it perceives of them. Fixed-size plain data, so a cycle copies them without
// allocating; kMaxStations bounds a world's stations for these codelets.
#include <array>
#include <stdexcept>
#include <string>

#include "mindgraph/grid/linear_q.hpp"

namespace mindgraph::codelets {

constexpr int kMaxStations = 16;

/// Localisation sensor output.
struct GridPosition {
  int x = 0;
  int y = 0;
  friend bool operator==(const GridPosition&, const GridPosition&) = default;
};

/// Station detector output: the distance to each station (grid::distance_to, so "at the
/// station" counts as 0), in station order.
struct StationDistances {
  std::array<double, kMaxStations> distance{};
  int count = 0;
};

/// Station percepts P_A..P_D (spec section 4): which station the agent is in, which it can
/// see, the nearest one, its distance and direction.
struct StationPercept {
  int inside = -1;   // index of the station the agent is in, -1 outside
  int nearest = -1;  // first station with the strictly smallest distance
  double min_dist = 0;
  bool up = false, down = false, left = false, right = false;  // toward the nearest
  std::array<bool, kMaxStations> sees{};
  int count = 0;
};

/// The non-zero entries of a feature vector, ascending: learning.grid_features' optional
/// `support` output, which the action selection and the learner read with the features so
/// that neither scans the vector each cycle. Plain data of fixed size (no allocation).
struct FeatureSupport {
  static constexpr int kCapacity = 256;  // features; longer vectors leave `support` unbound
  std::array<int, kCapacity> index{};
  int count = 0;
};

/// The support as the kernels take it, after the checks that keep them inside a vector of
/// n features (a support made for another vector, or a damaged one, is an error).
inline grid::SupportView checked_support(const FeatureSupport& s, long n) {
  if (s.count < 0 || s.count > n || s.count > FeatureSupport::kCapacity ||
      (s.count > 0 && (s.index[0] < 0 || s.index[static_cast<std::size_t>(s.count - 1)] >= n)))
    throw std::logic_error("the feature support (" + std::to_string(s.count) +
                           " entries) does not fit a vector of " + std::to_string(n) +
                           " features: wire `support` from the codelet that writes `features`");
  return {s.index.data(), s.count};
}

/// Number of codelet types this library registered (calling it also makes sure the
/// shared library is loaded by programs that link it).
int builtin_codelet_count();

}  // namespace mindgraph::codelets
