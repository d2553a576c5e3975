# The two-need base (docs/arena.md): base.yaml's robot with a second need, hydration, fed by
# water patches (Lewis and Canamero 2016: hunger and thirst). A second resource sensor and
# drive; reward.multi_drive sums R1 of both drives; the tile coding gets a block per need
# (food with energy, water with hydration). The scenario files set the resources.
extends: base.yaml
name: ARENA_TWO_NEEDS
model: M1 two needs
description: M1 in the continuous arena, two needs (energy, hydration)

world:
  resources:   # the scenario files replace these
    - {name: food1, kind: food, at: [0.25, 0.25], radius: 0.08, rate: 0.02, pleasure: 0.5}
    - {name: water1, kind: water, at: [0.75, 0.75], radius: 0.08, rate: 0.02, pleasure: 0.5}
  needs:
    - {name: energy, fed_by: food, max: 1, homeostasis: 0.7, metabolism: 0.002, initial: [0.3, 1]}
    - {name: hydration, fed_by: water, max: 1, homeostasis: 0.7, metabolism: 0.002, initial: [0.3, 1]}

memories:
  water: vector
  level2: double
  drive2: double

codelets:
  water_sensor:
    type: sensing.arena_resources
    group: sensing
    params: {kinds: [water], levels: true}
    inputs: {world: world}
    outputs: {percept: water}
  need_sensor2:
    type: sensing.need
    group: sensing
    params: {need: hydration}
    inputs: {world: world}
    outputs: {level: level2}
  drive2:
    type: drive.world_need
    group: drive
    params: {need: hydration}
    inputs: {level: level2}
    outputs: {drive: drive2}
  reward:
    type: reward.multi_drive
    inputs: {drive: drive, drive2: drive2}
    outputs: {reward: reward, want: reward_want}
  # The tile coding and the learner again, after the water sensor (codelets are built in
  # declaration order, and the features' size is fixed from their inputs' at build).
  features: ~
  learner: ~
  tiles:
    type: learning.tile_features
    group: learning
    # a block per need: (seen, bearing, closeness, level) of food with energy, of water
    # with hydration
    params: {tiles: [1, 8, 4, 5], tilings: 2, separate_tiles: 3, bias: true}
    inputs: {vector: food, vector2: water, separate: rays}
    outputs: {features: features, support: support}
  learn:
    type: learning.linear_q
    group: learning
    params: {alpha: 0.02, gamma: 0.99, actions: 4, init: zero}
    inputs: {features: features, support: support, reward: reward, action: action,
             q_values: q_values}
    outputs: {weights: weights}
