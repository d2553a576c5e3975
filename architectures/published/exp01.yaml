# EXP01 as the authors' code that produced their published weights ran it: M1, slow
# metabolism, "same" world, Euclidean distance, field of view 6, signed drive, 46 features
# (no See bits), weights U(0, 0.01). Use it to replay EXP01.csv:
#   mindgraph evaluate architectures/published/exp01.yaml --weights EXP01.csv
extends: ../m1.yaml
name: EXP01
description: EXP01 (M1, slow, same), the authors' code reading (46 features)
world: {preset: same, metabolism: slow, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: false}
  learner:
    params: {init: code}
