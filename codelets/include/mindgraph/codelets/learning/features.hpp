#pragma once
// The learner's state features f(s) (docs/model.md section 7). The order is fixed, and it fixes the
// columns of the weight files:
//   1. the drives D1..Dn, one per drive input (docs/model.md's world: D1 only), signed or absolute
//   2. MinDist, the distance to the nearest station
//   3. Up, Down, Left, Right, the direction bits toward the nearest station
//   4. See<name> for each station, in station order (SeeA..SeeD)
//   5. one-hot Y: Y0..Y(height-1)
//   6. one-hot X: X0..X(width-1)
// Each group can be switched off; docs/model.md's world gives 50 features, 46 without See bits
// (the layout of the published M1 weights).
//
// Written once: write_features() is the definition; learning.grid_features calls it on its
// inputs every cycle and the fused benchmark loop on the same values, computed by the same
// perception (codelets/percepts.hpp) and drive (drive/drive.hpp) functions.
#include <cmath>
#include <string>
#include <vector>

#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/grid/world.hpp"

namespace mindgraph::learning {

struct FeatureLayout {
  bool drive = true;
  bool absolute_drive = false;  // |D| instead of D (the paper's text); only when drive is on
  bool min_dist = true;
  bool direction = true;
  bool see = true;
  bool onehot_y = true;
  bool onehot_x = true;

  /// The number of features with `drives` drive inputs (used when the group is on) in a
  /// world of `stations` stations and width x height cells.
  int size(int drives, int stations, int width, int height) const {
    return (drive ? drives : 0) + (min_dist ? 1 : 0) + (direction ? 4 : 0) + (see ? stations : 0) +
           (onehot_y ? height : 0) + (onehot_x ? width : 0);
  }
  /// The same with one drive per need of `cfg`.
  int size(const grid::GridWorldConfig& cfg) const;
  /// Feature names in order: "D1", "MinDist", "Up", "Down", "Left", "Right", "SeeA", ...,
  /// "Y0".."Y19", "X0".."X19" (one drive per need of `cfg`).
  std::vector<std::string> names(const grid::GridWorldConfig& cfg) const;
  friend bool operator==(const FeatureLayout&, const FeatureLayout&) = default;
};

/// The layout that learning.grid_features' parameters give (drive_mode, min_dist,
/// direction, see, onehot_y, onehot_x). `Params` is anything with param<T>(name): the
/// CodeletConfig the codelet is built from, or the CodeletNode that keeps its resolved
/// parameters afterwards (mind.hpp), so that the codelet and its readers agree by
/// construction.
template <class Params>
FeatureLayout feature_layout(const Params& p) {
  FeatureLayout l;
  const std::string mode = p.template param<std::string>("drive_mode");
  l.drive = mode != "off";
  l.absolute_drive = mode == "absolute";
  l.min_dist = p.template param<bool>("min_dist");
  l.direction = p.template param<bool>("direction");
  l.see = p.template param<bool>("see");
  l.onehot_y = p.template param<bool>("onehot_y");
  l.onehot_x = p.template param<bool>("onehot_x");
  return l;
}

/// The names, runs of numbered names shortened: "D1, MinDist, Up, Down, Left, Right, SeeA,
/// SeeB, SeeC, SeeD, Y0..Y19, X0..X19". For messages.
std::string describe(const FeatureLayout& layout, const grid::GridWorldConfig& cfg);

/// Where the 1s of a buffer's one-hot blocks are: write_features() moves them instead of
/// clearing the blocks. -1: unknown (a fresh or restored buffer), the block is cleared.
struct HotCells {
  int y = -1;
  int x = -1;
};

/// f(s), the one definition: writes the features of the state that `drive` (drive(d) is
/// the value of drive d, 0 <= d < drive_count; not called when the drive group is off), the
/// station percept `p` and the cell (x, y) describe, in a world of width x height, to f
/// (size() entries), and the indices of its non-zero entries to nonzero[], ascending (room
/// for size() indices); returns their count. `hot` is f's own: where its one-hot 1s were.
/// Allocation-free and branch-free on the values (the pattern changes every step).
template <class Drive>
inline int write_features(const FeatureLayout& l, int width, int height, Drive&& drive,
                          int drive_count, const codelets::StationPercept& p, int x, int y,
                          double* f, int* nz, HotCells& hot) {
  // The support is built with the values: each index is written, and the count moves on
  // past a non-zero value (no branch on the values).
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
  // Moves the 1 of a one-hot block from `last` to `at`; clears the block when `last` is
  // unknown.
  const auto move_hot = [](double* block, int n, int& last, int at) {
    if (last < 0) {
      for (int j = 0; j < n; ++j) block[j] = 0.0;
    } else {
      block[last] = 0.0;
    }
    block[at] = 1.0;
    last = at;
  };
  int i = 0;
  if (l.drive) {
    for (int d = 0; d < drive_count; ++d, ++i) {
      const double v = drive(d);
      put(i, l.absolute_drive ? std::fabs(v) : v);
    }
  }
  if (l.min_dist) put(i++, p.min_dist);
  if (l.direction) {
    put_bit(i++, p.up);
    put_bit(i++, p.down);
    put_bit(i++, p.left);
    put_bit(i++, p.right);
  }
  if (l.see)
    for (int j = 0; j < p.count; ++j) put_bit(i++, p.sees[static_cast<std::size_t>(j)]);
  if (l.onehot_y) {
    move_hot(f + i, height, hot.y, y);
    nz[k++] = i + y;
    i += height;
  }
  if (l.onehot_x) {
    move_hot(f + i, width, hot.x, x);
    nz[k++] = i + x;
  }
  return k;
}

/// f(s) of a world state, as the composed graph computes it from the same state: the
/// drives of every need (motivation::drive with the need's homeostasis), the station
/// percept (codelets::fill_station_percept over the distances in `table` and the stations
/// of `stations`), then write_features(). For the fused loop and the tests; `f` has
/// layout.size(cfg) entries, `nonzero` as much room. Allocation-free.
int fill(const FeatureLayout& layout, const grid::GridWorldConfig& cfg,
         const grid::StationMap& stations, const grid::DistanceTable& table,
         const grid::GridState& s, double* f, int* nonzero, HotCells& hot);
/// The same for one state, without tables or support (tests, messages). Allocates.
std::vector<double> features_of(const FeatureLayout& layout, const grid::GridWorldConfig& cfg,
                                const grid::GridState& s);

}  // namespace mindgraph::learning
