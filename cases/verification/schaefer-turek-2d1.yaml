# Schaefer & Turek (1996) benchmark 2D-1: steady flow at Re = Umean D / nu = 20
# past a cylinder (D = 0.1 m, centre (0.2, 0.2)) in a 2.2 x 0.41 m channel
# with a parabolic inflow of peak 0.3 m/s (Umean 0.2 m/s), no-slip walls and
# a zero-pressure outlet. A wall-resolved O-grid (to r = 0.12 m) is overset on
# a uniform channel background; implicit hole cutting gives each region to
# the finer grid. Reference intervals (../shared/reference/schaefer_turek.json):
# cD 5.57-5.59, cL 0.0104-0.0110, dp = p(0.15, 0.2) - p(0.25, 0.2)
# 0.1172-0.1176 Pa (rho = 1), La (wake length from x = 0.25) 0.0842-0.0852 m,
# i.e. recirculation_length 0.842-0.852 D; John & Matthies (2001): 5.5795,
# 0.010619, 0.11752.
# Measured (2026-12-13, converged to 1e-7 in 1740 iterations, with receptors'
# H/A taken from their interpolated velocity): cD 5.584, dp 0.11746 Pa,
# wake 0.08421 m, all three inside the intervals; cL 0.01026, 1.3 % under
# 0.0104. Before that change (fringe fluxes from the receptors' own momentum
# rows, which leaked 1.7 % of the fringe's flux): cD 5.550, cL 0.01053,
# dp 0.11637, wake 0.0805 m, and refining the grids did not help (cD 5.538).
# The background's fringe now balances to 1.5e-4 of its flux.
# With a wider overlap, --set assembly.volume_ratio_margin=0.25 (2026-12-14;
# the default, 0.999, gives the figures above), converged in 1728
# iterations: cD 5.5796, cL 0.01053, dp 0.11737 Pa, wake 0.08420 m, all four
# inside; with 0.125: 5.5778, 0.01076, 0.11727, 0.08498 m.
# With the walls' second-order viscous flux (2026-12-15, the default since;
# solver.second_order_wall_gradient=false gives the two-point figures above):
# cD 5.5911, cL 0.010462, dp 0.117625 Pa, wake 0.08425 m. cL is inside now;
# cD is 0.0011 over 5.59 and dp 0.00003 over 0.1176. A grid study (this
# grid, one with half its spacing everywhere: 586 x 110 background, O-grid
# 320 around, first cell 0.00025 m, growth 1.04, 84 940 cells; one with
# twice: 147 x 28, 80, 0.001 m, 1.16):
#   second order: cD 5.6061, 5.5911, 5.5873 (differences in the ratio 4.0,
#     second order; Richardson 5.5861); cL 0.013616, 0.010462, 0.010521;
#     dp 0.117857, 0.117625, 0.117669; L/D 0.8253, 0.8425, 0.8414
#   two-point: cD 5.5851, 5.5843, 5.5850; cL 0.012886, 0.010265, 0.010470;
#     dp 0.117410, 0.117463, 0.117607; L/D 0.8243, 0.8421, 0.8413
# so the two meet on the fine grid (cD within 0.04 %), where both have dp
# just over the interval and the wake just under it.
# Fast version: --set time.steps=50
# summary.json: flow.cd, flow.cl, flow.delta_p, flow.recirculation_length
name: schaefer-turek-2d1
description: Schaefer-Turek 2D-1, Re 20, cylinder O-grid over a channel background
grids:
  - name: channel
    generator:
      type: cartesian-box
      min: [0.0, 0.0, -0.005]
      max: [2.2, 0.41, 0.005]
      cells: [293, 55, 1]
      two_d: true
    patches:
      x_min:
        type: inlet
        velocity: [0.3, 0.0, 0.0]
        profile: {type: parabolic, from: [0.0, 0.0, 0.0], to: [0.0, 0.41, 0.0]}
      x_max: {type: outlet, pressure: 0.0}
      y_min: {type: wall}
      y_max: {type: wall}
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.05
      outer_radius: 0.12
      n_around: 160
      first_cell_height: 0.0005
      growth_ratio: 1.08
      thickness: 0.01
    transform: {translation: [0.2, 0.2, 0.0]}
    patches:
      wall: {type: wall}
      outer: {type: overset}
flow:
  kinematic_viscosity: 0.001
  initial_velocity: [0.2, 0.0, 0.0]
time:
  mode: steady
  steps: 6000
  tolerance: 1.0e-7
solver:
  convection: linear-upwind
  velocity_relaxation: 0.5
  pressure_relaxation: 0.2
verification:
  type: cylinder
  diameter: 0.1
  speed: 0.2
  span: 0.01
  wall: cylinder/wall
  centre: [0.2, 0.2, 0.0]
  pressure_probes: [0.15, 0.2, 0.0, 0.25, 0.2, 0.0]
