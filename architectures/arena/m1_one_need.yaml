# M1 ("wanting") over one need in the arena: the paper's model off the grid (docs/arena.md).
extends: base.yaml
name: ARENA_M1_ONE_NEED
model: M1
description: M1 in the continuous arena, one need (energy), two food patches
