# DARPA SUBOFF bare hull (AFF-1) in axial flow at the towing-tank condition
# of Liu & Huang (1998), Table 14 (../shared/reference/suboff_resistance.csv,
# transcribed; issue 6): 5.92 knots = 3.0455 m/s, fresh water nu = 1.004e-6
# m^2/s (assumed by the transcription), Re_L = 1.32e7; measured resistance
# 87.4 N, Ct = 0.00315 on the bare hull's wetted area 5.9883 m^2 (rho 998.2).
# The hull's O-grid (Groves et al. 1989 meridian, model scale 4.356 m)
# reaches 2 m (about 4 diameters) from the hull, where the far field takes
# the free stream; SST with the automatic wall treatment, first cell 1 mm
# (y+ about 60 on the midbody). Steady.
# summary.json: flow.ct (drag / (0.5 rho U^2 S)), flow.ct_reference.
# Status (2026-12-13): set up, not yet converged. 64 512 cells; the pressure
# solve needs up to ~200 GMRES/BoomerAMG iterations per outer iteration on
# this grid (poles, aspect ratio 114), so 1500 SIMPLE iterations take about
# 2 h on one loaded core. No Ct from it is claimed yet.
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
      outer_distance: 2.0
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
  mode: steady
  steps: 1500
  tolerance: 1.0e-7
solver:
  convection: linear-upwind
  velocity_relaxation: 0.7
  pressure_relaxation: 0.3
  pressure: {max_iterations: 1000}
verification:
  type: resistance
  wall: wall
  speed: 3.0455
  area: 5.9883
  reference_ct: 0.00315
