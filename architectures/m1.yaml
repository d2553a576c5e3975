# M1 ("wanting"): Hull's drive reduction. The reward comes from the survival drive alone.
# The cognitive cycle (docs/model.md section 2), one cycle = one time step:
#   action selection (reads last cycle's features and weights) -> motor (the world steps)
#   -> sensors -> percepts -> drive -> reward -> features -> learner.
# This file follows the paper's reading (docs/readings.md): Euclidean distance, signed
# drive, 50 features, weights U(0.001, 0.009), the authors' bootstrap on the dying step.
name: M1
model: M1
description: Motivational learning, M1 (wanting), reference world "same", regular metabolism

world:
  type: grid
  preset: same
  metabolism: regular
  distance: euclidean
  field_of_view: 6

memories:
  world: {type: grid_state, external: true}   # reset by the run protocol each episode
  battery: double
  position: grid_position
  distances: station_distances
  percept: station_percept
  drive: double
  reward: double
  reward_want: double
  features: vector
  support: feature_support   # the non-zero features: the selection and learner skip the rest
  weights: matrix
  q_values: vector           # the selection's Q(s, .): the learner takes Q(s, a) from it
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
    type: motor.grid
    group: motor
    inputs: {action: action}
    outputs: {world: world}
  battery_sensor:
    type: sensing.battery
    group: sensing
    inputs: {world: world}
    outputs: {level: battery}
  position_sensor:
    type: sensing.position
    group: sensing
    inputs: {world: world}
    outputs: {position: position}
  station_detector:
    type: sensing.station_detector
    group: sensing
    inputs: {position: position}
    outputs: {distances: distances}
  station_percepts:
    type: perception.stations
    group: perception
    inputs: {position: position, distances: distances}
    outputs: {percept: percept}
  survival_drive:
    type: drive.homeostatic      # D1 = energy - the world's energy.homeostasis (30)
    group: drive
    inputs: {level: battery}
    outputs: {drive: drive}
  reward:
    type: reward.drive
    group: reward
    inputs: {drive: drive}
    outputs: {reward: reward, want: reward_want}
  features:
    type: learning.grid_features
    group: learning
    params: {drive_mode: signed, min_dist: true, direction: true, see: true,
             onehot_y: true, onehot_x: true}
    inputs: {drive: drive, percept: percept, position: position}
    outputs: {features: features, support: support}
  learner:
    type: learning.linear_q
    group: learning
    params: {alpha: 0.0001, gamma: 0.9, init: paper, terminal: bootstrap}
    inputs: {features: features, support: support, reward: reward, action: action,
             q_values: q_values, world: world}
    outputs: {weights: weights}

run:
  protocol: grid_episodic
  episodes: 25000
  max_steps: 5000
  test_episodes: 50
  test_max_steps: 8000
  seed: 42
  bindings: {world: world, reward: reward, reward_want: reward_want, drive: drive,
             action: action, epsilon: epsilon, weights: weights}
