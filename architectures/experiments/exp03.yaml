# EXP03 of the paper's table: M1, fast metabolism, "same" world.
# Paper's reading: Euclidean distance, signed drive, 50 features, weights U(0.001, 0.009).
extends: ../m1.yaml
name: EXP03
description: EXP03 (M1, fast metabolism, same world), paper's reading
world: {preset: same, metabolism: fast}
