# M1 ("wanting") over any world with the World interface (docs/worlds.md, "Any world"): the
# paper's cycle with domain-general codelets. The world's observation vector is encoded by
# radial-basis features, one need's level gives Hull's drive D = level - homeostasis, R1(D)
# is the reward, and the linear Q learner with epsilon-greedy selection learns over any
# number of actions.
#
# A base to extend: the extending file names the world (`world:`, a world type that offers
# the World interface, e.g. examples/plugin_world's corridor), sets the features' box to the
# observation's range (codelets.features.params.low / high) and the learner's `actions` to
# the world's action count. The world's need is `energy` unless --set
# codelets.need_sensor.params.need=... and codelets.drive.params.need=... say otherwise.
name: M1_vector
model: M1
description: Motivational learning, M1 (wanting), over a vector observation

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
  episodes: 2000
  max_steps: 500
  test_episodes: 10
  test_max_steps: 500
  seed: 42
  bindings: {world: world, reward: reward, drive: drive, action: action, epsilon: epsilon,
             weights: weights}
