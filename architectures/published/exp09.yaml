# EXP09 as the authors' code that produced their published weights ran it: M2, fast
# metabolism, "same" world, Euclidean distance, field of view 6, signed drive, 50 features
# (with the See bits), weights U(0, 0.01). Use it to replay EXP09.csv:
#   mindgraph evaluate architectures/published/exp09.yaml --weights EXP09.csv
extends: ../m2.yaml
name: EXP09
description: EXP09 (M2, fast, same), the authors' code reading (50 features)
world: {preset: same, metabolism: fast, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: true}
  learner:
    params: {init: code}
