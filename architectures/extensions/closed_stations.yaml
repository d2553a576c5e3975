# A less friendly world: M1 in the "different" world (EXP05: regular metabolism, recharge
# A 1, B 4, C 3, D 2) where the best station, B, is closed during given time windows: it gives
# no recharge on episode steps [0, 400) of every 800 (half of the time, starting closed). A
# closed station is still perceived (and still liked, in M2); the agent has no clock, so it
# cannot know when B opens (docs/worlds.md, closed windows; docs/extensions.md).
extends: ../experiments/exp05.yaml
name: CLOSED_STATIONS
description: M1, different world, regular metabolism; station B closed on steps [0, 400) of every 800

world:
  stations:
    - {name: A, corner: [4, 2], recharge: 1, pleasure: 3}
    - {name: B, corner: [13, 4], recharge: 4, pleasure: 2,
       closed: [{from: 0, to: 400, period: 800}]}
    - {name: C, corner: [2, 16], recharge: 3, pleasure: 4}
    - {name: D, corner: [15, 14], recharge: 2, pleasure: 1}
