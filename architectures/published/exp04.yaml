# EXP04 as the authors' code that produced their published weights ran it: M1, slow
# metabolism, "different" world, Euclidean distance, field of view 6, signed drive, 46 features
# (no See bits), weights U(0, 0.01). Use it to replay EXP04.csv:
#   mindgraph evaluate architectures/published/exp04.yaml --weights EXP04.csv
extends: ../m1.yaml
name: EXP04
description: EXP04 (M1, slow, different), the authors' code reading (46 features)
world: {preset: different, metabolism: slow, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: false}
  learner:
    params: {init: code}
