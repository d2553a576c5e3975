#pragma once
// The `world:` mapping of an architecture file (docs/worlds.md lists every key). All
// problems of one read are collected and thrown together as one InputError; each names the
// file, line, column and YAML path (e.g. world.stations[2].corner), what was found and what
// was expected.
#include <yaml-cpp/yaml.h>

#include <string>

#include "mindgraph/grid/world.hpp"

namespace mindgraph::grid {

/// Reads the `world:` mapping (the node itself, not the whole file). A null or undefined
/// node gives the reference world: "same" stations, regular metabolism. Keys:
///   type: grid                          optional (the world registry dispatches on it)
///   size: [w, h] | width, height        grid size, default 20 x 20
///   metabolism: slow|regular|fast|<n>   the first need's decay per step (default regular)
///   energy: {max, min, homeostasis, initial: [lo, hi]}   the first need
///   needs: [{name, max, min, homeostasis, decay, initial}, ...]   1..kMaxNeeds needs
///   preset: same|different              docs/model.md's stations (default "same")
///   stations: [{name, corner: [x0, y0], size: [w, h], recharge, pleasure, need,
///               closed: [{from, to, period}]}]   corner is x first, then y; replaces
///                                       the preset's stations when both are given
///   recharge: [..], pleasure: [..]      per-station values in station order
///   field_of_view (6), distance: euclidean|manhattan, slip_probability (0), name
GridWorldConfig parse_grid_world(const YAML::Node& world, const std::string& file_name);

/// The resolved form of a world (every key written, stations listed), for run.json. Reading
/// it back with parse_grid_world gives an equal config.
YAML::Node to_yaml(const GridWorldConfig& cfg);

}  // namespace mindgraph::grid
