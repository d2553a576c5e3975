#pragma once
// The motivational part of the model (docs/model.md sections 5 and 6): the drive D1 that a need
// gives rise to, the drive reward R1 (M1, "wanting") and the hedonic value L_j (M2's
// "liking"). M2's reward is R2 = r1(drive) + liking.
#include "mindgraph/grid/world.hpp"

namespace mindgraph::grid {

/// D1 = level - homeostasis: negative below the homeostatic level, positive above.
inline double drive(double level, double homeostasis) { return level - homeostasis; }

/// R1(D1): D1 when D1 < 0 (the punishment grows with the deficit); 1 when 0 <= D1 < 1 (in
/// homeostasis); -0.5 * D1 when D1 >= 1 (above: discomfort at half weight).
inline double r1(double d1) {
  if (d1 < 0.0) return d1;
  if (d1 < 1.0) return 1.0;
  return -0.5 * d1;
}

/// L_j: the pleasure of the station the agent is in (index as GridState::station), 0
/// outside. Liking is unrelated to need satisfaction, so a closed station still has it.
inline double liking(const GridWorldConfig& cfg, int station) {
  return station >= 0 ? cfg.stations[station].pleasure : 0.0;
}

}  // namespace mindgraph::grid
