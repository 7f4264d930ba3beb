# Free-stream preservation on a moving grid (issue 5): a uniform stream
# (1, 0.5) m/s through a square grid that oscillates in x and y and turns
# back and forth by 20 degrees about its centre. The mesh-motion fluxes come
# from the faces' swept volumes, which close on every cell (the geometric
# conservation law), and earlier fluxes are carried to the turned faces, so
# the stream is an exact solution of the discrete equations: it must stay
# uniform to round-off while the grid moves (the far field gives the stream
# on every side). One grid for now; moving overset grids come with
# re-assembly every step.
# summary.json: flow.max_velocity_deviation (relative to |U|)
name: freestream-moving
description: uniform stream through an oscillating and turning grid
grids:
  - name: box
    generator:
      type: cartesian-box
      min: [-2.0, -2.0, -0.05]
      max: [2.0, 2.0, 0.05]
      cells: [24, 24, 1]
      two_d: true
      distortion: 0.05
    patches:
      x_min: {type: far-field}
      x_max: {type: far-field}
      y_min: {type: far-field}
      y_max: {type: far-field}
    motion:
      type: harmonic
      centre: [0.0, 0.0, 0.0]
      amplitude: [0.4, 0.25, 0.0]
      frequency: 0.5
      rotation_axis: [0.0, 0.0, 1.0]
      rotation_amplitude_deg: 20
      rotation_phase_deg: 60
flow:
  kinematic_viscosity: 0.01
  free_stream: [1.0, 0.5, 0.0]
  initial_velocity: [1.0, 0.5, 0.0]
time:
  mode: transient
  scheme: bdf2
  dt: 0.05
  steps: 40
verification:
  type: uniform-flow
