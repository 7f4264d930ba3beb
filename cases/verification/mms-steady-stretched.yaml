# As mms-steady.yaml on stretched grids (geometric in x, clustered to both
# walls in y; the stretching is kept as the grid is refined).
# Observed order of accuracy of the steady solver by a manufactured solution
# (src/sim/ManufacturedSolution.hpp): u = sin(pi x) cos(pi y),
# v = -cos(pi x) sin(pi y), p = sin(pi x) sin(pi y) on the unit square, 2-D,
# exact velocity on the walls, forcing from the momentum equations, nu = 0.05
# (Re ~ 20). Three grids, 32^2 to 128^2, each solved to residuals < 1e-10.
# Measured (2026-12-15, with the walls' second-order viscous flux,
# solver.second_order_wall_gradient): orders u L2 1.968, u Linf 1.973, p L2
# 2.042, p Linf 1.832 (p errors 4.88e-3, 1.37e-3, 3.86e-4); one level finer
# (64^2 to 256^2: --set grids.box.generator.cells=[64,64,1] --set
# grids.box.generator.stretching.x.growth_ratio=1.014889157 --set
# grids.box.generator.stretching.y.first_cell_height=0.0075 --set
# time.steps=12000, 13 min) u L2 1.981, u Linf 1.985, p L2 2.022, p Linf
# 1.842 (p errors 1.374e-3, 3.858e-4, 1.076e-4). The largest p error is in
# the wall cells at x = 1 next to y = 0 (the coarse end of x's stretching
# beside y's finest cells). With the two-point wall derivative (u_b - u_P)/d
# instead, first order at the face, p Linf's order was 1.763 here and 1.792
# one level finer; with the exact wall flux substituted (a scratch
# experiment, 16^2 to 128^2) 2.11, 2.09, 1.98 per refinement, against 1.82,
# 1.83, 1.83 now: the quadratic's O(h^2) flux error still shows.
# Fast version: --set grids.box.generator.cells=[8,8,1]
# summary.json: flow.observed_order_u_l2, flow.observed_order_p_l2 (and _linf)
name: mms-steady-stretched
description: manufactured solution, steady Navier-Stokes, stretched grids
grids:
  - name: box
    generator:
      type: cartesian-box
      min: [0.0, 0.0, -0.005]
      max: [1.0, 1.0, 0.005]
      cells: [32, 32, 1]
      two_d: true
      stretching:
        x: {kind: geometric, growth_ratio: 1.03}
        y: {kind: both-ends, first_cell_height: 0.015}
flow:
  kinematic_viscosity: 0.05
time:
  mode: steady
  steps: 5000
  tolerance: 1.0e-10
solver:
  convection: linear-upwind
  velocity_relaxation: 0.9
  pressure_relaxation: 0.3
verification:
  type: manufactured-solution
  levels: 3
