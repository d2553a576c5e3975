# EXP12 of the paper's table: M2, fast metabolism, "different" world.
# Paper's reading: Euclidean distance, signed drive, 50 features, weights U(0.001, 0.009).
extends: ../m2.yaml
name: EXP12
description: EXP12 (M2, fast metabolism, different world), paper's reading
world: {preset: different, metabolism: fast}
