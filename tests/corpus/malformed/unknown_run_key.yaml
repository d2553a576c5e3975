memories: {a: double}
run:
  protocol: test_episodic
  episodes: 10
  max_step: 100
