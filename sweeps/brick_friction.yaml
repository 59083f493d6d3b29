# The brick of problems/brick.yaml over friction and distance: 3 x 2 = 6 variants.
# `cto batch sweeps/brick_friction.yaml` writes sweeps/brick_friction/ (one MCAP per variant,
# summary.csv); run it again and the variants already there are not solved again.
name: brick_friction
description: Brick pushed 0.4 m or 0.5 m with friction coefficient 0.3, 0.5 or 0.7 at every corner.
problem: ../problems/brick.yaml     # relative to this file

grid:                               # every combination; `variants: [{path: value, ...}, ...]` lists them instead
  "contacts[*].friction": [0.3, 0.5, 0.7]
  final.q.x: [0.4, 0.5]

warm_start: false                   # true: start each variant from its nearest solved neighbour
