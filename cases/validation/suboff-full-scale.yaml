# DARPA SUBOFF bare hull (AFF-1) at full scale (issue 6, verification 4): the
# model of suboff-bare-hull.yaml scaled by 24 (L = 104.546 m) in axial flow
# at 9.6 m/s (18.7 knots) in fresh water (rho 998.2 kg/m^3, nu 1.004e-6
# m^2/s), Re_L = 1.0e9, SST with the automatic wall treatment. There is no
# measurement at this Reynolds number; the comparison is the ITTC-1957 line
# with the form factor the towing tank gives at model scale:
# 1 + k = C_T / C_F(ITTC-1957) = 0.00315 / 0.0028599 = 1.1014 at Re 1.32e7
# (Liu & Huang 1998, ../shared/reference/suboff_resistance.csv), so
# C_T = 1.1014 x 0.0015307 = 0.001686 here. Not a pass/fail target: what
# must hold is the trend, C_T falling with Re as the line does.
# The grid is the model's scaled by 24 (far field 144 m = 11 diameters
# from the hull, end spacing 0.096 m) except the first cell, 1 mm as at
# model scale: the run's first-cell y+ is 5.3 to 178, area mean 132 (log
# layer; at model scale 0.9 to 81, mean 56).
# Transient from a uniform start at dt 0.15 s (the model's dt 0.02 s in
# body lengths travelled per step) to a steady state, as the model case.
# summary.json: flow.ct, flow.cf_ittc57, flow.ct_ittc57 ((1 + k) C_F),
# flow.ct_ittc57_error, flow.reynolds.
# Measured (2026-12-14): C_T 0.0017845, +5.85 % of (1 + k) C_F, friction
# 0.0015614 (+2.0 % of the line's 0.0015307), pressure 0.00022302; steady
# from t = 12 s; 250 steps in 1087 s on one core (loaded for half of it).
# So this hull's C_T / C_F is 1.166 at Re 1e9 against 1.108 at model scale
# (the same numerics there): C_T falls with Re as the line does, the form
# factor grows by 5 %. Linear-upwind diverges here in the first step (the
# wall cells' gradient extrapolated across 1 mm cells whose faces carry
# the start's flux); the bounded high-resolution scheme does not.
name: suboff-full-scale
description: DARPA SUBOFF bare hull at full scale (x24), Re 1e9, SST with wall functions
grids:
  - name: hull
    generator:
      type: body-of-revolution
      profile: {type: suboff, scale: 24.0}
      n_axial: 96
      n_around: 24
      end_spacing: 0.096
      outer_distance: 144.0
      first_cell_height: 0.001
      growth_ratio: 1.25
      normal_smoothing: 0.5
    patches:
      wall: {type: wall}
      outer: {type: far-field}
flow:
  density: 998.2
  kinematic_viscosity: 1.004e-6
  free_stream: [9.6, 0.0, 0.0]
  initial_velocity: [9.6, 0.0, 0.0]
turbulence:
  model: sst
  intensity: 0.001
  viscosity_ratio: 1.0
  wall_treatment: automatic
time:
  mode: transient
  dt: 0.15
  steps: 250
solver:
  convection: high-resolution
output:
  interval: 50
verification:
  type: resistance
  wall: wall
  speed: 9.6
  area: 3449.26
  length: 104.5464
  form_factor: 1.1014
