#pragma once
// The rewards of the motivational model (spec section 5). Written once: the reward codelets
// and the fused benchmark loop call these.
namespace mindgraph::motivation {

/// R1(D1), M1's reward ("wanting", drive reduction): D1 when D1 < 0 (the punishment grows
/// with the deficit); 1 when 0 <= D1 < 1 (in homeostasis); -0.5 * D1 when D1 >= 1 (above:
/// discomfort at half weight).
inline double r1(double d1) {
  if (d1 < 0.0) return d1;
  if (d1 < 1.0) return 1.0;
  return -0.5 * d1;
}

/// R2 = R1(D1) + L, M2's reward: wanting plus the liking L of the station the agent is in.
inline double r2(double d1, double liking) { return r1(d1) + liking; }

}  // namespace mindgraph::motivation
