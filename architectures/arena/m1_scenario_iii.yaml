# Scenario III (Lewis and Canamero 2016): the central obstacle, plentiful food, scarce water:
# three food patches on the left, one small water patch on the right that depletes (capacity
# 0.3) and regrows slowly (0.002 per step). M1.
extends: two_needs.yaml
name: ARENA_M1_SCENARIO_III
model: M1 two needs
description: "M1, two needs, scenario III: the obstacle, plentiful food, scarce water"

world:
  obstacles:
    - {min: [0.45, 0.2], max: [0.55, 0.8]}
  resources:
    - {name: food1, kind: food, at: [0.2, 0.2], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: food2, kind: food, at: [0.2, 0.5], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: food3, kind: food, at: [0.2, 0.8], radius: 0.07, rate: 0.02, pleasure: 0.5}
    - {name: water1, kind: water, at: [0.8, 0.5], radius: 0.05, rate: 0.02, capacity: 0.3,
       regrowth: 0.002, pleasure: 0.5}
