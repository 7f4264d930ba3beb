# Second order in time of the transient solver (BDF2): the decaying
# Taylor-Green vortex u = -cos x sin y F, v = sin x cos y F, F = exp(-2 nu t),
# on [-pi/2, pi/2]^2 (2-D), exact velocity on the walls, nu = 0.1, to
# t = 0.8 with dt = 0.1, 0.05, 0.025, 0.0125 on one 64^2 grid. The order comes
# from the differences between successive dt, which cancels the spatial error.
# Measured (2026-12-15): order 2.015; |u - u_exact| L2 at dt = 0.0125 2.48e-5,
# the spatial error (1.02e-4 and order 2.018 with the two-point wall flux,
# solver.second_order_wall_gradient=false). Coarser grids do not cancel it
# fully: the Rhie-Chow flux's O(h^2 dt) term, through the momentum diagonal,
# gives 1.67 on 32^2 (1.91 with the two-point wall flux) and 1.1 on 16^2.
# Fast version: --set grids.box.generator.cells=[16,16,1]
# summary.json: flow.observed_order_time
name: taylor-green
description: decaying Taylor-Green vortex, temporal order of BDF2
grids:
  - name: box
    generator:
      type: cartesian-box
      min: [-1.5707963267948966, -1.5707963267948966, -0.01]
      max: [1.5707963267948966, 1.5707963267948966, 0.01]
      cells: [64, 64, 1]
      two_d: true
flow:
  kinematic_viscosity: 0.1
time:
  mode: transient
  dt: 0.1
  steps: 8
  scheme: bdf2
solver:
  outer_iterations: 20
  outer_tolerance: 1.0e-9
  pressure_correctors: 2
  convection: linear-upwind
  pressure: {relative_tolerance: 1.0e-10, max_iterations: 500}
  momentum: {relative_tolerance: 1.0e-10, max_iterations: 500}
verification:
  type: taylor-green
  levels: 4
