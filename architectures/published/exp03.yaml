# EXP03 as the authors' code that produced their published weights ran it: M1, fast
# metabolism, "same" world, Euclidean distance, field of view 6, signed drive, 46 features
# (no See bits), weights U(0, 0.01). Use it to replay EXP03.csv:
#   mindgraph evaluate architectures/published/exp03.yaml --weights EXP03.csv
extends: ../m1.yaml
name: EXP03
description: EXP03 (M1, fast, same), the authors' code reading (46 features)
world: {preset: same, metabolism: fast, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: false}
  learner:
    params: {init: code}
