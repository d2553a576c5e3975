memories: {a: double}
run: {protocol: test_episodic, episodes: -5}
