# Free-stream preservation on overset grids: a uniform stream (1, 0.5) m/s
# through a Cartesian background with a patch rotated by 30 degrees over it.
# The stream is an exact solution of the discrete equations on each grid, and
# linear interpolation reproduces it in the receptor rows, so it must stay
# uniform to round-off in every field and receptor cell.
# summary.json: flow.max_velocity_deviation (relative to |U|), assembly
name: uniform-flow-overset
description: uniform stream through a rotated overset patch
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-5.0, -5.0, -0.05]
      max: [5.0, 5.0, 0.05]
      cells: [40, 40, 1]
      two_d: true
    patches:
      x_min: {type: far-field}
      x_max: {type: far-field}
      y_min: {type: far-field}
      y_max: {type: far-field}
  - name: patch
    generator:
      type: cartesian-box
      min: [-1.5, -1.5, -0.05]
      max: [1.5, 1.5, 0.05]
      cells: [24, 24, 1]
      two_d: true
    transform: {yaw_deg: 30}
    patches:
      x_min: {type: overset}
      x_max: {type: overset}
      y_min: {type: overset}
      y_max: {type: overset}
flow:
  kinematic_viscosity: 0.01
  free_stream: [1.0, 0.5, 0.0]
  initial_velocity: [1.0, 0.5, 0.0]
time:
  mode: transient
  dt: 0.05
  steps: 20
verification:
  type: uniform-flow
