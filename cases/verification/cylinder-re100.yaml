# Periodic vortex shedding behind a circular cylinder at Re = U D / nu = 100
# (D = 1 m, U = 1 m/s) on a 2-D O-grid reaching 30 D, free stream through the
# far field. A Lamb-Oseen vortex placed once in the near wake breaks the
# start's symmetry, so shedding sets in after a few periods instead of
# waiting for round-off; the statistics are taken once it is periodic.
# References (../shared/reference/cylinder_unbounded.json, secondary
# compilations): mean Cd 1.31-1.35, Cl amplitude 0.32-0.34, St 0.163-0.166.
# An O-grid to 30 D blocks more than the unbounded references (Posdziech &
# Grundmann 2007 show Cd and St rise a little as the domain shrinks).
# Resolution: 192 x 122 cells (23 424). With 160 around and radial growth
# 1.08 (13 280 cells, a wake twice as coarse at 5 D) the lift amplitude came
# out 0.312, under the references; this grid gives Cd 1.33, Cl amplitude
# 0.320, St 0.1647 (5 periods after t = 120, 2026-12-13).
# Fast version: --set grids.cylinder.generator.n_around=64 --set time.steps=200
# summary.json: flow.cd_mean, flow.cl_amplitude, flow.cl_rms, flow.strouhal
name: cylinder-re100
description: cylinder shedding, Re 100, 2-D O-grid to 30 D, BDF2
grids:
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 30.0
      n_around: 192
      first_cell_height: 0.004
      growth_ratio: 1.05
      thickness: 0.1
    patches:
      wall: {type: wall}
      outer: {type: far-field}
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
  analysis_start: 120.0
