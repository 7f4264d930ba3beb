# Observed order of accuracy of the steady solver by a manufactured solution
# (src/sim/ManufacturedSolution.hpp): u = sin(pi x) cos(pi y),
# v = -cos(pi x) sin(pi y), p = sin(pi x) sin(pi y) on the unit square, 2-D,
# exact velocity on the walls, forcing from the momentum equations, nu = 0.05
# (Re ~ 20). Three grids, 32^2 to 128^2, each solved to residuals < 1e-10.
# Measured (2026-12-15, walls' viscous flux second order): orders u L2
# 1.855, u Linf 1.852, p L2 2.025, p Linf 2.025. The u errors (L2 1.256e-4,
# 3.73e-5, 1.03e-5) are 4.6 times smaller than with the two-point wall
# derivative (solver.second_order_wall_gradient=false: 4.73e-5 at 128^2,
# orders 1.975, 1.988, 2.045, 2.047), whose largest error was in the wall
# cells; what is left is the interior's, its order still rising (1.75, 1.86
# per refinement). The p error, smooth and largest at the centre, is
# 9.0e-5 against 4.8e-5: the two-point wall error had partly cancelled it.
# Fast version: --set grids.box.generator.cells=[8,8,1]
# summary.json: flow.observed_order_u_l2, flow.observed_order_p_l2 (and _linf)
name: mms-steady
description: manufactured solution, steady Navier-Stokes, Cartesian grids
grids:
  - name: box
    generator:
      type: cartesian-box
      min: [0.0, 0.0, -0.005]
      max: [1.0, 1.0, 0.005]
      cells: [32, 32, 1]
      two_d: true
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
