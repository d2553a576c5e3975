# EXP10 as the authors' code that produced their published weights ran it: M2, slow
# metabolism, "different" world, Euclidean distance, field of view 6, signed drive, 50 features
# (with the See bits), weights U(0, 0.01). Use it to replay EXP10.csv:
#   mindgraph evaluate architectures/published/exp10.yaml --weights EXP10.csv
extends: ../m2.yaml
name: EXP10
description: EXP10 (M2, slow, different), the authors' code reading (50 features)
world: {preset: different, metabolism: slow, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: true}
  learner:
    params: {init: code}
