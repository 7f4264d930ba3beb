# The steady Re = 40 cylinder of cylinder-re40.yaml on two overset grids: a
# wall-resolved O-grid cut to r = 2 m over a uniform Cartesian background of
# 0.25 m cells. Overset SIMPLE needs more under-relaxation than the single
# grid (0.8/0.3 diverged after 40 iterations; 0.5/0.2 converges to 1e-7 in
# about 1600). Measured (2026-12-13): Cd 1.602, L/D 2.63 against the single
# grid's 1.528 and 2.28 and the references' 1.50-1.58 and 2.10-2.35: the
# background's 0.25 m cells are too coarse for the wake (the single grid has
# 0.1-0.2 m there). Kept as the steady overset example, not a verification.
# Fast version: --set time.steps=50
# summary.json: flow.cd, flow.recirculation_length, assembly
name: cylinder-re40-overset
description: steady cylinder, Re 40, O-grid over a Cartesian background
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-15.0, -15.0, -0.05]
      max: [30.0, 15.0, 0.05]
      cells: [180, 120, 1]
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
      outer_radius: 2.0
      n_around: 96
      first_cell_height: 0.005
      growth_ratio: 1.1
      thickness: 0.1
    patches:
      wall: {type: wall}
      outer: {type: overset}
flow:
  kinematic_viscosity: 0.025
  free_stream: [1.0, 0.0, 0.0]
  initial_velocity: [1.0, 0.0, 0.0]
time:
  mode: steady
  steps: 3000
  tolerance: 1.0e-7
solver:
  convection: linear-upwind
  velocity_relaxation: 0.5
  pressure_relaxation: 0.2
verification:
  type: cylinder
  diameter: 1.0
  speed: 1.0
  span: 0.1
  wall: cylinder/wall
