# EXP05 of the paper's table: M1, regular metabolism, "different" world.
# Paper's reading: Euclidean distance, signed drive, 50 features, weights U(0.001, 0.009).
extends: ../m1.yaml
name: EXP05
description: EXP05 (M1, regular metabolism, different world), paper's reading
world: {preset: different, metabolism: regular}
