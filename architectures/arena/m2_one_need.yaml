# M2 ("wanting + liking") over one need in the arena: M1 plus the hedonic value of the
# patch the robot is on (liking.arena_pleasure, as liking.station_pleasure on the grid),
# R2 = R1(D) + L (reward.drive_plus_liking).
extends: base.yaml
name: ARENA_M2_ONE_NEED
model: M2
description: M2 in the continuous arena, one need (energy), two food patches

memories:
  liking: double
  reward_like: double

codelets:
  liking:
    type: liking.arena_pleasure
    group: liking
    inputs: {world: world}
    outputs: {liking: liking}
  reward:
    type: reward.drive_plus_liking
    inputs: {drive: drive, liking: liking}
    outputs: {reward: reward, want: reward_want, like: reward_like}
