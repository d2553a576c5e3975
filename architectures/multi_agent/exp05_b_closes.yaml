# An agent of best_station_b_closing.yaml: M1 in EXP05's "different" world where station B
# closes mid-episode, from step 1000 on (it gives no recharge for the rest of the episode;
# it is still perceived). Not an experiment by itself: an agent architecture.
extends: ../experiments/exp05.yaml
name: EXP05_B_CLOSES
description: M1, different world, station B closed from episode step 1000 on
world:
  stations:
    - {name: A, corner: [4, 2], recharge: 1, pleasure: 3}
    - {name: B, corner: [13, 4], recharge: 4, pleasure: 2,
       closed: [{from: 1000, to: 1000000}]}
    - {name: C, corner: [2, 16], recharge: 3, pleasure: 4}
    - {name: D, corner: [15, 14], recharge: 2, pleasure: 1}
