# Free-stream preservation on a refined background (issue 7): a uniform
# stream (1, 0, 0.2) m/s through a refined-box background of three levels
# (0.5, 0.25 and 0.125 m cells, joined face to face at 2:1, the cells beside
# a finer level polyhedra with split faces), with a symmetry plane at y = 0
# and a yawed Cartesian patch overset inside the finest level. The stream is
# an exact solution of the discrete equations on every cell shape, so it must
# stay uniform to round-off, on 1 and 2 ranks.
# summary.json: flow.max_velocity_deviation (relative to |U|)
name: uniform-flow-refined
description: uniform stream through a 3-level refined background with a yawed overset patch
grids:
  - name: background
    generator:
      type: refined-box
      min: [0, 0, 0]
      max: [8, 4, 4]
      cells: [16, 8, 8]
      boxes:
        - {min: [2, 0, 1], max: [6, 2.5, 3]}
        - {min: [3, 0, 1.5], max: [5, 1.5, 2.5]}
    patches:
      y_min: {type: symmetry}
  - name: patch
    generator:
      type: cartesian-box
      min: [3.2, 1.0, 1.2]
      max: [4.8, 2.2, 2.8]
      cells: [6, 5, 6]
    transform: {yaw_deg: 20}
    patches:
      x_min: {type: overset}
      x_max: {type: overset}
      y_min: {type: overset}
      y_max: {type: overset}
      z_min: {type: overset}
      z_max: {type: overset}
flow:
  kinematic_viscosity: 0.01
  free_stream: [1.0, 0.0, 0.2]
  initial_velocity: [1.0, 0.0, 0.2]
time:
  mode: transient
  dt: 0.05
  steps: 5
verification:
  type: uniform-flow
