# Two identical M1 agents (EXP05: regular metabolism, "different" world, recharge A 1, B 4,
# C 3, D 2) in one world (docs/multi-agent.md). Every station serves one agent at a time:
# the first one there keeps it, the other gets no recharge until it leaves. Do the two
# learn to share B, or does one of them settle for C?
name: MA_TWO_M1
description: two M1 agents (EXP05), different world, stations serve one agent at a time
agents:
  - {name: a, extends: ../experiments/exp05.yaml}
  - {name: b, extends: ../experiments/exp05.yaml}
interaction: {capacity: 1}
run:
  protocol: multi_agent
  episodes: 25000
  max_steps: 5000
  test_episodes: 50
  test_max_steps: 8000
  seed: 42
