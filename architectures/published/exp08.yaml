# EXP08 as the authors' code that produced their published weights ran it: M2, regular
# metabolism, "same" world, Euclidean distance, field of view 6, signed drive, 50 features
# (with the See bits), weights U(0, 0.01). Use it to replay EXP08.csv:
#   mindgraph evaluate architectures/published/exp08.yaml --weights EXP08.csv
extends: ../m2.yaml
name: EXP08
description: EXP08 (M2, regular, same), the authors' code reading (50 features)
world: {preset: same, metabolism: regular, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: true}
  learner:
    params: {init: code}
