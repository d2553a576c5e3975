# EXP07 as the authors' code that produced their published weights ran it: M2, slow
# metabolism, "same" world, Euclidean distance, field of view 6, signed drive, 50 features
# (with the See bits), weights U(0, 0.01). Use it to replay EXP07.csv:
#   mindgraph evaluate architectures/published/exp07.yaml --weights EXP07.csv
extends: ../m2.yaml
name: EXP07
description: EXP07 (M2, slow, same), the authors' code reading (50 features)
world: {preset: same, metabolism: slow, distance: euclidean, field_of_view: 6}
codelets:
  features:
    params: {drive_mode: signed, see: true}
  learner:
    params: {init: code}
