# The paper's findings (Berto et al. 2024, results and discussion), one entry per
# reference experiment, written as statements the report checks against the runs.
# docs/figures.md ("The paper's findings, checked") explains each kind of check.
#
# Every check is evaluated on every seed; the report shows what each seed measured and the
# fraction of seeds that agree. The thresholds below were fixed from the wording of the
# findings, before looking at mindgraph's runs, and are not to be tuned to make the runs
# agree: where the runs disagree, the report says so.
#
# Kinds of check (parameters):
#   share       phase (train | test), stations (names or "all"), at_least / at_most,
#               each (true: every listed station on its own; default: their sum).
#               The share of the phase's steps that ended inside the stations.
#   near        like share, for the steps inside a station or within near_cells of it.
#   top         phase, stations, ordered (default false), by (inside | near; default
#               inside): the len(stations) stations with the largest shares are these (in
#               this order when ordered).
#   top_one_of  phase, stations, by: the station with the largest share is one of these.
#   drive       ranges ([lo, hi) pairs; hi "max" = the largest drive, included),
#               at_least / at_most: the share of test steps whose drive D1 is in the ranges.
#   mean_drive  lower_than (an experiment): the mean test drive is lower than that
#               experiment's, seed by seed (the same seed in both).
#   in_nearest  at_least / at_most: the share of test steps spent inside the station
#               nearest the test's start cell.
#   same_stations_as  experiment, at_least: the fraction of test episodes whose
#               most-visited station is the same in both experiments (same seed, same start).
#   trend       series (reward | reward_per_step | steps), direction (down | up): the mean
#               over the last tenth of the training episodes against the mean over the
#               fifth tenth (episodes 40-50%): lower for down, higher for up.

near_cells: 2          # "near / close to a station": inside it or at most 2 cells away

# Drive ranges used below, in words:
#   near homeostasis   -3 <= D1 < 4   the homeostatic band 0 <= D1 < 1 widened by 3
#   a bit above        1 <= D1 < 4    above the band by less than 3
#   at the maximum     19 <= D1 <= max (max = energy_max - homeostasis = 20)

experiments:
  EXP01:
    paper: >-
      Stays near homeostasis most of the time, close to the stations; in training it stays
      near stations A and C.
    checks:
      - says: near homeostasis most of the time (test)
        kind: drive
        ranges: [[-3, 4]]
        at_least: 0.5
      - says: close to the stations most of the time (test)
        kind: near
        phase: test
        stations: all
        at_least: 0.5
      - says: in training, A and C are the two stations it is most often near
        kind: top
        phase: train
        by: near
        stations: [A, C]

  EXP02:
    paper: >-
      Stays close to homeostasis, usually a bit above it, close to or inside the stations.
    checks:
      - says: near homeostasis most of the time (test)
        kind: drive
        ranges: [[-3, 4]]
        at_least: 0.5
      - says: usually a bit above homeostasis (test)
        kind: drive
        ranges: [[1, 4]]
        at_least: 0.5
      - says: close to or inside the stations most of the time (test)
        kind: near
        phase: test
        stations: all
        at_least: 0.5

  EXP03:
    paper: >-
      Struggles to stay in homeostasis and stays inside the station closest to where it
      starts.
    checks:
      - says: in homeostasis less than half of the time (test)
        kind: drive
        ranges: [[0, 1]]
        at_most: 0.5
      - says: most of the time inside the station nearest its start (test)
        kind: in_nearest
        at_least: 0.5

  EXP04:
    paper: >-
      Either in homeostasis or at the maximum positive drive, near station A (the lowest
      recharge).
    checks:
      - says: in homeostasis or at the maximum drive most of the time (test)
        kind: drive
        ranges: [[0, 1], [19, max]]
        at_least: 0.5
      - says: A is the station it is most often near (test)
        kind: top_one_of
        phase: test
        by: near
        stations: [A]

  EXP05:
    paper: >-
      In homeostasis, with more negative drives than EXP02; near station D or B, never at A.
    checks:
      - says: near homeostasis most of the time (test)
        kind: drive
        ranges: [[-3, 4]]
        at_least: 0.5
      - says: mean test drive lower than EXP02's
        kind: mean_drive
        lower_than: EXP02
      - says: D or B is the station it is most often near (test)
        kind: top_one_of
        phase: test
        by: near
        stations: [D, B]
      - says: never at A (under 1% of the test steps)
        kind: share
        phase: test
        stations: [A]
        at_most: 0.01

  EXP06:
    paper: Stays in station B (the highest recharge).
    checks:
      - says: inside B most of the time (test)
        kind: share
        phase: test
        stations: [B]
        at_least: 0.5

  EXP07:
    paper: >-
      Stays inside station C (the highest pleasure) most of the time; its training reward
      gets worse over time.
    checks:
      - says: inside C most of the time (test)
        kind: share
        phase: test
        stations: [C]
        at_least: 0.5
      - says: reward per episode falls late in training
        kind: trend
        series: reward
        direction: down

  EXP08:
    paper: Visits stations C, A and B most, in that order.
    checks:
      - says: the three most visited stations are C, A, B in that order (test)
        kind: top
        phase: test
        stations: [C, A, B]
        ordered: true

  EXP09:
    paper: >-
      Goes to the station closest to its start whatever that station's pleasure, like
      EXP03.
    checks:
      - says: most of the time inside the station nearest its start (test)
        kind: in_nearest
        at_least: 0.5
      - says: in at least 90% of the test episodes, the same station as EXP03
        kind: same_stations_as
        experiment: EXP03
        at_least: 0.9

  EXP10:
    paper: Visits stations A and C.
    checks:
      - says: A and C are the two most visited stations (test)
        kind: top
        phase: test
        stations: [A, C]

  EXP11:
    paper: Visits stations B and C and avoids A and D.
    checks:
      - says: B and C are the two most visited stations (test)
        kind: top
        phase: test
        stations: [B, C]
      - says: avoids A and D (each under 1% of the test steps)
        kind: share
        phase: test
        stations: [A, D]
        each: true
        at_most: 0.01

  EXP12:
    paper: Goes to station B.
    checks:
      - says: B is the most visited station (test)
        kind: top_one_of
        phase: test
        stations: [B]

# Explanations shown when the report finds two experiments with identical test results
# (the check is the report's own, on the data: see groups.py). Shown only if it happens.
identical:
  - experiments: [EXP03, EXP09]
    why: >-
      Same policy: walk to the nearest station and stay. With the fast metabolism in the
      "same" world every station recharges exactly what a step costs (3), so inside a
      station the energy stays where it was and outside it falls by 3 per step; M1 and M2
      both learn to walk straight to the nearest station and stop there, M2's pleasure
      notwithstanding. The test is deterministic (greedy policy, fixed starts, energy 30),
      so the two agents spend the same steps in the same stations with the same energy, and
      test.csv holds no reward (where M2's liking would differ): the files are identical,
      not a bug.
