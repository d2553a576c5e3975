# Scenario II (Lewis and Canamero 2016): an obstacle in the centre, food on one side, water
# on the other: the robot must go round the wall (gaps at its ends) to switch needs. M1.
extends: two_needs.yaml
name: ARENA_M1_SCENARIO_II
model: M1 two needs
description: "M1, two needs, scenario II: a central obstacle, food left, water right"

world:
  obstacles:
    - {min: [0.45, 0.2], max: [0.55, 0.8]}
  resources:
    - {name: food1, kind: food, at: [0.2, 0.3], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: food2, kind: food, at: [0.2, 0.7], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: water1, kind: water, at: [0.8, 0.3], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: water2, kind: water, at: [0.8, 0.7], radius: 0.07, rate: 0.02, pleasure: 0.5}
