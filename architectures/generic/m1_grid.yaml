# M1 over the grid through the World interface (docs/worlds.md, "Any world"): the generic
# cycle of m1_vector.yaml (observation -> radial-basis features -> linear Q, drive from the
# world's need) on the paper's grid world, driven by the generic `episodic` protocol instead
# of `grid_episodic`. Not the paper's M1 (architectures/m1.yaml: its 50 hand-made features
# and station percepts): the same world, a domain-general mind, for comparison.
extends: m1_vector.yaml
name: M1_grid_generic
description: M1 (wanting) over the grid through the World interface, domain-general codelets

world:
  type: grid
  preset: same
  metabolism: regular

codelets:
  features:
    params: {low: [0, 0], high: [1, 1], centers: 8, width: 0.6, bias: true}
  learner:
    params: {actions: 5}
