# Free-stream preservation on moving overset grids (issue 5): a uniform
# stream (1, 0.5) m/s through a Cartesian background with a skewed patch
# over it that oscillates by (1.0, 0.6) m and turns back and forth by 30
# degrees. Every step the patch's cells move rigidly (mesh-motion fluxes
# from the faces' swept volumes, which close on every cell: the geometric
# conservation law), the grids are assembled again where the patch now is,
# and background cells the patch uncovers take their values from donors
# before they enter the systems. Linear interpolation reproduces the
# stream, so it must stay uniform to round-off in every field and receptor
# cell. freestream-moving-one-grid.yaml moves a lone grid.
# summary.json: flow.max_velocity_deviation (relative to |U|),
# flow.max_orphans, flow.max_revived_cells, flow.motion
name: freestream-moving
description: uniform stream through an oscillating, turning overset patch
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
      distortion: 0.05
    transform: {yaw_deg: 30}
    patches:
      x_min: {type: overset}
      x_max: {type: overset}
      y_min: {type: overset}
      y_max: {type: overset}
    motion:
      type: harmonic
      centre: [0.0, 0.0, 0.0]
      amplitude: [1.0, 0.6, 0.0]
      frequency: 0.25
      rotation_axis: [0.0, 0.0, 1.0]
      rotation_amplitude_deg: 30
      rotation_phase_deg: 60
flow:
  kinematic_viscosity: 0.01
  free_stream: [1.0, 0.5, 0.0]
  initial_velocity: [1.0, 0.5, 0.0]
time:
  mode: transient
  scheme: bdf2
  dt: 0.05
  steps: 80
verification:
  type: uniform-flow
