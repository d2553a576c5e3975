#pragma once
// The learner's state features (docs/model.md section 7). The order is fixed, and it fixes the
// columns of the weight files:
//   1. the drives D1..Dn, one per need (docs/model.md's world: D1 only), signed or absolute
//   2. MinDist, the distance to the nearest station
//   3. Up, Down, Left, Right, the direction bits toward the nearest station
//   4. See<name> for each station, in station order (SeeA..SeeD)
//   5. one-hot Y: Y0..Y(height-1)
//   6. one-hot X: X0..X(width-1)
// Each group can be switched off; docs/model.md's world gives 50 features, 46 without See bits
// (the layout of the published M1 weights).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "mindgraph/grid/perception.hpp"
#include "mindgraph/grid/world.hpp"

namespace mindgraph::grid {

struct FeatureLayout {
  bool drive = true;
  bool absolute_drive = false;  // |D| instead of D (the paper's text); only when drive is on
  bool min_dist = true;
  bool direction = true;
  bool see = true;
  bool onehot_y = true;
  bool onehot_x = true;

  /// The number of features this layout gives in `cfg`.
  int size(const GridWorldConfig& cfg) const;
  /// Feature names in order: "D1", "MinDist", "Up", "Down", "Left", "Right", "SeeA", ...,
  /// "Y0".."Y19", "X0".."X19".
  std::vector<std::string> names(const GridWorldConfig& cfg) const;
  friend bool operator==(const FeatureLayout&, const FeatureLayout&) = default;
};

/// Writes the size(cfg) features of state `s` to out[0..size). Allocation-free.
void fill(const FeatureLayout& layout, const GridWorldConfig& cfg, const GridState& s, double* out);
/// The same values, the distances looked up in `table` (made from `cfg`), and the indices
/// of the non-zero ones written to nonzero[0..count), ascending (room for size(cfg)
/// indices); returns count. Allocation-free.
int fill(const FeatureLayout& layout, const GridWorldConfig& cfg, const GridState& s,
         const DistanceTable& table, double* out, int* nonzero);

/// The names, runs of numbered names shortened: "D1, MinDist, Up, Down, Left, Right, SeeA,
/// SeeB, SeeC, SeeD, Y0..Y19, X0..X19". For messages.
std::string describe(const FeatureLayout& layout, const GridWorldConfig& cfg);

/// Reads an architecture's `features:` value, either a mapping
///   {drive: signed|absolute|off (or true/false), min_dist: bool, direction: bool, see: bool,
///    onehot_y: bool, onehot_x: bool}   (absent keys keep their default, on / signed;
///    `drive_mode` is accepted for `drive`, the name the feature codelet's params use)
/// or a list of the groups that are on, in the fixed order:
///   [drive | absolute_drive, min_dist, direction, see, onehot_y, onehot_x].
/// A null or absent node gives the default (all groups, signed drive). Every problem is
/// collected, then thrown as one InputError naming file, line, column and YAML path.
FeatureLayout parse_feature_layout(const YAML::Node& node, const std::string& file_name,
                                   const std::string& yaml_path = "features");

/// The mapping form, every key written (for run.json).
YAML::Node to_yaml(const FeatureLayout& layout);

}  // namespace mindgraph::grid
