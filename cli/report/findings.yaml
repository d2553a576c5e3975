# The paper's findings (Berto et al. 2024, results and discussion), one entry per
# reference experiment, written as statements the report checks against the runs, and the
# paper's comparisons across experiments. docs/figures.md ("The paper's findings,
# checked") explains each kind of check, the statistics and the verdict rule.
#
# Each statement names the phase and the quantity the paper's evidence uses:
#   - which stations an agent visits: the paper's training heat maps -> TRAINING station
#     shares (train_station_visits.csv / train_visits.csv), on each seed;
#   - the drive: the paper's "average drive in 50 tests" figures -> the PER-TEST mean drive
#     (test.csv's mean_drive), i.e. the share of the tests whose mean drive is in a range;
#   - the learning curves: per-episode reward (train.csv) smoothed as the paper draws it,
#     means over windows of 100 episodes (`smoothing_window`).
#
# The paper's full text is not available where this file was written. `quote` holds the
# paper's words only where they were at hand (short fragments, as issue 27 quotes them);
# every other statement carries a `claim` (a paraphrase) and says so in `quote_status`.
#
# The thresholds were fixed from the wording (each has its `reason`), before looking at
# mindgraph's full-protocol runs, and are not to be tuned to make the runs agree: where the
# runs disagree, the report says so.
#
# Kinds of per-seed check (parameters; bounds are at_least / at_most / more_than):
#   share       phase (train | test), stations (names or "all"), bounds, each (true: every
#               listed station on its own; default: their sum): the share of the phase's
#               steps that ended inside the stations.
#   near        like share, for the steps inside a station or within near_cells of it.
#   top         phase, stations, ordered (default false), by (inside | near): the
#               len(stations) stations with the largest shares are these (in this order).
#   top_one_of  phase, stations, by: the station with the largest share is one of these.
#   test_drive  ranges ([lo, hi) pairs; hi "max" = the largest drive, included), bounds:
#               the share of the TESTS whose mean drive (test.csv) is in the ranges.
#   in_nearest  bounds: the share of test steps spent inside the station nearest the start.
#   same_stations_as  experiment, at_least: the fraction of test episodes whose
#               most-visited station is the same in both experiments (same seed, same start).
#   trend       series (reward | reward_per_step | steps), direction (down | not_down | up):
#               the mean over the last tenth of the training episodes against the mean over
#               the fifth tenth: lower (down), not lower (not_down), higher (up).
#   onset       near (a fraction of the training) and tolerance, or at_least: the episode
#               at which the smoothed reward starts to rise (docs/figures.md: the first
#               window after the curve's low point from which `onset_run` windows in a row
#               are above the low plus `onset_level` of the rise to the last tenth), as a
#               fraction of the training episodes.
#   converged   tolerance: |mean of the last tenth - mean of the ninth tenth| of the
#               per-episode reward is at most tolerance x the range of the smoothed curve.
#   plateau     span [from, to] (fractions of the training), tolerance: the means of
#               blocks of ten windows inside the span differ by at most tolerance x the
#               range of the smoothed curve.
#   not_scored  arithmetic: a claim any policy satisfies, or none can, in this model:
#               listed with the arithmetic, never scored.
# Comparisons (the `comparisons` list) are between the seed means of experiments, with a
# Welch 95% interval of the difference (not seed-by-seed pairing: the seeds of two
# experiments share nothing); their quantities and relations are in docs/figures.md.

near_cells: 2          # "near / close to a station": inside it or at most 2 cells away
smoothing_window: 100  # the paper's learning curves: windows of 100 episodes
onset_level: 0.2       # onset: above the low point + 20% of the rise ...
onset_run: 10          # ... for 10 windows in a row (1,000 episodes at the full protocol)
full_protocol: {episodes: 25000, max_steps: 5000, test_episodes: 50, test_max_steps: 8000}
verdict:               # over the seeds that could be measured (docs/figures.md)
  agrees_at_least: 0.8     # 4 or 5 of 5 seeds
  disagrees_at_most: 0.2   # 0 or 1 of 5 seeds; in between: mixed

# Ranges of the per-test mean drive D1 used below (the homeostatic band is 0 <= D1 < 1,
# the drive lies in [-30, 20]):
#   in homeostasis      0 <= D1 < 1     the band itself
#   near homeostasis   -3 <= D1 < 4     the band widened by 3, the cost of one fast step
#   a bit above         1 <= D1 < 10    above the band, nearer the band than the maximum
#   high               10 <= D1 <= 20   the upper half of the positive range
#   above               1 <= D1 <= 20   above the band
#   below             -30 <= D1 < 0     below the band
#   at the maximum     19 <= D1 <= 20   within the band's width (1) of the maximum
#   near the maximum   16 <= D1 <= 20   the maximum widened by 3, as "near homeostasis"

paraphrase: &para paraphrase (paper text not available here)
fragment: &frag fragment of the paper's words as issue 27 quotes it (full sentence not available here)

experiments:
  EXP01:
    paper: >-
      Stays near homeostasis most of the time, close to the stations; in training it stays
      near stations A and C; learns from about episode 13,000.
    statements:
      - id: drive-near-homeostasis
        says: most tests have a mean drive near homeostasis
        claim: the agent stays near homeostasis most of the time
        quote_status: *para
        reason: "most = more than half of the tests; near = [-3, 4), the band widened by 3"
        kind: test_drive
        ranges: [[-3, 4]]
        more_than: 0.5
      - id: train-near-stations
        says: in training, most steps are close to a station
        claim: it stays close to the stations (training heat map)
        quote_status: *para
        reason: "most = more than half of the training steps; close = within 2 cells"
        kind: near
        phase: train
        stations: all
        more_than: 0.5
      - id: train-near-A-C
        says: in training, A and C are the two stations it is most often near
        claim: in training it stays near stations A and C
        quote_status: *para
        reason: the two stations named are the two with the largest near-shares
        kind: top
        phase: train
        by: near
        stations: [A, C]
      - id: onset-13000
        says: the smoothed reward starts to rise at about episode 13,000
        claim: the agent learns from about episode 13,000
        quote_status: *para
        reason: "about = within a tenth of the training (2,500 episodes) of 13,000 (52%)"
        kind: onset
        near: 0.52
        tolerance: 0.10
      - &converged
        id: converged
        says: the reward curve has converged by the end of training
        claim: all agents converge
        quote_status: *para
        reason: "converged = the last tenth's mean reward within 10% of the curve's range of the ninth tenth's"
        kind: converged
        tolerance: 0.10

  EXP02:
    paper: >-
      Stays close to homeostasis, usually a bit above it, close to or inside the stations;
      closer to homeostasis than EXP01.
    statements:
      - id: drive-near-homeostasis
        says: most tests have a mean drive near homeostasis
        claim: the agent stays close to homeostasis
        quote_status: *para
        reason: "most = more than half of the tests; near = [-3, 4), the band widened by 3"
        kind: test_drive
        ranges: [[-3, 4]]
        more_than: 0.5
      - id: drive-a-bit-above
        says: most tests have a mean drive a bit above homeostasis
        quote: a bit above
        quote_status: *frag
        reason: "usually = more than half of the tests; a bit above = [1, 10): above the band, nearer it than the maximum 20 (no cap at +4)"
        kind: test_drive
        ranges: [[1, 10]]
        more_than: 0.5
      - id: train-near-stations
        says: in training, most steps are close to or inside a station
        claim: it stays close to or inside the stations (training heat map)
        quote_status: *para
        reason: "most = more than half of the training steps; close = within 2 cells"
        kind: near
        phase: train
        stations: all
        more_than: 0.5
      - *converged

  EXP03:
    paper: >-
      Struggles to stay in homeostasis (negative drive) and stays inside the station
      closest to where it starts; its reward improves only at the end of training.
    statements:
      - id: drive-negative
        says: the drive is negative / out of homeostasis in most tests
        claim: the agent struggles to stay in homeostasis; its drive is negative
        quote_status: *para
        kind: not_scored
        arithmetic: >-
          Any policy satisfies it. Fast metabolism costs 3 per step and every station of
          the "same" world recharges 3, so inside a station the energy stays where it was
          and outside it falls by 3 a step; a test starts at energy 30 (D1 = 0), so D1 <= 0
          at every step whatever the policy, and D1 = 0 can last only if the first move
          ends inside a station: 6 of the 50 fixed starts, (3,2) (6,3) (13,6) (16,13)
          (1,16) (4,16), are one move from a station. At least 44 of 50 tests have a
          negative mean drive for every policy.
      - id: test-nearest-station
        says: most test steps are inside the station nearest the start
        claim: it stays inside the station closest to where it starts
        quote_status: *para
        reason: "most = more than half of the test steps (measured on test: training starts are not recorded)"
        kind: in_nearest
        more_than: 0.5
      - id: onset-at-the-end
        says: the smoothed reward starts to rise only in the last fifth of training
        claim: its reward improves only at the end of training
        quote_status: *para
        reason: "the end = the last fifth of the training episodes (onset at 80% or later)"
        note: >-
          The per-episode reward of EXP03 and EXP09 can only fall as the agent learns:
          reaching a station keeps it alive at D1 < 0, where every step's reward is D1, so
          longer episodes (train.csv steps) sum more negative rewards; the reward per step
          barely moves.
        kind: onset
        at_least: 0.80
      - <<: *converged
        note: >-
          As for EXP03's onset: the agent that learns to reach a station lives longer at
          D1 < 0; its episodes keep lengthening to the end of training (train.csv steps),
          so its episode reward keeps falling.

  EXP04:
    paper: >-
      Either in homeostasis or at the maximum positive drive (or close enough), near
      station A (the lowest recharge); learns from about episode 10,000.
    statements:
      - id: drive-homeostasis-or-max
        says: most tests have a mean drive in or near homeostasis, or at or near the maximum
        quote: or close enough
        quote_status: *frag
        reason: "most = more than half of the tests; 'or close enough' widens both: [-3, 4) and [16, 20]"
        kind: test_drive
        ranges: [[-3, 4], [16, max]]
        more_than: 0.5
      - id: train-near-A
        says: in training, A is the station it is most often near
        claim: it stays near station A, the lowest recharge
        quote_status: *para
        reason: the station named has the largest near-share
        kind: top_one_of
        phase: train
        by: near
        stations: [A]
      - id: onset-10000
        says: the smoothed reward starts to rise at about episode 10,000
        claim: the agent learns from about episode 10,000
        quote_status: *para
        reason: "about = within a tenth of the training (2,500 episodes) of 10,000 (40%)"
        kind: onset
        near: 0.40
        tolerance: 0.10
      - *converged

  EXP05:
    paper: >-
      In homeostasis, with more negative drives than EXP02; near station D or B, never at
      A.
    statements:
      - id: drive-near-homeostasis
        says: most tests have a mean drive near homeostasis
        claim: the agent stays in homeostasis
        quote_status: *para
        reason: "most = more than half of the tests; near = [-3, 4), the band widened by 3"
        kind: test_drive
        ranges: [[-3, 4]]
        more_than: 0.5
      - id: train-near-D-or-B
        says: in training, D or B is the station it is most often near
        claim: it stays near station D or B
        quote_status: *para
        reason: the station with the largest near-share is one of those named
        kind: top_one_of
        phase: train
        by: near
        stations: [D, B]
      - id: train-never-A
        says: in training, under 1% of the steps are inside A
        claim: it is never at station A (training heat map)
        quote_status: *para
        reason: "never = below the share a uniform visitor gives a 2 x 2 station (4 of 400 cells = 1%)"
        note: >-
          The training shares pool every training step, the exploring ones included
          (epsilon falls linearly from 1 to 0.01 over the episodes), as a heat map of all
          training visits does.
        kind: share
        phase: train
        stations: [A]
        at_most: 0.01
      - *converged

  EXP06:
    paper: Stays in station B (the highest recharge), at the maximum positive drive.
    statements:
      - id: train-inside-B
        says: in training, most steps are inside B
        claim: it stays in station B, the highest recharge
        quote_status: *para
        reason: "stays in = more than half of the training steps"
        kind: share
        phase: train
        stations: [B]
        more_than: 0.5
      - id: drive-maximum
        says: most tests have a mean drive at the maximum
        claim: its drive is at the maximum positive value
        quote_status: *para
        reason: "stated without a qualifier, read as most (more than half) of the tests; at the maximum = [19, 20]"
        kind: test_drive
        ranges: [[19, max]]
        more_than: 0.5
      - *converged

  EXP07:
    paper: >-
      In training stays inside station C (the highest pleasure) most of the time; in the
      tests below homeostasis in most experiments; its training reward drops late.
    statements:
      - id: train-inside-C
        says: in training, most steps are inside C
        claim: in training it stays inside C, the highest pleasure, most of the time
        quote_status: *para
        reason: "most of the time = more than half of the training steps (a training heat-map claim)"
        kind: share
        phase: train
        stations: [C]
        more_than: 0.5
      - id: drive-below
        says: most tests have a mean drive below homeostasis
        quote: below homeostasis in most experiments
        quote_status: *frag
        reason: "most = more than half of the tests; below = D1 < 0"
        kind: test_drive
        ranges: [[-30, 0]]
        more_than: 0.5
      - id: reward-drops
        says: the reward per episode falls late in training
        claim: its training reward gets worse over time (the drop EXP10 overcomes)
        quote_status: *para
        reason: the last tenth's mean reward is below the fifth tenth's
        kind: trend
        series: reward
        direction: down
      - *converged

  EXP08:
    paper: >-
      Visits stations C, A and B most, in that order (training); a high drive in the tests;
      its reward plateaus from about episode 5,000 to almost 24,000.
    statements:
      - id: train-order-C-A-B
        says: in training, the three most visited stations are C, A, B in that order
        quote: C, A and B, respectively
        quote_status: *frag
        reason: the order named is the order of the three largest training shares
        kind: top
        phase: train
        stations: [C, A, B]
        ordered: true
      - id: drive-high
        says: most tests have a high mean drive
        claim: its drive in the tests is high
        quote_status: *para
        reason: "most = more than half of the tests; high = [10, 20], the upper half of the positive range"
        kind: test_drive
        ranges: [[10, max]]
        more_than: 0.5
      - id: plateau-5000-24000
        says: the smoothed reward is flat from episode 5,000 to almost 24,000 (20% to 95% of training)
        claim: its reward plateaus from episode 5,000 to almost 24,000
        quote_status: *para
        reason: "span 20% to 95% of the training; flat = blocks of 1,000 episodes within 20% of the curve's range"
        kind: plateau
        span: [0.20, 0.95]
        tolerance: 0.20
      - *converged

  EXP09:
    paper: >-
      Goes to the station closest to its start whatever that station's pleasure, like
      EXP03; its drive above homeostasis.
    statements:
      - id: test-nearest-station
        says: most test steps are inside the station nearest the start
        claim: it goes to the station closest to its start whatever its pleasure
        quote_status: *para
        reason: "most = more than half of the test steps (measured on test: training starts are not recorded)"
        kind: in_nearest
        more_than: 0.5
      - id: same-stations-as-EXP03
        says: in at least 90% of the tests, the same station as EXP03
        claim: it behaves like EXP03
        quote_status: *para
        reason: "like = the same most-visited station in nine tests of ten or more"
        kind: same_stations_as
        experiment: EXP03
        at_least: 0.9
      - id: drive-above
        says: the drive is above homeostasis in the tests
        claim: its drive is above homeostasis
        quote_status: *para
        kind: not_scored
        arithmetic: >-
          No policy can satisfy it. Fast metabolism costs 3 per step and every station of
          the "same" world recharges 3: a test starts at energy 30 (D1 = 0), inside a
          station the energy stays where it was, outside it falls by 3, so the energy never
          exceeds 30 and D1 <= 0 at every step of every test.
      - <<: *converged
        note: >-
          As for EXP03's onset: the agent that learns to reach a station lives longer at
          D1 < 0; its episodes keep lengthening to the end of training (train.csv steps),
          so its episode reward keeps falling.

  EXP10:
    paper: >-
      Visits stations A and C; in homeostasis in most tests; overcomes the drop in reward
      that EXP07 shows; better than EXP04 and EXP07.
    statements:
      - id: train-A-and-C
        says: in training, A and C are the two most visited stations
        claim: it visits stations A and C
        quote_status: *para
        reason: the two stations named have the two largest training shares
        kind: top
        phase: train
        stations: [A, C]
      - id: drive-in-homeostasis
        says: most tests have a mean drive in homeostasis
        claim: it stays in homeostasis in most tests
        quote_status: *para
        reason: "most = more than half of the tests; in homeostasis = [0, 1), the band itself"
        kind: test_drive
        ranges: [[0, 1]]
        more_than: 0.5
      - id: reward-no-drop
        says: the reward per episode does not fall late in training
        claim: it overcomes the drop in reward that EXP07 shows
        quote_status: *para
        reason: the last tenth's mean reward is not below the fifth tenth's
        kind: trend
        series: reward
        direction: not_down
      - *converged

  EXP11:
    paper: >-
      Visits stations B and C; its drive above homeostasis; the best reward per episode;
      between EXP05 and EXP08.
    statements:
      - id: train-B-and-C
        says: in training, B and C are the two most visited stations
        claim: it visits stations B and C
        quote_status: *para
        reason: the two stations named have the two largest training shares
        kind: top
        phase: train
        stations: [B, C]
      - id: drive-above
        says: most tests have a mean drive above homeostasis
        claim: its drive is above homeostasis
        quote_status: *para
        reason: "read as most (more than half) of the tests; above = [1, 20]"
        kind: test_drive
        ranges: [[1, max]]
        more_than: 0.5
      - *converged

  EXP12:
    paper: >-
      Goes to station B; its drive at the maximum in many cases; similar to EXP06.
    statements:
      - id: train-B-most
        says: in training, B is the most visited station
        claim: it goes to station B
        quote_status: *para
        reason: the station named has the largest training share
        kind: top_one_of
        phase: train
        stations: [B]
      - id: drive-maximum-many
        says: many tests have a mean drive at the maximum
        quote: in many cases
        quote_status: *frag
        reason: "many = at least a quarter of the tests (fewer than most, more than a few); at the maximum = [19, 20]"
        kind: test_drive
        ranges: [[19, max]]
        at_least: 0.25
      - *converged

# Comparisons across experiments: seed means with a Welch 95% interval of the difference.
# quantity:
#   drive_distance   per run, the mean over the tests of the distance of the test's mean
#                    drive from the band [0, 1) (0 inside it): lower = closer to homeostasis
#   mean_test_drive  per run, the mean of the tests' mean drives
#   late_reward      per run, the mean per-episode reward over the second half of training
#   reward_spread    per run, the mean over the second half of the std of the reward within
#                    each 100-episode window (the band the paper draws): lower = more stable
#   final_reward     per run, the mean per-episode reward over the last tenth of training
# relation:
#   less [a, b]        a's mean is lower than b's
#   greater [a, b]     a's mean is higher than b's
#   between [x, a, b]  x's mean lies between a's and b's (both differences resolved)
#   similar [a, b]     the interval of the difference lies within +-margin
#   increasing [...]   each experiment's mean is lower than the next one's
#   highest [x, ...]   x's mean is higher than every other listed experiment's
comparisons:
  - id: EXP02-closer-than-EXP01
    experiments: [EXP02, EXP01]
    says: EXP02's test drives are closer to homeostasis than EXP01's
    claim: EXP02 stays closer to homeostasis than EXP01
    quote_status: *para
    reason: closer = a lower mean distance of the per-test mean drive from the band
    quantity: drive_distance
    relation: less
  - id: EXP05-more-negative-than-EXP02
    experiments: [EXP05, EXP02]
    says: EXP05's mean test drive is lower than EXP02's
    claim: EXP05 shows more negative drives than EXP02
    quote_status: *para
    reason: more negative = a lower mean of the per-test mean drives
    quantity: mean_test_drive
    relation: less
  - id: EXP10-better-than-EXP04
    experiments: [EXP10, EXP04]
    says: EXP10's test drives are closer to homeostasis than EXP04's
    claim: EXP10 does better than EXP04
    quote_status: *para
    reason: better read as better control of the drive (the paper's test figure is the drive)
    quantity: drive_distance
    relation: less
  - id: EXP10-better-than-EXP07
    experiments: [EXP10, EXP07]
    says: EXP10's test drives are closer to homeostasis than EXP07's
    claim: EXP10 does better than EXP07
    quote_status: *para
    reason: better read as better control of the drive (the paper's test figure is the drive)
    quantity: drive_distance
    relation: less
  - id: EXP11-between-EXP05-EXP08
    experiments: [EXP11, EXP05, EXP08]
    says: EXP11's mean test drive lies between EXP05's and EXP08's
    claim: EXP11's drive lies between those of EXP05 and EXP08
    quote_status: *para
    reason: between = both differences resolved, on the two sides
    quantity: mean_test_drive
    relation: between
  - id: EXP12-similar-to-EXP06
    experiments: [EXP12, EXP06]
    says: EXP12's mean test drive is within 3 of EXP06's
    claim: EXP12 behaves similarly to EXP06
    quote_status: *para
    reason: similar = the interval of the difference inside +-3, the closeness used for 'near homeostasis'
    quantity: mean_test_drive
    relation: similar
    margin: 3
  - &slower
    id: slower-easier-M1-same
    experiments: [EXP01, EXP02, EXP03]
    says: M1, same world - the test drives' distance from homeostasis grows slow < regular < fast
    quote: the slower the metabolism, the easier to control the drive
    quote_status: *frag
    reason: easier to control = a lower mean distance of the per-test mean drive from the band
    quantity: drive_distance
    relation: increasing
  - <<: *slower
    id: slower-easier-M1-different
    experiments: [EXP04, EXP05, EXP06]
    says: M1, different world - the test drives' distance from homeostasis grows slow < regular < fast
  - <<: *slower
    id: slower-easier-M2-same
    experiments: [EXP07, EXP08, EXP09]
    says: M2, same world - the test drives' distance from homeostasis grows slow < regular < fast
  - <<: *slower
    id: slower-easier-M2-different
    experiments: [EXP10, EXP11, EXP12]
    says: M2, different world - the test drives' distance from homeostasis grows slow < regular < fast
  - id: EXP06-higher-than-EXP03
    experiments: [EXP06, EXP03]
    says: EXP06's reward curve is higher than EXP03's (second half of training)
    claim: EXP06's reward curve is higher than EXP03's
    quote_status: *para
    reason: higher = a larger mean per-episode reward over the second half of training
    quantity: late_reward
    relation: greater
  - id: EXP06-more-stable-than-EXP03
    experiments: [EXP06, EXP03]
    says: EXP06's reward curve is more stable than EXP03's (second half of training)
    claim: EXP06's reward curve is more stable than EXP03's
    quote_status: *para
    reason: more stable = a smaller spread of the reward within the 100-episode windows, second half
    quantity: reward_spread
    relation: less
  - id: EXP11-best-reward
    experiments: [EXP11, EXP01, EXP02, EXP03, EXP04, EXP05, EXP06, EXP07, EXP08, EXP09, EXP10, EXP12]
    says: EXP11 has the highest reward per episode at the end of training
    claim: EXP11 obtains the best reward per episode
    quote_status: *para
    reason: best = the highest mean per-episode reward over the last tenth of training, among the twelve
    quantity: final_reward
    relation: highest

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
