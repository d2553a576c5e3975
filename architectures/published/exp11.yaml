# EXP11 as the authors' code that produced their published weights ran it: M2, regular
# metabolism, "different" world, Euclidean distance, field of view 6, signed drive, 50 features
# (with the See bits), weights U(0, 0.01). Use it to replay EXP11.csv:
#   mindgraph evaluate architectures/published/exp11.yaml --weights EXP11.csv
extends: ../m2.yaml
name: EXP11
description: EXP11 (M2, regular, different), the authors' code reading (50 features)
world: {preset: different, metabolism: regular, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: true}
  learner:
    params: {init: code}
