# M2 ("wanting + liking") in scenario II: m1_scenario_ii.yaml with parts/m2_liking.yaml's hedonic
# value of the patch the robot is on added to the reward.
extends: [m1_scenario_ii.yaml, parts/m2_liking.yaml]
name: ARENA_M2_SCENARIO_II
model: M2 two needs
description: "M2, two needs, scenario II"
