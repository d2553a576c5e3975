# Scenario I (Lewis and Canamero 2016): resources plentiful, evenly spread, easy to reach:
# four food and four water patches alternating on a ring, no obstacle. M1, two needs.
extends: two_needs.yaml
name: ARENA_M1_SCENARIO_I
model: M1 two needs
description: "M1, two needs, scenario I: plentiful resources, evenly spread"

world:
  obstacles: []
  resources:
    - {name: food1, kind: food, at: [0.2, 0.2], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: water1, kind: water, at: [0.5, 0.15], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: food2, kind: food, at: [0.8, 0.2], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: water2, kind: water, at: [0.85, 0.5], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: food3, kind: food, at: [0.8, 0.8], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: water3, kind: water, at: [0.5, 0.85], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: food4, kind: food, at: [0.2, 0.8], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: water4, kind: water, at: [0.15, 0.5], radius: 0.07, rate: 0.02, pleasure: 0.5}
