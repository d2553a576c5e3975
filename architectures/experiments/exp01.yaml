# EXP01 of the paper's table: M1, slow metabolism, "same" world.
# Paper's reading: Euclidean distance, signed drive, 50 features, weights U(0.001, 0.009).
extends: ../m1.yaml
name: EXP01
description: EXP01 (M1, slow metabolism, same world), paper's reading
world: {preset: same, metabolism: slow}
