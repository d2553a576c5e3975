memories: {reward: {type: double, external: true}}
run:
  bindings:
    reward: rewrd
