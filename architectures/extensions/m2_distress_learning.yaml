# M2 + distress where the emotion also changes how fast the agent learns: distress raises the
# learning rate. The learner's `alpha` is a modulable parameter bound to a memory
# (`alpha: {memory: learning_rate}`) instead of a constant, and emotion.modulator turns the
# distress into that rate each cycle (docs/tutorials/modulate-a-parameter.md):
#
#   distress E    = clamp((deficit - 10) / (25 - 10), 0, 1),  deficit = max(0, -D1)
#   learning_rate = 0.0001 (1 + 4 E)       in [0.0001, 0.0005]
#   reward        = (1 + 2 E) R1(D1) + (1 - E) L_j              (as m2_distress.yaml)
# No distress (energy >= 20): exactly m2_distress.yaml. Full distress (energy <= 5): the
# steps that lead towards starvation are learned five times as fast.
extends: m2_distress.yaml
name: M2_DISTRESS_LEARNING
model: M2 + distress (reward and learning rate)
description: M2 with distress modulating the reward and raising the learning rate

memories:
  learning_rate: double

codelets:
  learning_rate:
    type: emotion.modulator
    group: emotion
    params: {base: 0.0001, gain: 4.0, max: 0.001}
    inputs: {emotion: distress}
    outputs: {value: learning_rate}
  learner:
    params:
      alpha: {memory: learning_rate}   # read each cycle, after learning_rate's writer
