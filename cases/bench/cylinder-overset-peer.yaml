# The laminar overset cylinder at Re = 100 of ../../../shared/PEER-BASELINE.md,
# cell for cell, for the side-by-side benchmark against OpenFOAM's
# overPimpleDyMFoam (bench/cylinder-overset/run.py, which writes the OpenFOAM
# case with the same points from this file's numbers).
#
# - cylinder O-grid, D = 1 m: r in [0.5, 1.5], 128 cells around x 40 radial,
#   first cell 0.006 m; 40 layers from 0.006 m solve the radial growth ratio
#   1.0629, i.e. last/first = 10.81 as in the peer case: 5 120 cells;
# - background x in [-15, 30], y in [-15, 15]: a uniform core of 0.080 m cells
#   over [-2.5, 10] x [-2.5, 2.5] (156 x 62), stretched geometrically outside
#   it (`kind: core`) to 220 x 110 = 24 200 cells; one cell in z (2-D).
#   Total 29 320 cells;
# - inlet U = (1, 0, 0) m/s at x = -15, outlet p = 0 at x = 30, symmetry at
#   y = +-15, no-slip cylinder; nu = 0.01 m^2/s (Re = U D / nu = 100);
# - BDF2, dt = 0.02 s (Courant 0.25 in the core, max ~1.1 in the O-grid), 1 outer
#   iteration, 2 pressure correctors, momentum predictor; linear-upwind.
#
# Breaking the symmetry: the peer spins the cylinder for t < 5 s; oversea
# seeds the wake with a small vortex instead (flow.initial_vortex, as in
# cases/demo.yaml), so its start-up differs but the developed shedding
# analysed over t = 42..96 s (about 9 periods, like the peer's) does not.
# 4800 steps reach t = 96 s (9 minutes on one core of the shared 2-core
# machine, 2026-12-13); the timing runs use --set time.steps=300.
# Outputs: summary.json (flow.cd_mean, flow.cl_amplitude, flow.strouhal),
# history.csv (wall forces every step).
name: cylinder-overset-peer
description: Re 100 cylinder on the peer's overset grids (O-grid + stretched background)
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-15.0, -15.0, -0.05]
      max: [30.0, 15.0, 0.05]
      cells: [220, 110, 1]
      two_d: true
      stretching:
        x: {kind: core, from: -2.5, to: 10.0, core_cells: 156}
        y: {kind: core, from: -2.5, to: 2.5, core_cells: 62}
    patches:
      x_min: {type: inlet, velocity: [1.0, 0.0, 0.0]}
      x_max: {type: outlet, pressure: 0.0}
      y_min: {type: symmetry}
      y_max: {type: symmetry}
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 1.5
      n_around: 128
      first_cell_height: 0.006
      n_radial: 40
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
  steps: 4800
solver:
  convection: linear-upwind
  outer_iterations: 1
  pressure_correctors: 2
  momentum_predictor: true
output:
  vtk: false  # OpenFOAM writes no fields in the benchmark either
verification:
  type: cylinder
  diameter: 1.0
  speed: 1.0
  span: 0.1
  wall: cylinder/wall
  analysis_start: 42.0
