# Another grid size: M1 in a 30 x 30 world, docs/model.md's four stations moved to the same
# relative places (corners x 1.5), "same" recharge 3, regular metabolism. The features grow
# with the grid: D1, MinDist, 4 direction bits, 4 See bits, 30 one-hot Y, 30 one-hot X = 70.
# The test phase uses the 50 fixed starts of docs/model.md section 9 (all inside x, y 0..19).
extends: ../m1.yaml
name: GRID30
description: M1 in a 30 x 30 world (70 features), same world, regular metabolism

world:
  size: [30, 30]
  stations:
    - {name: A, corner: [6, 3], recharge: 3, pleasure: 3}
    - {name: B, corner: [20, 6], recharge: 3, pleasure: 2}
    - {name: C, corner: [3, 24], recharge: 3, pleasure: 4}
    - {name: D, corner: [23, 21], recharge: 3, pleasure: 1}
