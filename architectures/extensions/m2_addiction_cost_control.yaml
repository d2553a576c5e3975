# The control of m2_addiction_cost.yaml: the same architecture and world (A gives no
# energy), with sensitisation 0, so kappa stays 1 and the liking is M2's fixed
# liking.station_pleasure (withdrawal x (kappa - 1) is then 0 everywhere).
extends: m2_addiction_cost.yaml
name: M2_ADDICTION_COST_CONTROL
model: M2
description: control of M2_ADDICTION_COST, no sensitisation (kappa 1), A gives no energy
codelets:
  liking:
    params: {sensitisation: 0}
