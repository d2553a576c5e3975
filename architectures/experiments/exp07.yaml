# EXP07 of the paper's table: M2, slow metabolism, "same" world.
# Paper's reading: Euclidean distance, signed drive, 50 features, weights U(0.001, 0.009).
extends: ../m2.yaml
name: EXP07
description: EXP07 (M2, slow metabolism, same world), paper's reading
world: {preset: same, metabolism: slow}
