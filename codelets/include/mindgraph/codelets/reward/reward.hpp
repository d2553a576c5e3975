#pragma once
// The rewards of the motivational model (docs/model.md section 6). Written once: the reward
// codelets and the fused benchmark loop call these.
namespace mindgraph::motivation {

/// R1(D1), M1's reward ("wanting", drive reduction): D1 when D1 < 0 (the punishment grows
/// with the deficit); 1 when 0 <= D1 < 1 (in homeostasis); -0.5 * D1 when D1 >= 1 (above:
/// discomfort at half weight).
inline double r1(double d1) {
  if (d1 < 0.0) return d1;
  if (d1 < 1.0) return 1.0;
  return -0.5 * d1;
}

/// M2's reward in its two parts, each with its weight (reward.drive_plus_liking's
/// want_weight and like_weight): want = want_weight R1(D1), like = like_weight L. Weights 1
/// (the defaults) are the model's R2 bit for bit (1 * x is x).
struct R2Parts {
  double want;
  double like;
  double reward() const { return want + like; }
};
inline R2Parts r2_parts(double d1, double liking, double want_weight = 1.0,
                        double like_weight = 1.0) {
  return {want_weight * r1(d1), like_weight * liking};
}

/// R2 = R1(D1) + L, M2's reward: wanting plus the liking L of the station the agent is in
/// (weighted as r2_parts).
inline double r2(double d1, double liking, double want_weight = 1.0, double like_weight = 1.0) {
  return r2_parts(d1, liking, want_weight, like_weight).reward();
}

}  // namespace mindgraph::motivation
