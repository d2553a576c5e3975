#pragma once
// The `world:` mapping of an architecture file. Its keys are the grid world type's manifest
// (grid_world_manifest(); docs/worlds.md is generated from it by `mindgraph worlds
// --markdown`): the framework checks a section against it (check_world_section) and
// build_grid_world makes the GridWorldConfig from the checked values, adding the problems
// that need several keys to see. All problems of one read are reported together, each
// naming the file, line, column and YAML path (e.g. world.stations[2].corner), what was
// found and what was expected.
#include <yaml-cpp/yaml.h>

#include <string>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/world_manifest.hpp"

namespace mindgraph::grid {

/// The grid world's keys, services and docs (the world type "grid" carries it).
const WorldManifest& grid_world_manifest();

/// The world from a section checked against grid_world_manifest(): the keys applied in
/// their order (size; needs; energy; metabolism; the stations or the preset; recharge;
/// pleasure; the rest), with the checks across keys (stations inside the grid, disjoint,
/// with distinct names and a need the world has; a need's max > min, its homeostasis and
/// initial range within them; one form of the size) added to `problems`. A section that
/// is not a mapping gives the reference world.
GridWorldConfig build_grid_world(const WorldRecord& checked, Diagnostics& problems);

/// check_world_section + build_grid_world on the `world:` mapping (the node itself, not the
/// whole file), throwing InputError with every problem in file order. A null or undefined
/// node gives the reference world: "same" stations, regular metabolism.
GridWorldConfig parse_grid_world(const YAML::Node& world, const std::string& file_name);

/// The resolved form of a world (every key written, stations listed), for run.json. Reading
/// it back with parse_grid_world gives an equal config.
YAML::Node to_yaml(const GridWorldConfig& cfg);

/// The first `count` entries of a fixed-size array (a need level per need, a distance per
/// station) as a YAML sequence: the memory types' YAML forms (grid_state here, the
/// codelet library's percepts) show only the entries in use.
template <class Array>
YAML::Node yaml_first(const Array& values, int count) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (int i = 0; i < count && i < static_cast<int>(values.size()); ++i)
    seq.push_back(values[static_cast<std::size_t>(i)]);
  return seq;
}

/// The grid world's docs (world_doc.cpp): the manifest's one-paragraph doc and the
/// Markdown sections the catalogue includes after the keys (coordinates, the reference
/// worlds, dynamics, perception, features, weight files, the learner's arithmetic).
std::string grid_world_doc();
std::string grid_world_notes();

}  // namespace mindgraph::grid
