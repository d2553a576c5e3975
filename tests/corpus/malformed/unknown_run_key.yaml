memories: {a: double}
run:
  episodes: 10
  max_step: 100
