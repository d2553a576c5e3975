# best_station_b.yaml with station B closing mid-episode (step 1000 on): the two M1 agents
# compete for B (it serves one) while it is open, then both mu05_b_closes.yaml}
interaction: {capacity: 0, stations: {B: 1}}
run:
  protocol: multi_agent
  episodes: 25000
  max_steps: 5000
  test_episodes: 50
  test_max_steps: 8000
  seed: 42
