# M2 with an emotion (the paper's future work: "an emotional model whose state changes the
# reward of drive reduction"): distress rises when the energy drive is urgent and modulates
# the reward. Composed from M2 by YAML alone: one memory, one emotion codelet, and M2's reward
# codelet swapped for reward.emotion_modulated (docs/extensions.md).
#
#   distress E = clamp((deficit - 10) / (25 - 10), 0, 1),  deficit = max(0, -D1)
#   reward     = (1 + 2 E) R1(D1) + (1 - E) L_j
# No distress (energy >= 20): exactly M2. Full distress (energy <= 5): the drive's punishment
# weighs three times as much and the station's pleasure is silenced.
extends: ../m2.yaml
name: M2_DISTRESS
model: M2 + distress
description: M2 with distress (emotion.distress) modulating the reward of drive reduction

memories:
  distress: double

codelets:
  distress:
    type: emotion.distress
    group: emotion
    params: {onset: [10], saturation: [25], rate: 1.0}
    inputs: {drive: drive}
    outputs: {distress: distress}
  reward:                       # replaces M2's reward.drive_plus_liking
    type: reward.emotion_modulated
    group: reward
    params: {want_gain: 2.0, like_gain: -1.0}
    inputs: {drive: drive, emotion: distress, liking: liking}
    outputs: {reward: reward, want: reward_want, like: reward_like}
