# Two drives arbitrated through a global workspace (issue 29, item 5a): the two-needs world
# of architectures/extensions/two_drives.yaml (energy and water, stations E1/W1 and E2/W2,
# motivated attention in the percepts), but the reward is not the sum of the drives'
# rewards: two top-down attention codelets put each drive forward with a salience (its
# deficit relative to its homeostasis, attention.top_down), a workspace (workspace.spotlight,
# CST's SpotlightBroadcastController, policy max) lets the most salient one win, and the
# reward is M1's R1 of the drive in the spotlight alone (reward.drive on the broadcast).
#
#   salience_energy = min(1, max(0, -D1) / 30)   (30: energy's homeostasis, D1 >= -30)
#   salience_water  = min(1, max(0, -D2) / 20)   (20: water's homeostasis)
#   focus = argmax (ties, both in homeostasis: energy), reward = R1(D_focus)
#
# `focus` (0 energy, 1 water) is recorded (test_record.csv, train_record.csv); docs/cst.md
# compares this file with two_drives.yaml over five seeds.
extends: ../extensions/two_drives.yaml
name: TWO_DRIVES_WORKSPACE
model: M1 two drives, global workspace
description: two drives arbitrated through a global workspace (spotlight, max) instead of a summed reward

memories:
  energy_candidate: double     # D1 as a candidate content, evaluation = its salience
  water_candidate: double      # D2 likewise
  focused_drive: double        # the broadcast: the drive in the spotlight
  focus: int                   # the workspace's winner: 0 energy, 1 water

codelets:
  energy_attention:
    type: attention.top_down
    group: attention
    params: {scale: 30.0}
    inputs: {signal: drive, drive: drive}
    outputs: {content: energy_candidate}
  water_attention:
    type: attention.top_down
    group: attention
    params: {scale: 20.0}
    inputs: {signal: thirst, drive: thirst}
    outputs: {content: water_candidate}
  workspace:
    type: workspace.spotlight
    group: workspace
    params: {policy: max}
    inputs: {candidate: energy_candidate, candidate2: water_candidate}
    outputs: {content: focused_drive, winner: focus}
  reward:                      # replaces reward.multi_drive: R1 of the broadcast drive alone
    type: reward.drive
    group: reward
    inputs: {drive: focused_drive}
    outputs: {reward: reward, want: reward_want}

record: [focus]
