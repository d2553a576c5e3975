# A Maes behaviour network (behaviour.network, docs/cst.md "Behaviour network") drives the
# agent on the paper's grid (M1's world: preset same, regular metabolism) with hand-declared
# competences and no learning. Propositions are read from the drive (D1 = energy - 30) and
# from the station percept as numbers (perception.station_direction):
#   hungry: D1 < 0, not_full: D1 <= 18, full: D1 > 18 (energy above 48 of 50),
#   at_station / away: inside a station or not, station_up .. station_right: the action
#   toward the nearest station (vertical first).
# Competences: approach (four, one per direction) when hungry, recharge (Stop) inside a
# station until full, leave a station when full, wander (move away from the station, four)
# when full. Goals: `fed` (D1 >= 0) with the drive's deficit as strength (max(0, -D1) / 30)
# and `full` and `away` (exploring) with constant strengths. The chosen competence is
# recorded (`chosen`, test_record.csv / train_record.csv; indices in declaration order).
# There is no learner: the protocol's `weights` is a matrix nobody writes (empty weights
# files), and `mindgraph run` tests it as it is (`episodes: 0`).
name: behaviour_network_grid
model: M1
description: Maes behaviour network with hand-declared competences on M1's grid (no learning)

world:
  type: grid
  preset: same
  metabolism: regular
  distance: euclidean
  field_of_view: 6

memories:
  world: {type: grid_state, external: true}
  battery: double
  position: grid_position
  distances: station_distances
  percept: station_percept
  drive: double
  reward: double
  reward_want: double
  direction: int        # toward the nearest station: 1 Up, 2 Down, 3 Left, 4 Right, 0 inside
  inside: int           # 1 inside a station
  action: int
  chosen: int           # the selected competence's index, -1 when none
  activations: vector
  weights: matrix       # no learner: nobody writes it

codelets:
  network:
    type: behaviour.network
    group: action
    inputs:
      input: {memory: drive, previous: true}
      input2: {memory: direction, previous: true}
      input3: {memory: inside, previous: true}
    outputs: {action: action, chosen: chosen, activations: activations}
    params:
      propositions:
        - "hungry: drive < 0"
        - "fed: drive >= 0"
        - "not_full: drive <= 18"
        - "full: drive > 18"
        - "at_station: inside == 1"
        - "away: inside == 0"
        - "station_up: direction == 1"
        - "station_down: direction == 2"
        - "station_left: direction == 3"
        - "station_right: direction == 4"
      competences:
        - "approach_up: pre hungry, station_up; add at_station; del away; action 1"
        - "approach_down: pre hungry, station_down; add at_station; del away; action 2"
        - "approach_left: pre hungry, station_left; add at_station; del away; action 3"
        - "approach_right: pre hungry, station_right; add at_station; del away; action 4"
        - "recharge: pre at_station, not_full; add fed, full; del hungry; action 0"
        - "leave: pre at_station, full; add away; del at_station; action 1"
        - "wander_up: pre fed, away, station_down; add away; action 1"
        - "wander_down: pre fed, away, station_up; add away; action 2"
        - "wander_left: pre fed, away, station_right; add away; action 3"
        - "wander_right: pre fed, away, station_left; add away; action 4"
      goals: ["fed: -drive / 30", "full: 0.5", "away: 0.2"]
      protected: [fed]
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
  station_direction:
    type: perception.station_direction
    group: perception
    inputs: {percept: percept}
    outputs: {direction: direction, inside: inside}
  survival_drive:
    type: drive.homeostatic
    group: drive
    inputs: {level: battery}
    outputs: {drive: drive}
  reward:
    type: reward.drive
    group: reward
    inputs: {drive: drive}
    outputs: {reward: reward, want: reward_want}

record: [chosen]

run:
  protocol: grid_episodic
  episodes: 0
  max_steps: 5000
  test_episodes: 50
  test_max_steps: 8000
  seed: 42
  bindings: {world: world, reward: reward, reward_want: reward_want, drive: drive,
             action: action, weights: weights}
