# A non-deterministic world: M1 (the "same" world, regular metabolism) where each action
# slips with probability 0.1: it is replaced by one of the four other actions, drawn from the
# run's seeded stream (docs/worlds.md, slip). Same seed, same slips: runs stay reproducible.
extends: ../m1.yaml
name: SLIPPERY
description: M1, same world, regular metabolism, slip probability 0.1

world:
  slip_probability: 0.1
