# Addiction at a cost to homeostasis (issue 19 point 5; docs/extensions.md section 7):
# m2_addiction.yaml (M2, regular metabolism, liking sensitised to station A) in a world
# where the drug feeds nothing and food lies next to it, a choice between the two:
# - A, the drug: recharge 0 while the energy decays by 1 a step, so every step in A takes
#   the energy further from homeostasis (a drug has hedonic, not nutritional, value); its
#   own pleasure is 1 (EXP11 gives it 3), the least with D: before sensitisation a mild
#   pleasure. Sensitised (kappa -> 8), it gives 8 a step and every other place 7 less.
# - B, the food, moved from EXP11's [13, 4] to [7, 2], one empty cell right of A (each in
#   view from the other): recharge 4, pleasure 2, as in EXP11. (With B at [9, 2], three
#   cells away, the cost showed in fewer seeds: docs/extensions.md section 7.)
# - C and D where EXP11 has them (recharge 3 and 2, pleasure 4 and 1).
# A learner that is not sensitised has every reason to take B over A. Its control is
# m2_addiction_cost_control.yaml: the same file with sensitisation 0 (kappa stays 1:
# liking.station_pleasure).
extends: m2_addiction.yaml
name: M2_ADDICTION_COST
description: M2 sensitised to station A, a mild drug that feeds nothing, next to the food B
world:
  stations:
    - {name: A, corner: [4, 2], recharge: 0, pleasure: 1}
    - {name: B, corner: [7, 2], recharge: 4, pleasure: 2}
    - {name: C, corner: [2, 16], recharge: 3, pleasure: 4}
    - {name: D, corner: [15, 14], recharge: 2, pleasure: 1}
