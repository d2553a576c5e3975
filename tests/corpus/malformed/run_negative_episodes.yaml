memories: {a: double}
run: {episodes: -5}
