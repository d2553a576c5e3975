# M1 (architectures/m1.yaml) with Boltzmann (softmax) selection in place of epsilon-greedy:
# CST's QLearning offers both. The temperature is a constant here; `temperature: {memory:
# NAME}` feeds it from a memory (an emotion, a mood). Greedy in the test phase, as M1.
extends: ../m1.yaml
name: M1_boltzmann
description: M1 with Boltzmann (softmax) action selection, temperature 0.5
codelets:
  select:  # a new type: its wiring is written out again (extends keeps nothing of the old)
    type: action.boltzmann
    group: action
    params: {temperature: 0.5}
    inputs:
      features: {memory: features, previous: true}
      weights: {memory: weights, previous: true}
      support: {memory: support, previous: true}
    outputs: {action: action, q_values: q_values}
