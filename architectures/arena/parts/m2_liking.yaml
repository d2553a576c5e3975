# M2's part for the two-need files (a part, not an architecture on its own: it lives in parts/): the hedonic value of
# the patch the robot is on (liking.arena_pleasure) added to the reward of both drives
# (reward.multi_drive's liking input). Listed after a scenario in `extends`.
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
    inputs: {drive: drive, drive2: drive2, liking: liking}
    outputs: {reward: reward, want: reward_want, like: reward_like}
