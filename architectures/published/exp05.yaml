# EXP05 as the authors' code that produced their published weights ran it: M1, regular
# metabolism, "different" world, Euclidean distance, field of view 6, signed drive, 46 features
# (no See bits), weights U(0, 0.01). Use it to replay EXP05.csv:
#   mindgraph evaluate architectures/published/exp05.yaml --weights EXP05.csv
extends: ../m1.yaml
name: EXP05
description: EXP05 (M1, regular, different), the authors' code reading (46 features)
world: {preset: different, metabolism: regular, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: false}
  learner:
    params: {init: code}
