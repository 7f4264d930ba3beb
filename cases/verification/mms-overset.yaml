# The manufactured solution of mms-steady.yaml on overlapping grids: a
# curvilinear patch (a Cartesian box rotated by 30 degrees and distorted
# sinusoidally, so its lines are curved) overset on the unit-square
# background. The patch's cells are finer, so implicit hole cutting gives it
# the overlap; receptor rows couple the two in every system. Each level
# refines both grids by 2 (the distortion maps every level alike).
# Observed order of velocity and pressure from three levels, background 32^2
# to 128^2; the issue asks for >= 1.8 in L2 and >= 1.5 in Linf for velocity.
# Fast version: --set grids.background.generator.cells=[8,8,1]
#               --set grids.patch.generator.cells=[6,6,1]
# summary.json: flow.observed_order_u_l2, flow.observed_order_u_linf, assembly
name: mms-overset
description: manufactured solution, steady Navier-Stokes, overset curvilinear patch
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [0.0, 0.0, -0.005]
      max: [1.0, 1.0, 0.005]
      cells: [32, 32, 1]
      two_d: true
  - name: patch
    generator:
      type: cartesian-box
      min: [-0.2, -0.2, -0.005]
      max: [0.2, 0.2, 0.005]
      cells: [24, 24, 1]
      two_d: true
      distortion: 0.05
    transform: {translation: [0.5, 0.5, 0.0], yaw_deg: 30}
    patches:
      x_min: {type: overset}
      x_max: {type: overset}
      y_min: {type: overset}
      y_max: {type: overset}
flow:
  kinematic_viscosity: 0.05
time:
  mode: steady
  steps: 5000
  tolerance: 1.0e-10
solver:
  convection: linear-upwind
  non_orthogonal_correctors: 1
  velocity_relaxation: 0.5   # 0.7/0.2 diverged on the second level
  pressure_relaxation: 0.1
verification:
  type: manufactured-solution
  levels: 3
