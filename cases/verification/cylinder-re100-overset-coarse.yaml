# Vortex shedding behind a circular cylinder at Re = 100 on two overset
# grids, coarse enough for CI (it was `oversea demo` until the tanker took
# its place): a wall-resolved O-grid (D = 1 m, to r = 1.8 m) over a
# Cartesian background of 0.2 m cells. Implicit hole cutting, receptor rows
# in every linear system, BDF2 PIMPLE; the wake is seeded with a small vortex
# so the shedding starts within a few periods. St and Cd come out a few per
# cent off the references 0.164 and 1.33 (the 16 m wide background blocks
# the flow); cylinder-re100-overset.yaml is the resolved case and
# cylinder-re100.yaml the single-grid one. Its test (test_overset.py) runs
# it whole: shedding over at least 5 periods, St within 0.14-0.19.
# summary.json: flow.cd_mean, flow.cl_amplitude, flow.strouhal, assembly.
name: cylinder-re100-overset-coarse
description: cylinder shedding at Re 100 on an overset O-grid and background
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-8.0, -8.0, -0.05]
      max: [20.0, 8.0, 0.05]
      cells: [140, 80, 1]
      two_d: true
    patches:
      x_min: {type: far-field}
      x_max: {type: far-field}
      y_min: {type: far-field}
      y_max: {type: far-field}
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 1.8
      n_around: 96
      first_cell_height: 0.005
      growth_ratio: 1.1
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
  dt: 0.05
  steps: 2400
solver:
  convection: linear-upwind
  outer_iterations: 2
  pressure_correctors: 2
output:
  interval: 100
verification:
  type: cylinder
  diameter: 1.0
  speed: 1.0
  span: 0.1
  wall: cylinder/wall
  analysis_start: 70.0
