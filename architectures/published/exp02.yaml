# EXP02 as the authors' code that produced their published weights ran it: M1, regular
# metabolism, "same" world, Euclidean distance, field of view 6, signed drive, 46 features
# (no See bits), weights U(0, 0.01). Use it to replay EXP02.csv:
#   mindgraph evaluate architectures/published/exp02.yaml --weights EXP02.csv
extends: ../m1.yaml
name: EXP02
description: EXP02 (M1, regular, same), the authors' code reading (46 features)
world: {preset: same, metabolism: regular, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: false}
  learner:
    params: {init: code}
