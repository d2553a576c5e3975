# Competition for the best station only: two M1 agents (EXP05, "different" world); A, C and
# D serve any number of agents, B (recharge 4) serves one at a time. Who takes B?
name: MA_BEST_STATION_B
description: two M1 agents (EXP05); only station B is exclusive (serves one agent)
agents:
  - {name: a, extends: ../experiments/exp05.yaml}
  - {name: b, extends: ../experiments/exp05.yaml}
interaction: {capacity: 0, stations: {B: 1}}
run:
  protocol: multi_agent
  episodes: 25000
  max_steps: 5000
  test_episodes: 50
  test_max_steps: 8000
  seed: 42
