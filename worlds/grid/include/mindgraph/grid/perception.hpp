#pragma once
// What the agent perceives of the grid world (docs/model.md section 4, as in the authors' code):
// the station it is in, the distances to the stations, the nearest one and its direction,
// and which stations it can see. Inline and allocation-free: called every cycle.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mindgraph/grid/world.hpp"

namespace mindgraph::grid {

/// True when (x, y) is one of the station's cells.
inline bool inside(const Station& s, int x, int y) {
  return x >= s.x0 && x < s.x0 + s.width && y >= s.y0 && y < s.y0 + s.height;
}

/// The index of the first station whose block holds (x, y); -1 outside every station.
inline int station_at(const GridWorldConfig& cfg, int x, int y) {
  const int n = static_cast<int>(cfg.stations.size());
  for (int j = 0; j < n; ++j) {
    if (inside(cfg.stations[j], x, y)) return j;
  }
  return -1;
}

/// The distance from cell (x, y) to the station's centre (x0 + (width-1)/2, y0 +
/// (height-1)/2), which is docs/model.md's (x0 + 0.5, y0 + 0.5) for 2 x 2 blocks. It counts as 0
/// (the agent is at the station) when it is below 1 (Euclidean) or at most 1 (Manhattan), the
/// model's rule, and on every cell of the block. For the model's 2 x 2 blocks both say the same
/// (exactly the block's four cells); the second only matters for blocks of 3 or more cells a
/// side, whose corners are farther than 1 from the centre. All values are exact in doubles.
inline double distance_to(const GridWorldConfig& cfg, const Station& s, int x, int y) {
  if (inside(s, x, y)) return 0.0;
  const double dx = x - (s.x0 + (s.width - 1) / 2.0);
  const double dy = y - (s.y0 + (s.height - 1) / 2.0);
  if (cfg.distance == GridWorldConfig::Distance::Manhattan) {
    const double d = std::fabs(dx) + std::fabs(dy);
    return d <= 1.0 ? 0.0 : d;
  }
  const double d = std::sqrt(dx * dx + dy * dy);
  return d < 1.0 ? 0.0 : d;
}

/// distance_to() of every cell to every station, computed once when the world is known:
/// the distances do not change during a run (a closed station is still seen), so
/// perception per cycle is one lookup. The values are distance_to()'s own bits. Worlds
/// with more than kMaxEntries cell-station pairs are not tabled: at() then computes.
class DistanceTable {
 public:
  static constexpr std::size_t kMaxEntries = std::size_t{1} << 20;  // 8 MiB of doubles

  explicit DistanceTable(const GridWorldConfig& cfg)
      : cfg_(&cfg), stations_(static_cast<int>(cfg.stations.size())) {
    const std::size_t entries = static_cast<std::size_t>(cfg.width) *
                                static_cast<std::size_t>(cfg.height) *
                                static_cast<std::size_t>(stations_);
    if (entries > kMaxEntries) return;
    table_.resize(entries);
    for (int x = 0; x < cfg.width; ++x)
      for (int y = 0; y < cfg.height; ++y)
        for (int j = 0; j < stations_; ++j)
          table_[offset(x, y) + static_cast<std::size_t>(j)] =
              distance_to(cfg, cfg.stations[j], x, y);
  }

  int stations() const { return stations_; }
  bool tabled() const { return !table_.empty() || stations_ == 0; }

  /// The distance from (x, y), a cell of the world, to station j.
  double distance(int x, int y, int j) const {
    if (table_.empty()) return distance_to(*cfg_, cfg_->stations[j], x, y);
    return table_[offset(x, y) + static_cast<std::size_t>(j)];
  }

  /// Writes the distance from (x, y) to each station to out[j].
  void at(int x, int y, double* out) const {
    if (table_.empty()) {
      for (int j = 0; j < stations_; ++j) out[j] = distance_to(*cfg_, cfg_->stations[j], x, y);
      return;
    }
    // A cell's distances are contiguous: one copy, the offset computed once (the loop over
    // distance() recomputed it, and tested the table, per station, every cycle).
    const double* row = table_.data() + offset(x, y);
    std::copy(row, row + stations_, out);
  }

 private:
  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(x) * static_cast<std::size_t>(cfg_->height) +
            static_cast<std::size_t>(y)) *
           static_cast<std::size_t>(stations_);
  }
  const GridWorldConfig* cfg_;
  int stations_;
  std::vector<double> table_;
};

/// station_at() of every cell, computed once when the world is known (the stations do not
/// move during a run), so "which station is the agent in" is one lookup per cycle instead of
/// a pass over the stations. Cells outside the world, and worlds too large to table, fall
/// back to station_at() itself, so at() is station_at() everywhere.
class StationMap {
 public:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 22;  // 8 MiB of int16

  explicit StationMap(const GridWorldConfig& cfg) : cfg_(&cfg) {
    const std::size_t cells =
        static_cast<std::size_t>(cfg.width) * static_cast<std::size_t>(cfg.height);
    // int16 holds every station index a world can have here (the loaders bound them far
    // lower); more stations than that are not tabled.
    if (cells > kMaxCells || cfg.stations.size() > 32767) return;
    table_.resize(cells);
    for (int x = 0; x < cfg.width; ++x)
      for (int y = 0; y < cfg.height; ++y)
        table_[offset(x, y)] = static_cast<std::int16_t>(station_at(cfg, x, y));
  }

  bool tabled() const { return !table_.empty(); }

  /// The index of the first station whose block holds (x, y); -1 outside every station.
  int at(int x, int y) const {
    // One unsigned compare per axis also rejects negative coordinates.
    if (!table_.empty() && static_cast<unsigned>(x) < static_cast<unsigned>(cfg_->width) &&
        static_cast<unsigned>(y) < static_cast<unsigned>(cfg_->height)) [[likely]]
      return table_[offset(x, y)];
    return station_at(*cfg_, x, y);
  }

 private:
  std::size_t offset(int x, int y) const {
    return static_cast<std::size_t>(x) * static_cast<std::size_t>(cfg_->height) +
           static_cast<std::size_t>(y);
  }
  const GridWorldConfig* cfg_;
  std::vector<std::int16_t> table_;
};

struct NearestStation {
  int index;        // -1 when the world has no station
  double distance;  // +infinity when the world has no station
};

/// The nearest of n stations, distance(j) giving station j's: the first one, in station
/// order, with a strictly smaller distance (ties go to the earlier station). The one rule
/// behind nearest_station() and nearest_of().
template <class Distance>
NearestStation nearest_by(int n, Distance&& distance) {
  NearestStation best{-1, std::numeric_limits<double>::infinity()};
  for (int j = 0; j < n; ++j) {
    const double d = distance(j);
    if (d < best.distance) best = {j, d};
  }
  return best;
}

/// The nearest station to cell (x, y).
inline NearestStation nearest_station(const GridWorldConfig& cfg, int x, int y) {
  return nearest_by(static_cast<int>(cfg.stations.size()),
                    [&](int j) { return distance_to(cfg, cfg.stations[j], x, y); });
}

/// The same rule, from the distances to each station, in station order.
inline NearestStation nearest_of(const double* distance, int n) {
  return nearest_by(n, [&](int j) { return distance[j]; });
}

/// Which way to move toward a station. Named after the move, so `right` means the station
/// lies at larger x. Inside the station's columns (rows) the left/right (up/down) bits are 0.
struct DirectionBits {
  bool up = false;
  bool down = false;
  bool left = false;
  bool right = false;
  friend bool operator==(const DirectionBits&, const DirectionBits&) = default;
};

/// docs/model.md's bits for a block (y0, x0): right = x < x0; left = x > x0 + width - 1;
/// up = y < y0; down = y > y0 + height - 1.
inline DirectionBits direction_to(const Station& s, int x, int y) {
  return DirectionBits{y<s.y0, y> s.y0 + s.height - 1, x > s.x0 + s.width - 1, x < s.x0};
}

/// A station is seen when its distance (as distance_to gives it) is <= the field of view.
inline bool sees(const GridWorldConfig& cfg, double distance) {
  return distance <= cfg.field_of_view;
}

}  // namespace mindgraph::grid
