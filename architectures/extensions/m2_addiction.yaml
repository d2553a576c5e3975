# Addiction (issue 19; docs/extensions.md section 7): EXP11 (M2, regular metabolism,
# "different" world) whose liking sensitises to one station, the "drug": A, the most
# pleasant of the stations that serve the agent worst (recharge 1, which only offsets the
# decay of 1 a step; B gives 4). liking.sensitising: in A, liking = 3 kappa, and kappa grows
# by 0.005 (8 - kappa) a step there (incentive sensitisation, Robinson & Berridge 1993; the
# reward multiplied by a growing factor as in Zhang et al. 2009); everywhere else liking is
# L_k - (kappa - 1) (withdrawal). kappa never resets: sensitisation lasts the whole run.
extends: ../experiments/exp11.yaml
name: M2_ADDICTION
model: M2 + sensitisation
description: M2 (EXP11) whose liking of station A sensitises with use, with withdrawal elsewhere

memories:
  kappa: double

codelets:
  liking:                       # replaces M2's liking.station_pleasure
    type: liking.sensitising
    group: liking
    params: {drug: A, sensitisation: 0.005, kappa_max: 8, withdrawal: 1, recovery: 0,
             reset: never}
    inputs: {percept: percept}
    outputs: {liking: liking, kappa: kappa}
