#pragma once
// M2's liking (docs/model.md section 6): the fixed hedonic value L_j of a station. Written once:
// liking.station_pleasure and the fused benchmark loop call it.
#include "mindgraph/grid/world.hpp"

namespace mindgraph::motivation {

/// L_j: the pleasure of the station the agent is in (index as GridState::station), times
/// `scale`; 0 outside. Liking is unrelated to need satisfaction, so a closed station still
/// has it.
inline double liking(const grid::GridWorldConfig& cfg, int station, double scale = 1.0) {
  const double l = station >= 0 ? cfg.stations[static_cast<std::size_t>(station)].pleasure : 0.0;
  return scale == 1.0 ? l : scale * l;  // the common case skips the multiply
}

}  // namespace mindgraph::motivation
