# EXP11 of the paper's table: M2, regular metabolism, "different" world.
# Paper's reading: Euclidean distance, signed drive, 50 features, weights U(0.001, 0.009).
extends: ../m2.yaml
name: EXP11
description: EXP11 (M2, regular metabolism, different world), paper's reading
world: {preset: different, metabolism: regular}
