# EXP09 of the paper's table: M2, fast metabolism, "same" world.
# Paper's reading: Euclidean distance, signed drive, 50 features, weights U(0.001, 0.009).
extends: ../m2.yaml
name: EXP09
description: EXP09 (M2, fast metabolism, same world), paper's reading
world: {preset: same, metabolism: fast}
