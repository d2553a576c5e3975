# Two M1 agents that perceive each other (m1_social.yaml: the paper's features plus another
# agent's direction and which stations in view are held by others) in the "different"
# world, every station serving one agent at a time.
name: MA_TWO_M1_SOCIAL
description: two M1 agents with the perception of other agents, different world, capacity 1
agents:
  - {name: a, extends: m1_social.yaml}
  - {name: b, extends: m1_social.yaml}
interaction: {capacity: 1}
run:
  protocol: multi_agent
  episodes: 25000
  max_steps: 5000
  test_episodes: 50
  test_max_steps: 8000
  seed: 42
