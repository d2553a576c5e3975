memories: {reward: {type: double, external: true}}
run:
  protocol: test_episodic
  bindings:
    reward: rewrd
