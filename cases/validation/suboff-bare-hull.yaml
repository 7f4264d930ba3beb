# DARPA SUBOFF bare hull (AFF-1) in axial flow at the towing-tank condition
# of Liu & Huang (1998), Table 14 (../shared/reference/suboff_resistance.csv,
# transcribed; issue 6): 5.92 knots = 3.0455 m/s, fresh water nu = 1.004e-6
# m^2/s (assumed by the transcription), Re_L = 1.32e7; measured resistance
# 87.4 N, Ct = 0.00315 on the bare hull's wetted area 5.9883 m^2 (rho 998.2).
# The hull's O-grid (Groves et al. 1989 meridian, model scale 4.356 m)
# reaches 6 m (about 11 diameters) from the hull, where the far field takes
# the free stream; SST with the automatic wall treatment, first cell 1 mm
# (first-cell y+ 0.9 to 81, area mean 56, as summary.json reports it). Transient from a uniform start at dt 0.02 s
# to a steady state (C_T steady to 4 digits by t = 3 s, two body lengths of
# travel), with bounded second-order convection.
# summary.json: flow.ct (drag / (0.5 rho U^2 S)), flow.ct_reference,
# flow.ct_error; flow.reynolds and flow.cf_ittc57 from the hull's length.
# Measured (2026-12-14, this grid): C_T 0.0031689 (+0.60 %) = friction
# 0.0028117 (the ITTC-1957 line: 0.0028599) + pressure 0.00035723, 250
# steps in 280 s on one core. The far field matters: with linear-upwind
# (relaxed 0.7/0.3, before convection was bounded) C_T was +13.6 % with the
# far field at 2 m, +0.08 % at 6 m and -0.6 % at 12 m.
name: suboff-bare-hull
description: DARPA SUBOFF bare hull, axial flow at Re 1.32e7, SST with wall functions
grids:
  - name: hull
    generator:
      type: body-of-revolution
      profile: {type: suboff, scale: 1.0}
      n_axial: 96
      n_around: 24
      end_spacing: 0.004
      outer_distance: 6.0
      first_cell_height: 0.001
      growth_ratio: 1.25
      normal_smoothing: 0.5
    patches:
      wall: {type: wall}
      outer: {type: far-field}
flow:
  density: 998.2
  kinematic_viscosity: 1.004e-6
  free_stream: [3.0455, 0.0, 0.0]
  initial_velocity: [3.0455, 0.0, 0.0]
turbulence:
  model: sst
  intensity: 0.001
  viscosity_ratio: 1.0
  wall_treatment: automatic
time:
  mode: transient
  dt: 0.02
  steps: 250
solver:
  convection: high-resolution
verification:
  type: resistance
  wall: wall
  speed: 3.0455
  area: 5.9883
  reference_ct: 0.00315
  length: 4.3561
