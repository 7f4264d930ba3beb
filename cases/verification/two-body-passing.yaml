# Two bodies on crossing paths (issue 5): a 2-D analogue of a ship passing
# over a submarine. A "ship" cylinder (D = 1 m) at y = 1 m moves at 1 m/s to
# +x, a "submarine" cylinder (D = 0.7 m) at y = -0.9 m at 0.5 m/s to -x,
# through still water (Re 100 for the ship); each carries its O-grid, and
# the two O-grids (to r = 1.5 m and 1.2 m) overlap and pass through each
# other's region at t = 5.3 s, over a fixed background of 0.125 m cells.
# Each step both grids move, the three grids are assembled again (each
# body cuts holes in the other grids; where grids overlap the finer cell
# solves), and uncovered cells take their donors' values.
# summary.json: flow.max_orphans, flow.max_continuity_error (per-cell mass
# balance, worst step), flow.max_fringe_imbalance (mass through each grid's
# fringe, worst step), flow.max_revived_cells; history.csv has the forces on
# both bodies and the assembly counts every step.
name: two-body-passing
description: two bodies on crossing paths, their grids passing through each other's region
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-14.0, -8.0, -0.05]
      max: [14.0, 8.0, 0.05]
      cells: [150, 72, 1]
      two_d: true
      stretching:
        x: {kind: core, from: -8.0, to: 8.0, core_cells: 128}
        y: {kind: core, from: -3.0, to: 3.0, core_cells: 48}
    patches:
      x_min: {type: far-field}
      x_max: {type: far-field}
      y_min: {type: far-field}
      y_max: {type: far-field}
  - name: ship
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 1.5
      n_around: 96
      first_cell_height: 0.01
      growth_ratio: 1.1
      thickness: 0.1
    transform: {translation: [-5.0, 1.0, 0.0]}
    patches:
      wall: {type: wall}
      outer: {type: overset}
    motion: {type: constant-velocity, velocity: [1.0, 0.0, 0.0]}
  - name: submarine
    generator:
      type: circle-o-grid
      radius: 0.35
      outer_radius: 1.2
      n_around: 80
      first_cell_height: 0.008
      growth_ratio: 1.1
      thickness: 0.1
    transform: {translation: [3.0, -0.9, 0.0]}
    patches:
      wall: {type: wall}
      outer: {type: overset}
    motion: {type: constant-velocity, velocity: [-0.5, 0.0, 0.0]}
flow:
  kinematic_viscosity: 0.01
time:
  mode: transient
  scheme: bdf2
  dt: 0.02
  steps: 400
output:
  interval: 50
