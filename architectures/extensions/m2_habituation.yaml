# M2 with learned liking (the paper's future work: "hedonic values that change with
# experience"): the fixed hedonic value L_j is replaced, by YAML alone, by liking.habituating.
# Each step in station j: liking = L_j h_j, then h_j <- h_j - 0.01 h_j (the pleasure wears off:
# about 1 % per step); every station the agent is not in recovers, h <- h + 0.002 (1 - h).
# The habituation factors start at 1 in each episode (reset: episode).
extends: ../m2.yaml
name: M2_HABITUATION
model: M2 + habituation
description: M2 whose liking habituates with exposure and recovers with absence

codelets:
  liking:                       # replaces M2's liking.station_pleasure
    type: liking.habituating
    group: liking
    params: {habituation: 0.01, recovery: 0.002, floor: 0.0, reset: episode}
    inputs: {percept: percept}
    outputs: {liking: liking}
