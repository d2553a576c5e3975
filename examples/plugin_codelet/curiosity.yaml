# M1 plus a curiosity bonus from an out-of-tree plugin (curiosity.count_bonus, src/
# count_bonus.cpp): reward = R1(D1) + beta / sqrt(1 + n(x, y)). The plugin is named, not a
# path: mindgraph finds libcuriosity.so in the plugin search path (MINDGRAPH_PLUGIN_PATH, then
# the installed plugin folder); the build writes it to BUILD/plugins and its tests set
# MINDGRAPH_PLUGIN_PATH to that folder. Self-contained (no `extends`), so the folder can be
# copied anywhere and run against an installed mindgraph.
name: CURIOSITY
model: M1 + curiosity (plugin)
description: M1 with a count-based curiosity bonus from the example plugin

plugins: [curiosity]

world: {type: grid, preset: same, metabolism: regular}

memories:
  world: {type: grid_state, external: true}
  battery: double
  position: grid_position
  distances: station_distances
  percept: station_percept
  drive: double
  bonus: double
  reward: double
  reward_want: double
  reward_like: double
  features: vector
  weights: matrix
  action: int
  epsilon: double

codelets:
  select:
    type: action.epsilon_greedy
    inputs:
      features: {memory: features, previous: true}
      weights: {memory: weights, previous: true}
    outputs: {action: action, epsilon: epsilon}
  motor:
    type: motor.grid
    inputs: {action: action}
    outputs: {world: world}
  battery_sensor:
    type: sensing.battery
    inputs: {world: world}
    outputs: {level: battery}
  position_sensor:
    type: sensing.position
    inputs: {world: world}
    outputs: {position: position}
  station_detector:
    type: sensing.station_detector
    inputs: {position: position}
    outputs: {distances: distances}
  station_percepts:
    type: perception.stations
    inputs: {position: position, distances: distances}
    outputs: {percept: percept}
  survival_drive:
    type: drive.homeostatic
    params: {homeostasis: 30}
    inputs: {level: battery}
    outputs: {drive: drive}
  curiosity:                     # the plugin's codelet type
    type: curiosity.count_bonus
    params: {beta: 0.5, reset: never}
    inputs: {position: position}
    outputs: {bonus: bonus}
  reward:
    type: reward.drive_plus_liking
    inputs: {drive: drive, liking: bonus}
    outputs: {reward: reward, want: reward_want, like: reward_like}
  features:
    type: learning.grid_features
    inputs: {drive: drive, percept: percept, position: position}
    outputs: {features: features}
  learner:
    type: learning.linear_q
    params: {alpha: 0.0001, gamma: 0.9, init: paper}
    inputs: {features: features, reward: reward, action: action, world: world}
    outputs: {weights: weights}

run:
  episodes: 2000
  max_steps: 5000
  seed: 42
  bindings: {world: world, reward: reward, reward_want: reward_want, reward_like: reward_like,
             drive: drive, action: action, epsilon: epsilon, weights: weights}
