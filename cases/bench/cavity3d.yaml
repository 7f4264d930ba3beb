# 3-D lid-driven cavity for the performance benchmark (bench/cavity3d/run.py),
# the same case OpenFOAM's pimpleFoam runs there: unit cube, 64^3 hexahedra,
# lid y = 1 moving at 1 m/s in x, Re = 100, BDF2, dt = 0.5 h / U (lid Courant
# number 0.5), 10 steps of 3 outer iterations with 2 pressure correctors.
name: cavity3d
description: 3-D lid-driven cavity benchmark (Re 100, 64^3)
grids:
  - name: cavity
    generator:
      type: cartesian-box
      min: [0.0, 0.0, 0.0]
      max: [1.0, 1.0, 1.0]
      cells: [64, 64, 64]
    patches:
      y_max: {type: wall, velocity: [1.0, 0.0, 0.0]}
      y_min: {type: wall}
      x_min: {type: wall}
      x_max: {type: wall}
      z_min: {type: wall}
      z_max: {type: wall}
flow:
  kinematic_viscosity: 0.01
time:
  mode: transient
  dt: 0.0078125
  steps: 10
  scheme: bdf2
solver:
  outer_iterations: 3
  pressure_correctors: 2
  outer_tolerance: 1.0e-12
  convection: linear-upwind
output:
  vtk: false
