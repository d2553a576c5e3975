# M2 ("wanting + liking"): M1 plus the fixed hedonic value of the station the agent is in.
# R2 = R1(D1) + L_j, with the two parts recorded apart (reward_want, reward_like).
extends: m1.yaml
name: M2
model: M2
description: Motivational learning, M2 (wanting + liking)

memories:
  liking: double
  reward_like: double

codelets:
  liking:
    type: liking.station_pleasure
    group: liking
    inputs: {percept: percept}
    outputs: {liking: liking}
  reward:                       # replaces M1's reward codelet
    type: reward.drive_plus_liking
    inputs: {drive: drive, liking: liking}
    outputs: {reward: reward, want: reward_want, like: reward_like}

run:
  bindings: {reward_like: reward_like}
