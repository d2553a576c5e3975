// The grid world's documentation, which `mindgraph worlds --markdown` puts into
// docs/worlds.md around the tables it makes from the manifest's keys (world_yaml.cpp):
// what a reader needs beyond the keys, written once here.
#include "mindgraph/grid/world_yaml.hpp"

namespace mindgraph::grid {

std::string grid_world_doc() {
  return R"md(The environment of the motivational model ([model.md](model.md) specifies it: Berto et al. 2024, the authors'
notebooks): a grid, physiological needs that decay every step, and recharge stations that
restore them. This page is the reference of the `world:` section of an architecture file,
of the world's dynamics, of what the agent perceives, of the feature vector and of the
weight files. The world itself (cells, stations, needs, motion, what can be perceived of it,
the `world:` YAML and the weight-file format) is the library `mindgraph::grid`
(`worlds/grid/`, headers `mindgraph/grid/*.hpp`). The agent's side of the model lives with
its codelets in `mindgraph::codelets` (`codelets/`), each function written once and called
by the codelets and by the fused benchmark loop alike: the feature vector
(`mindgraph/codelets/learning/features.hpp`), the learner's arithmetic
(`learning/linear_q.hpp`), the selection and epsilon schedule (`learning/exploration.hpp`),
the drive (`drive/drive.hpp`), the rewards (`reward/reward.hpp`) and the liking
(`liking/liking.hpp`). The drive's homeostatic level is the need's `homeostasis` here, its
one source.

```yaml
world:
  type: grid                    # the world type (required in an architecture file)
  name: different               # free text; default: inferred (below)
  size: [20, 20]                # [width, height]; or width: 20, height: 20
  metabolism: slow              # slow (0.1) | regular (1) | fast (3) | a positive number
  energy: {max: 50, min: 0, homeostasis: 30, initial: [0, 50]}
  preset: different             # same | different: the model's four stations
  recharge: [1, 4, 3, 2]        # one value per station, in station order
  pleasure: [3, 2, 4, 1]        # one value per station, in station order
  field_of_view: 6
  distance: euclidean           # euclidean | manhattan
  slip_probability: 0
```

Every key is optional. No `world:` section (or an empty one) is the model's "same" world
with regular metabolism.)md";
}

std::string grid_world_notes() {
  return R"md(### The order of the keys

Keys are applied in this order, so later ones override: size; `needs`; `energy` (need 0);
`metabolism` (need 0's decay); the stations (`stations` or `preset`); `recharge`;
`pleasure`; the rest.

### Needs

```yaml
world:
  type: grid
  needs:
    - {name: energy, max: 50, min: 0, homeostasis: 30, decay: slow, initial: [0, 50]}
    - {name: water, max: 10, min: 0, homeostasis: 5, decay: 0.5}
```

The first need is the model's energy: `metabolism:` and `energy:` refer to it. The drive
features (D1, D2, ...) follow the order of the needs.

### Stations

```yaml
world:
  type: grid
  needs: [{name: energy}, {name: water, max: 10, homeostasis: 5, decay: 0.5}]
  stations:
    - {name: A, corner: [4, 2], recharge: 3, pleasure: 3}
    - name: Well
      corner: [9, 5]
      size: [3, 1]
      recharge: 2
      need: water
      closed: [{from: 100, to: 200, period: 1000}]
```

Stations must lie inside the grid, must not overlap and must have distinct names.

**Closed windows.** `{from, to, period}`: the station gives no recharge on the episode steps
with 0-based index k (the k-th step since the episode's start) in `[from, to)`; with
`period > 0` also in `[from + n*period, to + n*period)` for every n >= 1. `period` 0 (the
default) means once. Requires 0 <= from < to and period 0 or >= to - from. A closed station
still has its pleasure (liking is about the percept, not about need satisfaction) and is
still perceived.

### The reference worlds

The model's 20 x 20 world (model.md section 3); one need, energy: max 50, min 0, homeostasis 30, initial 0..50.

| station | corner `[x0, y0]` | paper's (y0, x0) | recharge, same | recharge, different | pleasure |
|---|---|---|---|---|---|
| A | [4, 2] | (2, 4) | 3 | 1 | 3 |
| B | [13, 4] | (4, 13) | 3 | 4 | 2 |
| C | [2, 16] | (16, 2) | 3 | 3 | 4 |
| D | [15, 14] | (14, 15) | 3 | 2 | 1 |

In code: `reference_world(Metabolism::Slow, WorldKind::Different)` (EXP04 / EXP10).
The experiment files write it as `world: {preset: different, metabolism: slow}` or, with
the shorthands, `world: {metabolism: slow, recharge: [1, 4, 3, 2], pleasure: [3, 2, 4, 1]}`.

### Errors

Every problem of a `world:` section is reported at once, in file order, each with the
file, line, column and YAML path, what was found and what was expected, and a "did you
mean" for near-miss names:

```
exp.yaml:2:15: error: at 'world.metabolism': found 'slo'; expected slow (0.1), regular (1), fast (3) or a positive number; did you mean 'slow'?
exp.yaml:8:25: error: at 'world.stations[1].corner': station 'B' (x 5..6, y 3..4) overlaps station 'A' (x 4..5, y 2..3, world.stations[0].corner); expected stations on disjoint cells
exp.yaml:9:25: error: at 'world.stations[2].corner': station 'C' at corner [19, 2] with size [2, 2] covers x 19..20, y 2..3, outside the 20 x 20 grid; expected cells within x 0..19, y 0..19
exp.yaml:10:13: error: at 'world.pleasure': found 2 values; expected 3 numbers, one per station (A, B, C)
exp.yaml:11:3: error: at 'world.colour': unknown key 'colour'; expected one of type, name, size, ...
```

Rejected: unknown keys; wrong types; NaN and infinities; non-positive sizes; stations
outside the grid, overlapping or with duplicate names; recharge/pleasure lists whose
length is not the station count; a negative recharge; a metabolism that is neither a name
nor a positive number; a slip probability outside [0, 1]; a negative field of view; an
unknown need in a station; zero or more than 4 needs; duplicate need names; max <= min, a
homeostasis outside [min, max], an initial range outside [min, max]; malformed closed
windows.

### Coordinates and actions

Cells are `(x, y)`, `x` in `0..width-1`, `y` in `0..height-1`; `(0, 0)` is the lowest
corner. Actions, in the order of the weight rows:

| index | action | move |
|---|---|---|
| 0 | Stop | none |
| 1 | Up | y + 1 |
| 2 | Down | y - 1 |
| 3 | Left | x - 1 |
| 4 | Right | x + 1 |

A move that would leave the grid leaves the agent where it is (the step still costs its
decay).

### Dynamics

#### One step

`apply_action(cfg, state, action, slip_rng)`, in the model's order:

1. **Slip** (only when `slip_probability > 0` and a random stream is given): one
   `uniform()` draw; if it is below `slip_probability`, one `uniform_int(0, 3)` draw `r`
   picks the replacement among the four other actions: `r` if `r < action`, else `r + 1`.
   With `slip_probability: 0` nothing is drawn, so a deterministic world consumes no
   randomness.
2. **Move**, clamped at the border.
3. **Decay**: every need's level -= its decay, in place (never clamped at 0).
4. **Recharge and cap**: every need's level = min(max, level + recharge), the recharge being
   the occupied station's (after the move) when it serves this need and is open at this
   step, else 0.
5. **Death**: dead when some need's level is <= its min. Then step += 1.

Visits are counted by the caller (the run protocol), after the step.

The arithmetic is the authors': energy is a double updated step by step. 30 - 0.1 x 300
done as 300 subtractions is -1.574e-13, not 0, so a slow agent that never recharges dies
at step 300 (at step 299 its energy is 0.0999999999998426). Exact replays depend on this.

#### Episode starts

`reset(cfg, state, rng)` draws, in this order (it fixes what a seed means): each need's
level, `uniform_int(initial_min, initial_max)`, needs in order; then
`x = uniform_int(0, width - 1)`; then `y = uniform_int(0, height - 1)`. The episode starts
at step 0, alive: death is decided only by a step, as in the authors' loop, so an agent
that starts at energy 0 inside a station can survive.

`place(cfg, state, x, y, levels)` starts at a given cell with given levels (no
randomness); `place_at_homeostasis(cfg, state, x, y)` puts every need at its homeostasis
(energy 30, D1 = 0: the model's test start). The 50 fixed test starts are `kTestStarts` in
`mindgraph/grid/test_starts.hpp`, as `(x, y)`, in the model's order.

One random stream serves the resets and exploration (and slips), as in the authors' code:
the run's seeded `mindgraph::Rng`.

### Perception

- **In a station**: the first station (in station order) whose block holds the cell.
- **Distance** to a station: to its centre `(x0 + (width-1)/2, y0 + (height-1)/2)`, which
  is the model's `(x0 + 0.5, y0 + 0.5)` for 2 x 2 blocks. It counts as 0 ("at the station")
  on the block's own cells and when it is below 1 (Euclidean) or at most 1 (Manhattan).
  For 2 x 2 blocks these rules say the same thing: exactly the four cells.
- **The two readings** of the distance: `distance: euclidean` (the paper's text and the code
  that produced the published weights; the default) and `distance: manhattan` (the
  authors' final public notebooks). Switch per file (`world: {distance: manhattan}`) or on
  the command line (`--set world.distance=manhattan`). See docs/readings.md for every place
  where the paper and the code differ.
- **Nearest station** and **MinDist**: the first station, in station order, with a strictly
  smaller distance; ties go to the earlier station.
- **Direction bits** toward the nearest station, named after the move that approaches it:
  Right = x < x0, Left = x > x0 + width - 1, Up = y < y0, Down = y > y0 + height - 1.
  Within the station's columns (rows) the Left/Right (Up/Down) bits are 0.
- **See bits**: 1 when the station's distance is <= `field_of_view`.
- **Drive**: D = level - homeostasis per need (D1 for energy, in [-30, 20] in the model).
- **Rewards**: R1(D1) = D1 below homeostasis (D1 < 0), 1 in it (0 <= D1 < 1),
  -0.5 D1 above (D1 >= 1). M2: R2 = R1 + L_j, L_j the pleasure of the station the agent is
  in after the move (0 outside).

### Features

In this fixed order (it fixes the columns of the weight files):

| group | features | count in the model's world |
|---|---|---|
| drive | D1 (.. Dn, one per need), signed or absolute | 1 |
| min_dist | MinDist | 1 |
| direction | Up, Down, Left, Right | 4 |
| see | SeeA .. SeeD (one per station, in station order) | 4 |
| onehot_y | Y0 .. Y19 (height) | 20 |
| onehot_x | X0 .. X19 (width) | 20 |

All groups: 50 features (the published M2 weights). Without the See bits: 46 (the
published M1 weights). Each group can be switched off; the order never changes. The groups
are the params of the `learning.grid_features` codelet (`drive_mode: signed | absolute |
off`, `min_dist`, `direction`, `see`, `onehot_y`, `onehot_x`), their one reading
`learning::feature_layout()`; the values are `learning::write_features()`
(`mindgraph/codelets/learning/features.hpp`), which the codelet and the fused benchmark loop
both call.

### Weight files

The authors' format: 5 lines, one per action (Stop, Up, Down, Left, Right); each line that
action's weights, comma-separated, in the feature order above. Reading accepts spaces
around numbers, `\r\n` and trailing empty lines, and rejects, naming the file, line and
column: a missing or empty file, binary content, a wrong number of lines, a line whose
count differs from the architecture's feature layout (both counts and the layout named:
`line 3 has 46 weights, the architecture's feature layout has 50 (D1, MinDist, Up, Down,
Left, Right, SeeA, SeeB, SeeC, SeeD, Y0..Y19, X0..X19)`), a field that is not a number, NaN
and infinities. Writing uses the shortest text that reads back to the same double, to a
temporary file renamed into place.

The published weights (EXP01..EXP12) are not in this repository; docs/readings.md says how
to get and replay them.

### The learner's arithmetic

`mindgraph/codelets/learning/linear_q.hpp` and `exploration.hpp`: Q(s, a) = sum of w(a, i) f(i) in feature order, from +0.0,
no FMA (exact zeros skipped, which keeps the bits of the dense loop); greedy ties go to the
lowest action; the update is w(a) += (alpha (target - Q(s, a))) f(s) with
target = r + gamma max Q(s', .) (the authors bootstrap even on the dying step;
`Terminal::Proper` uses r alone there). Epsilon-greedy draws one `uniform()` for the
explore test and, when exploring, one `uniform_int(0, 4)`. Epsilon falls by
1 / total_episodes after each episode, by repeated subtraction as the authors' code does,
to its floor 0.01 (reached after 24,750 of 25,000 episodes). Weights start uniform, drawn
row by row (action by action), feature by feature: U(0.001, 0.009) (paper) or U(0, 0.01)
(code).)md";
}

}  // namespace mindgraph::grid
