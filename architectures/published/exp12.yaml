# EXP12 as the authors' code that produced their published weights ran it: M2, fast
# metabolism, "different" world, Euclidean distance, field of view 6, signed drive, 50 features
# (with the See bits), weights U(0, 0.01). Use it to replay EXP12.csv:
#   mindgraph evaluate architectures/published/exp12.yaml --weights EXP12.csv
extends: ../m2.yaml
name: EXP12
description: EXP12 (M2, fast, different), the authors' code reading (50 features)
world: {preset: different, metabolism: fast, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: true}
  learner:
    params: {init: code}
