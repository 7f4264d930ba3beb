# Lid-driven cavity at Re = U L / nu = 100 against Ghia, Ghia & Shin (1982),
# Tables I-II (data/ghia_1982.json): unit square, lid u = 1 at y = 1, 2-D
# (one cell thick). Steady SIMPLE to residuals below 1e-7.
# Resolution key for the fast version: --set grids.cavity.generator.cells=[32,32,1]
# summary.json: flow.ghia_max_abs_error_u, flow.ghia_max_abs_error_v
name: cavity-re100
description: lid-driven cavity, Re 100, vs Ghia et al. (1982)
grids:
  - name: cavity
    generator:
      type: cartesian-box
      min: [0.0, 0.0, -0.005]
      max: [1.0, 1.0, 0.005]
      cells: [129, 129, 1]
      two_d: true
    patches:
      y_max: {type: wall, velocity: [1.0, 0.0, 0.0]}
      y_min: {type: wall}
      x_min: {type: wall}
      x_max: {type: wall}
flow:
  kinematic_viscosity: 0.01
time:
  mode: steady
  steps: 6000
  tolerance: 1.0e-7
solver:
  convection: linear-upwind
  velocity_relaxation: 0.8
  pressure_relaxation: 0.3
verification:
  type: ghia-cavity
  reynolds: 100
  data: data/ghia_1982.json
