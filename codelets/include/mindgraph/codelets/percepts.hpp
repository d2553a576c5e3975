#pragma once
// Memory types that the grid codelets exchange: where the agent is, how far each station
// is, and what it perceives of them. Fixed-size plain data, so a cycle copies them without
// allocating; kMaxStations bounds a world's stations for these codelets.
#include <array>
#include <limits>
#include <stdexcept>
#include <string>

#include "mindgraph/codelets/learning/linear_q.hpp"
#include "mindgraph/grid/perception.hpp"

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

/// Station percepts P_A..P_D (docs/model.md section 4): which station the agent is in, which it can
/// see, the nearest one, its distance and direction.
struct StationPercept {
  int inside = -1;   // index of the station the agent is in, -1 outside
  int nearest = -1;  // first station with the strictly smallest distance
  double min_dist = 0;
  bool up = false, down = false, left = false, right = false;  // toward the nearest
  std::array<bool, kMaxStations> sees{};
  int count = 0;
};

/// Fills the station percepts of an agent at p (perception.stations and
/// perception.need_stations): inside (looked up in `stations`, the world's StationMap), See
/// bits, and the nearest station (first strictly smaller distance) among those
/// `candidate(j)` accepts, with its distance and direction.
template <class Candidate>
void fill_station_percept(const grid::GridWorldConfig& world, const grid::StationMap& stations,
                          const GridPosition& p, const StationDistances& d, Candidate candidate,
                          StationPercept& out) {
  out.count = d.count;
  out.inside = stations.at(p.x, p.y);
  out.nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < d.count; ++j) {
    const double dj = d.distance[static_cast<std::size_t>(j)];
    out.sees[static_cast<std::size_t>(j)] = grid::sees(world, dj);
    if (candidate(j) && dj < best) {
      best = dj;
      out.nearest = j;
    }
  }
  out.min_dist = out.nearest >= 0 ? best : 0.0;
  grid::DirectionBits bits{};
  if (out.nearest >= 0)
    bits = grid::direction_to(world.stations[static_cast<std::size_t>(out.nearest)], p.x, p.y);
  out.up = bits.up;
  out.down = bits.down;
  out.left = bits.left;
  out.right = bits.right;
}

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
inline learning::SupportView checked_support(const FeatureSupport& s, long n) {
  if (s.count < 0 || s.count > n || s.count > FeatureSupport::kCapacity ||
      (s.count > 0 && (s.index[0] < 0 || s.index[static_cast<std::size_t>(s.count - 1)] >= n)))
    throw std::logic_error("the feature support (" + std::to_string(s.count) +
                           " entries) does not fit a vector of " + std::to_string(n) +
                           " features: wire `support` from the codelet that writes `features`");
  return {s.index.data(), s.count};
}

}  // namespace mindgraph::codelets
