# The Re = 100 cylinder of cylinder-re100.yaml on three overset grids: the
# same wall-resolved O-grid (D = 1 m) cut to r = 2 m, a wake box of 0.15 m
# cells, and a coarse background to 30 D like the single grid's far field.
# Implicit hole cutting lets the finest grid solve each region; the grids
# are coupled by receptor rows in every system. The issue asks for the same
# mean Cd and St as the single-grid run within 1 %.
# Fast version: --set time.steps=200
# summary.json: flow.cd_mean, flow.cl_amplitude, flow.strouhal, assembly
name: cylinder-re100-overset
description: cylinder shedding, Re 100, O-grid + wake box + background, overset
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-30.0, -30.0, -0.05]
      max: [30.0, 30.0, 0.05]
      cells: [80, 80, 1]
      two_d: true
    patches:
      x_min: {type: far-field}
      x_max: {type: far-field}
      y_min: {type: far-field}
      y_max: {type: far-field}
  - name: wake
    generator:
      type: cartesian-box
      min: [-5.0, -5.0, -0.05]
      max: [15.0, 5.0, 0.05]
      cells: [134, 67, 1]
      two_d: true
    patches:
      x_min: {type: overset}
      x_max: {type: overset}
      y_min: {type: overset}
      y_max: {type: overset}
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 2.0
      n_around: 192
      first_cell_height: 0.004
      growth_ratio: 1.05
      thickness: 0.1
    patches:
      wall: {type: wall}
      outer: {type: overset}
flow:
  kinematic_viscosity: 0.01
  free_stream: [1.0, 0.0, 0.0]
  initial_velocity: [1.0, 0.0, 0.0]
  initial_vortex: {centre: [1.5, 0.3, 0.0], circulation: 0.5, core_radius: 0.3}
time:
  mode: transient
  scheme: bdf2
  dt: 0.02
  steps: 10000
solver:
  convection: linear-upwind
  outer_iterations: 2
  pressure_correctors: 2
verification:
  type: cylinder
  diameter: 1.0
  speed: 1.0
  span: 0.1
  wall: cylinder/wall
  analysis_start: 120.0
