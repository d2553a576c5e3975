# EXP06 as the authors' code that produced their published weights ran it: M1, fast
# metabolism, "different" world, Euclidean distance, field of view 6, signed drive, 46 features
# (no See bits), weights U(0, 0.01). Use it to replay EXP06.csv:
#   mindgraph evaluate architectures/published/exp06.yaml --weights EXP06.csv
extends: ../m1.yaml
name: EXP06
description: EXP06 (M1, fast, different), the authors' code reading (46 features)
world: {preset: different, metabolism: fast, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: false}
  learner:
    params: {init: code}
