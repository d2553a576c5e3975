# A fast M1 agent (EXP06: metabolism 3 per step) against a slow M2 agent (EXP10: 0.1 per
# step, liking too) in the "different" world: the same grid and stations, two bodies and two
# minds. Each station serves one agent at a time. The fast agent needs B's recharge far
# more often; the slow one prefers the pleasant stations (C, A).
name: MA_FAST_M1_SLOW_M2
description: fast M1 (EXP06) against slow M2 (EXP10), different world, capacity 1
agents:
  - {name: fast_m1, extends: ../experiments/exp06.yaml}
  - {name: slow_m2, extends: ../experiments/exp10.yaml}
interaction: {capacity: 1}
run:
  protocol: multi_agent
  episodes: 25000
  max_steps: 5000
  test_episodes: 50
  test_max_steps: 8000
  seed: 42
