# M1 on the corridor world of this example's plugin (src/corridor.cpp): the domain-general
# codelets of architectures/generic/m1_vector.yaml (motor.world, sensing.observation,
# sensing.need, drive.world_need, learning.rbf_features, learning.linear_q) in the corridor.
# The plugin is named, not a path: mindgraph finds libcorridor.so in the plugin search path
# (MINDGRAPH_PLUGIN_PATH; build_and_test.sh sets it). Self-contained (no `extends`), so the
# folder can be copied anywhere and run against an installed mindgraph.
name: corridor_M1
model: M1
description: M1 over a vector observation, in the corridor (examples/plugin_world)

plugins: [corridor]

world:
  type: corridor
  length: 10
  food: 9
  decay: 1
  recharge: 3

memories:
  world: {type: int, external: true}   # the world's step counter: reset by the protocol
  observation: vector
  level: double
  drive: double
  reward: double
  reward_want: double
  features: vector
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
    outputs: {action: action, epsilon: epsilon, q_values: q_values}
  motor:
    type: motor.world
    group: motor
    inputs: {action: action}
    outputs: {world: world}
  observation_sensor:
    type: sensing.observation
    group: sensing
    inputs: {world: world}
    outputs: {observation: observation}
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
    type: learning.rbf_features
    group: learning
    params: {low: [0, 0], high: [1, 1], centers: 6, width: 0.8, bias: true}
    inputs: {vector: observation}
    outputs: {features: features}
  learner:
    type: learning.linear_q
    group: learning
    params: {alpha: 0.01, gamma: 0.9, actions: 3, init: zero}
    inputs: {features: features, reward: reward, action: action, q_values: q_values}
    outputs: {weights: weights}

run:
  protocol: episodic
  episodes: 300
  max_steps: 300
  test_episodes: 10      # the corridor's test starts: one per cell
  test_max_steps: 300
  seed: 42
  checkpoint_every: 100
  bindings: {world: world, reward: reward, drive: drive, action: action, epsilon: epsilon,
             weights: weights}
