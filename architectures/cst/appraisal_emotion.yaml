# An appraisal-driven emotion that distorts the drive (issue 29, item 5c): M1 (architectures/
# m1.yaml) with one change in what the learner is rewarded for. An appraisal codelet
# (emotion.appraisal, CST's AppraisalCodelet) appraises the survival drive D1 each step into
# fear: the energy falling (desirability -1 at the regular metabolism's -1 per step) while
# deprived (likelihood = the deficit over 30, the homeostasis). A general drive
# (drive.motivational, CST's Drive) reads D1 as its level (homeostasis 0) and fear as its
# emotional distortion, so the felt drive is the deficit amplified by fear:
#
#   fear       = min(1, max(0, -D1) / 30) max(0, -clamp(D1 - D1_prev, -1, 1))
#   felt_drive = D1 (1 + fear)  below homeostasis, D1 above
#   reward     = R1(felt_drive)                     (M1's reward, of the felt drive)
#
# The features still read D1 (the state is M1's); only the reward is distorted. The drive is
# urgent when the felt deficit passes 15 (a = felt deficit / 30 >= 0.5); `fear` and
# `urgent` are recorded. docs/cst.md compares this file with m1.yaml over five seeds.
extends: ../m1.yaml
name: APPRAISAL_EMOTION
model: M1 with an appraisal-driven fear distorting the drive
description: M1 whose reward is R1 of the drive distorted by an appraisal's fear

memories:
  fear: double                 # the appraisal's fear, in [0, 1]
  felt_drive: double           # D1 distorted by fear; evaluation: the drive's activation
  urgent: int                  # 1 while the felt drive is urgent

codelets:
  appraisal:
    type: emotion.appraisal
    group: drive
    params: {kind: fear, change_scale: 1.0, deficit_scale: 30.0}
    inputs: {drive: drive}
    outputs: {emotion: fear}
  felt_drive:
    type: drive.motivational
    group: drive
    params: {homeostasis: 0.0, priority: 1.0, urgency_threshold: 0.5, scale: 30.0,
             distortion_gain: 1.0}
    inputs: {level: drive, distortion: fear}
    outputs: {drive: felt_drive, urgent: urgent}
  reward:                      # M1's R1, of the felt drive
    type: reward.drive
    group: reward
    inputs: {drive: felt_drive}
    outputs: {reward: reward, want: reward_want}

record: [fear, urgent]
