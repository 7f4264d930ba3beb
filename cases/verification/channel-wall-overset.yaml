# Forces on a wall covered by two grids are integrated once. Plane
# Poiseuille flow (Re 10 on the height, fully developed from the inlet) in a
# channel whose bottom wall is also the bottom of a finer patch grid laid
# over part of it. Where the patch solves the flow, the background's cells
# are holes or receptors and its wall faces there are left out of the force;
# the patch's wall faces count where its cells are field. The bottom-wall
# drag summed over both grids must match the single-grid channel (the
# patch's entry removed), not exceed it by the quarter of the wall they share.
# summary.json: flow (residuals), assembly; history.csv: force_viscous_x_*
name: channel-wall-overset
description: Poiseuille channel with a wall shared by two overset grids (force counted once)
grids:
  - name: channel
    generator:
      type: cartesian-box
      min: [0.0, 0.0, -0.025]
      max: [4.0, 1.0, 0.025]
      cells: [80, 20, 1]
      two_d: true
    patches:
      x_min:
        type: inlet
        velocity: [1.5, 0.0, 0.0]
        profile: {type: parabolic, from: [0.0, 0.0, 0.0], to: [0.0, 1.0, 0.0]}
      x_max: {type: outlet, pressure: 0.0}
      y_min: {type: wall}
      y_max: {type: wall}
  - name: patch
    generator:
      type: cartesian-box
      min: [1.5, 0.0, -0.025]
      max: [2.5, 0.4, 0.025]
      cells: [40, 16, 1]
      two_d: true
    patches:
      x_min: {type: overset}
      x_max: {type: overset}
      y_min: {type: wall}
      y_max: {type: overset}
flow:
  kinematic_viscosity: 0.1
  initial_velocity: [1.0, 0.0, 0.0]
time:
  mode: steady
  steps: 3000
  tolerance: 1.0e-8
solver:
  convection: linear-upwind
  velocity_relaxation: 0.5
  pressure_relaxation: 0.2
