# M1 for a shared world (docs/multi-agent.md): the paper's M1 whose state features are
# followed by perception.agents' block (another agent seen, the direction bits toward the
# nearest, one on the same cell, and which seen stations are held by others), joined by
# learning.concat_features, so that the learner can take the other agents into account.
# Alone in a world the block is all 0 and the agent is the paper's M1 with 60 weights a row.
name: M1_SOCIAL
model: M1
description: M1 that perceives other agents (perception.agents), different world, regular metabolism

world:
  type: grid
  preset: different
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
  base_features: vector      # learning.grid_features' 50
  base_support: feature_support
  agent_block: vector        # perception.agents' block: 6 + one per station
  features: vector           # base then block: what the selection and learner read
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
    outputs: {features: base_features, support: base_support}
  agents_percept:
    type: perception.agents
    group: perception
    inputs: {world: world}
    outputs: {block: agent_block}
  all_features:
    type: learning.concat_features
    group: learning
    inputs: {base: base_features, base_support: base_support, block: agent_block}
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
