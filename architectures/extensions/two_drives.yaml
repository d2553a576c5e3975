# Two drives (the paper's future work: "more needs and drives at once"): M1 with a second
# need, water, with its own homeostasis and decay, its own sensor and drive codelet, stations
# that serve one need or the other, a reward that combines the two drives with a CST-style
# priority and urgency threshold per drive (reward.multi_drive), and motivated attention: the
# station percepts point at the nearest station of the need that presses most
# (perception.need_stations). docs/extensions.md; docs/tutorials/add-a-drive.md builds it.
#
#   energy: max 50, homeostasis 30, decay 1 per step   stations E1, E2   (drive D1)
#   water:  max 30, homeostasis 20, decay 0.5 per step stations W1, W2   (drive D2)
#   two "oases": E1 next to W1 (lower left), E2 next to W2 (upper right)
#
# The run protocol's `drive` role stays bound to the energy drive D1 (the report plots it);
# the station visits (train_station_visits.csv, test.csv's visits_* columns, the trace's
# "in station" bars) show which need the agent serves.
extends: ../m1.yaml
name: TWO_DRIVES
model: M1 two drives
description: M1 with two needs (energy, water), a multi-drive reward and motivated attention

world:
  name: two_needs
  metabolism: regular            # need 0 (energy): 1 per step
  needs:
    - {name: energy, max: 50, min: 0, homeostasis: 30, decay: regular, initial: [0, 50]}
    - {name: water, max: 30, min: 0, homeostasis: 20, decay: 0.5, initial: [0, 30]}
  stations:
    - {name: E1, corner: [4, 2], recharge: 3, need: energy}
    - {name: W1, corner: [6, 2], recharge: 3, need: water}
    - {name: E2, corner: [13, 14], recharge: 3, need: energy}
    - {name: W2, corner: [15, 14], recharge: 3, need: water}

memories:
  water: double
  thirst: double               # the water drive D2

codelets:
  water_sensor:
    type: sensing.battery
    group: sensing
    params: {need: 1}
    inputs: {world: world}
    outputs: {level: water}
  thirst_drive:
    type: drive.need
    group: drive
    params: {need: water}      # D2 = water - 20 (the world's homeostasis for water)
    inputs: {level: water}
    outputs: {drive: thirst}
  station_percepts:            # replaces M1's perception.stations
    type: perception.need_stations
    group: perception
    params: {priority: [1.0, 1.0], hysteresis: 2.0}
    inputs: {position: position, distances: distances, drive: drive, drive2: thirst}
    outputs: {percept: percept}
  reward:                      # replaces M1's reward.drive
    type: reward.multi_drive
    group: reward
    params:
      priority: [1.0, 1.0]             # energy, water
      urgency_threshold: [15.0, 10.0]  # deficits: energy below 15, water below 10
      urgency: dominate
    inputs: {drive: drive, drive2: thirst}
    outputs: {reward: reward, want: reward_want}
  features:
    inputs: {drive2: thirst}   # features: D1, D2, MinDist, ... (51 in this world)

run:
  bindings: {drive: drive}     # the report's drive: the energy drive D1
