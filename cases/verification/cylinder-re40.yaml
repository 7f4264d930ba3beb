# Steady flow past a circular cylinder at Re = U D / nu = 40 (D = 1 m,
# U = 1 m/s) on a 2-D O-grid reaching 30 D, free stream through the far field.
# References (../shared/reference/cylinder_unbounded.json, secondary
# compilations): Cd 1.50-1.58, recirculation length L/D 2.10-2.35.
# Fast version: --set grids.cylinder.generator.n_around=64
# summary.json: flow.cd, flow.recirculation_length
name: cylinder-re40
description: steady cylinder, Re 40, 2-D O-grid to 30 D
grids:
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 30.0
      n_around: 160
      first_cell_height: 0.004
      growth_ratio: 1.08
      thickness: 0.1
    patches:
      wall: {type: wall}
      outer: {type: far-field}
flow:
  kinematic_viscosity: 0.025
  free_stream: [1.0, 0.0, 0.0]
  initial_velocity: [1.0, 0.0, 0.0]
time:
  mode: steady
  steps: 4000
  tolerance: 1.0e-7
solver:
  convection: linear-upwind
  velocity_relaxation: 0.8
  pressure_relaxation: 0.3
verification:
  type: cylinder
  diameter: 1.0
  speed: 1.0
  span: 0.1
