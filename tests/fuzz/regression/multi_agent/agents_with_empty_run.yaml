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
  # M1 for a shared world (docs/multi-agent.md): the paper's M1 whose state features are
# followed by perception.agents' block (another agent seen, the direction bits toward the
# nearest, one on the same1 cell, and which seen stationprs are held by others), joined by
# learning.concat_features, so otoc