# EXP04 of the paper's table: M1, slow metabolism, "different" world.
# Paper's reading: Euclidean distance, signed drive, 50 features, weights U(0.001, 0.009).
extends: ../m1.yaml
name: EXP04
description: EXP04 (M1, slow metabolism, different world), paper's reading
world: {preset: different, metabolism: slow}
