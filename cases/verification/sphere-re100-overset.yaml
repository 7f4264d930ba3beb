# Steady flow past a sphere at Re = U D / nu = 100 on two overset grids, the
# 3-D check of hole cutting and coupling: a wall-resolved cubed-sphere O-grid
# (D = 1 m, 96 cells around a great circle, first cell 0.005 D, growth 1.12)
# cut at r = 3 m, over a Cartesian background to 15 D from the centre on every
# side (inlet upstream, outlet downstream, far-field laterally) with a uniform
# core of 0.25 m cells over [-3.5, 5] x [-3.5, 3.5]^2 m (wake included) and
# cells growing by at most 1.3 outside it. The O-grid's outer cells (0.14 to
# 0.20 m around, 0.27 m radially) are smaller than the core's, so implicit
# hole cutting gives the O-grid all of its region but a shell of about 0.7 m
# next to its outer boundary (the donors of its outer receptors and their
# fringe); the background's cells inside the sphere are body holes.
# Reference: Cd = 1.087, Clift, Grace & Weber's correlation (1.08 tabulated),
# shared/reference/sphere_drag.json; the issue asks for 2 % on a fine grid.
# Under-relaxation as the overset cylinder (0.7/0.3 diverged on the fast grid
# after 43 iterations, as on the cylinder).
# Measured (2026-12-13, 1 core): 249 984 cells (background 122 112, O-grid
# 127 872); assembly 3288 background holes (32 inside the sphere), 5640
# receptors, 0 orphans; converged to 1e-6 in 979 iterations, 29 min CPU;
# Cd 1.090 = 0.513 pressure + 0.577 viscous (+0.3 % on 1.087), |Cy|, |Cz| <
# 1e-6. The fast version gives Cd 1.107 (+1.9 %) in 256 iterations, 1 min.
# Fast version (CI, tests/cli/test_sphere.py, 41 100 cells):
#   --set grids.sphere.generator.n_per_edge=10
#   --set grids.sphere.generator.first_cell_height=0.01
#   --set grids.sphere.generator.growth_ratio=1.25
#   --set grids.background.generator.cells=[33,30,30]
#   --set grids.background.generator.stretching.x.core_cells=17
#   --set grids.background.generator.stretching.y.core_cells=14
#   --set grids.background.generator.stretching.z.core_cells=14
#   --set time.tolerance=1e-5   (Cd within 6e-5 of its value at 1e-6)
# summary.json: flow.cd, flow.cd_pressure, flow.cd_viscous, flow.cy, flow.cz,
# flow.cd_correlation, assembly
name: sphere-re100-overset
description: steady sphere, Re 100, cubed-sphere O-grid over a Cartesian background (3-D overset)
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-15.0, -15.0, -15.0]
      max: [15.0, 15.0, 15.0]
      cells: [53, 48, 48]
      stretching:
        x: {kind: core, from: -3.5, to: 5.0, core_cells: 34}
        y: {kind: core, from: -3.5, to: 3.5, core_cells: 28}
        z: {kind: core, from: -3.5, to: 3.5, core_cells: 28}
    patches:
      x_min: {type: inlet}
      x_max: {type: outlet}
      y_min: {type: far-field}
      y_max: {type: far-field}
      z_min: {type: far-field}
      z_max: {type: far-field}
  - name: sphere
    generator:
      type: sphere-o-grid
      radius: 0.5
      outer_radius: 3.0
      n_per_edge: 24
      first_cell_height: 0.005
      growth_ratio: 1.12
    patches:
      wall: {type: wall}
      outer: {type: overset}
flow:
  kinematic_viscosity: 0.01
  free_stream: [1.0, 0.0, 0.0]
  initial_velocity: [1.0, 0.0, 0.0]
time:
  mode: steady
  steps: 3000
  tolerance: 1.0e-6
solver:
  convection: linear-upwind
  velocity_relaxation: 0.5
  pressure_relaxation: 0.2
verification:
  type: sphere
  diameter: 1.0
  speed: 1.0
  wall: sphere/wall
