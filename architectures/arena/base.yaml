# The arena's shared base (docs/arena.md): M1 ("wanting") for a differential-drive robot in
# a continuous 1 m x 1 m arena with one need, energy, fed by two food patches. The paper's
# cycle with domain-general codelets and the arena's sensors:
#
#   sensing.arena_rays       8 proximity rays over 270 degrees (1 - d / range)
#   sensing.arena_resources  the nearest food patch: seen, bearing, closeness; the energy level
#   drive.world_need         D = level - homeostasis;  reward.drive  R1(D)
#   learning.tile_features   tile coding: the food percept and the level jointly (2 tilings),
#                            each ray on its own (3 bands), a bias
#   learning.linear_q        Q(s, .) = W f(s), 4 actions (forward, left, right, stay)
#   action.epsilon_greedy    epsilon from 1 to 0.01 over the training episodes
#
# The files next to it extend it: m1_one_need.yaml, m2_one_need.yaml (the model off the grid)
# and m1_/m2_ two-need files over Lewis and Canamero's scenarios I, II, III.
name: ARENA_BASE
model: M1
description: M1 in the continuous arena, one need (energy), two food patches

world:
  type: arena
  size: [1, 1]
  robot: {radius: 0.02, wheel_base: 0.05, speed: 0.25, turn_speed: 0.1, dt: 0.1}
  rays: {count: 8, range: 0.2, fov: 270}
  sensor: {range: 0.8, fov: 360, occlusion: true}
  resources:
    - {name: food1, kind: food, at: [0.25, 0.25], radius: 0.08, rate: 0.02, pleasure: 0.5}
    - {name: food2, kind: food, at: [0.75, 0.75], radius: 0.08, rate: 0.02, pleasure: 0.5}
  needs:
    - {name: energy, fed_by: food, max: 1, homeostasis: 0.7, metabolism: 0.002, initial: [0.3, 1]}

memories:
  world: {type: int, external: true}   # the world's step counter: reset by the protocol
  rays: vector
  food: vector
  level: double
  drive: double
  reward: double
  reward_want: double
  features: vector
  support: feature_support
  weights: matrix
  q_values: vector
  action: int
  epsilon: double

codelets:
  select:
    type: action.epsilon_greedy
    group: action
    inputs:
      features: {memory: features, previous: true}
      weights: {memory: weights, previous: true}
      support: {memory: support, previous: true}
    outputs: {action: action, epsilon: epsilon, q_values: q_values}
  motor:
    type: motor.world
    group: motor
    inputs: {action: action}
    outputs: {world: world}
  rays:
    type: sensing.arena_rays
    group: sensing
    inputs: {world: world}
    outputs: {rays: rays}
  food_sensor:
    type: sensing.arena_resources
    group: sensing
    params: {kinds: [food], levels: true}
    inputs: {world: world}
    outputs: {percept: food}
  need_sensor:
    type: sensing.need
    group: sensing
    params: {need: energy}
    inputs: {world: world}
    outputs: {level: level}
  drive:
    type: drive.world_need
    group: drive
    params: {need: energy}
    inputs: {level: level}
    outputs: {drive: drive}
  reward:
    type: reward.drive
    group: reward
    inputs: {drive: drive}
    outputs: {reward: reward, want: reward_want}
  features:
    type: learning.tile_features
    group: learning
    # food: seen, bearing, closeness, energy level
    params: {tiles: [1, 8, 4, 5], tilings: 2, separate_tiles: 3, bias: true}
    inputs: {vector: food, separate: rays}
    outputs: {features: features, support: support}
  learner:
    type: learning.linear_q
    group: learning
    params: {alpha: 0.02, gamma: 0.99, actions: 4, init: zero}
    inputs: {features: features, support: support, reward: reward, action: action,
             q_values: q_values}
    outputs: {weights: weights}

run:
  protocol: episodic
  episodes: 3000
  max_steps: 1000
  test_episodes: 20
  test_max_steps: 1000
  seed: 42
  bindings: {world: world, reward: reward, drive: drive, action: action, epsilon: epsilon,
             weights: weights}
