# M2 with a mood: an exponential moving average of the recent rewards (emotion.mood, in
# [-1, 1]) that modulates the reward of drive reduction and of liking. The mood reads the
# previous cycle's reward (`previous: true`): the feedback loop is explicit in the graph.
#
#   m <- 0.95 m + 0.05 r_(t-1),  mood = tanh(m / 5)
#   reward = max(0, 1 - 0.5 mood) R1(D1) + max(0, 1 + 0.5 mood) L_j
# A bad mood (recent punishments) makes drive reduction matter more and pleasure less; a good
# mood the other way round.
extends: ../m2.yaml
name: M2_MOOD
model: M2 + mood
description: M2 with a mood (emotion.mood) integrating recent rewards, modulating the reward

memories:
  mood: double

codelets:
  mood:
    type: emotion.mood
    group: emotion
    params: {rate: 0.05, scale: 5.0, reset: episode}
    inputs:
      reward: {memory: reward, previous: true}
    outputs: {mood: mood}
  reward:                       # replaces M2's reward.drive_plus_liking
    type: reward.emotion_modulated
    group: reward
    params: {want_gain: -0.5, like_gain: 0.5}
    inputs: {drive: drive, emotion: mood, liking: liking}
    outputs: {reward: reward, want: reward_want, like: reward_like}
