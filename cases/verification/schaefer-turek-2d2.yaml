# Schaefer & Turek (1996) benchmark 2D-2: periodic vortex shedding at
# Re = Umean D / nu = 100 past a cylinder (D = 0.1 m, centre (0.2, 0.2)) in a
# 2.2 x 0.41 m channel, parabolic inflow of peak 1.5 m/s (Umean 1 m/s),
# no-slip walls, zero-pressure outlet. A wall-resolved O-grid (to r = 0.12 m)
# overset on a uniform channel background of h = 0.005 m (D/20; the lift
# needs it: on 293 x 55, h = D/13, cL_max was 0.931, here 0.967, and the
# two extrapolate to about 0.996; cD_max 3.218 -> 3.231, St 0.3004 ->
# 0.3017, dp 2.460 -> 2.469, 2026-12-13, about 31 min on one core). BDF2 PIMPLE at dt = 0.001 s (about 330 steps per period, a
# Courant number near 1 along the cylinder); a small vortex behind the
# cylinder starts the shedding, and the statistics are taken over whole
# periods after t = 5 s.
# Reference intervals (../shared/reference/schaefer_turek.json): cD_max
# 3.22-3.24, cL_max 0.99-1.01, St 0.295-0.305, dp 2.46-2.50 Pa (rho = 1),
# dp = p(0.15, 0.2) - p(0.25, 0.2) half a period after a lift maximum.
# With the walls' second-order viscous flux (2026-12-15, the default since):
# cD_max 3.2333, cL_max 0.9699, St 0.3018, dp 2.4702, cd_mean 3.2028 (30 min);
# cL_max is still under 0.99.
# Fast version (a few hundred steps, no statistics): --set time.steps=300
# summary.json: flow.cd_max, flow.cl_max, flow.strouhal, flow.delta_p,
# flow.cd_mean, flow.fringe_mass_balance
name: schaefer-turek-2d2
description: Schaefer-Turek 2D-2, Re 100, cylinder O-grid over a channel background, shedding
grids:
  - name: channel
    generator:
      type: cartesian-box
      min: [0.0, 0.0, -0.005]
      max: [2.2, 0.41, 0.005]
      cells: [440, 82, 1]
      two_d: true
    patches:
      x_min:
        type: inlet
        velocity: [1.5, 0.0, 0.0]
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
  initial_velocity: [1.0, 0.0, 0.0]
  initial_vortex: {centre: [0.3, 0.22, 0.0], circulation: 0.02, core_radius: 0.02}
time:
  mode: transient
  scheme: bdf2
  dt: 0.001
  steps: 9000
solver:
  convection: linear-upwind
  outer_iterations: 2
  pressure_correctors: 2
output:
  interval: 500
verification:
  type: cylinder
  diameter: 0.1
  speed: 1.0
  span: 0.01
  wall: cylinder/wall
  centre: [0.2, 0.2, 0.0]
  pressure_probes: [0.15, 0.2, 0.0, 0.25, 0.2, 0.0]
  analysis_start: 5.0
