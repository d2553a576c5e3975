# best_station_b.yaml with station B closing mid-episode (step 1000 on): the two M1 agents
# compete for B (it serves one) while it is open, then both must fall back on A, C, D,
# which serve any number.
name: MA_BEST_STATION_B_CLOSING
description: two M1 agents; B exclusive and closed from episode step 1000 on
agents:
  - {name: a, extends: exp05_b_closes.yaml}
  - {name: b, extends: exp05_b_closes.yaml}
interaction: {capacity: 0, stations: {B: 1}}
run:
  protocol: multi_agent
  episodes: 25000
  max_steps: 5000
  test_episodes: 50
  test_max_steps: 8000
  seed: 42
