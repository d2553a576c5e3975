# Addiction at a cost to homeostasis (issue 19 point 5; docs/extensions.md section 7):
# m2_addiction.yaml (M2, regular metabolism, "different" world, liking sensitised to
# station A) in a world where the drug feeds nothing: A's recharge is 0 while the energy
# decays by 1 a step, so every step spent in A takes the energy further from homeostasis
# (a drug has hedonic, not nutritional, value), and A's own pleasure is 1 (with D the
# least pleasant; EXP11 gives it 3): before sensitisation the drug is a mild pleasure
# that feeds nothing. The other stations are EXP11's (recharge B 4, C 3, D 2; pleasure
# B 2, C 4, D 1), so a learner that is not sensitised has every reason to prefer C (the
# most pleasant, and it feeds). Sensitised (kappa -> 8), A gives 8 a step and C 4 - 7.
# Its control is m2_addiction_cost_control.yaml: the same file with sensitisation 0
# (kappa stays 1: liking.station_pleasure).
extends: m2_addiction.yaml
name: M2_ADDICTION_COST
description: M2 sensitised to station A, a mild drug station that gives no energy (recharge 0)
world: {recharge: [0, 4, 3, 2], pleasure: [1, 2, 4, 1]}
