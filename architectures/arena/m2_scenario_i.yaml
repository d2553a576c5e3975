# M2 ("wanting + liking") in scenario I: m1_scenario_i.yaml with parts/m2_liking.yaml's hedonic
# value of the patch the robot is on added to the reward.
extends: [m1_scenario_i.yaml, parts/m2_liking.yaml]
name: ARENA_M2_SCENARIO_I
model: M2 two needs
description: "M2, two needs, scenario I"
