# NASA Turbulence Modeling Resource 2-D zero-pressure-gradient flat plate
# (issue 6; ../shared/reference/nasa_tmr_flatplate.json): Re = 5e6 per unit
# length, plate from x = 0 to 2 (Re_x = 1e7 at its end), a symmetry plane
# ahead of it from x = -1/3, far field 1 m above. U = 1 m/s, nu = 2e-7
# m^2/s. Free-stream turbulence as TMR sets it for SST: k = 9e-9 a^2 =
# 2.25e-7 U^2 (a = 5 U at M = 0.2), omega = 1e-6 a^2/nu = 125 U/L (so
# nu_t/nu = 0.009). Resolved walls: first cell 3.9e-6 m high (y+ about
# 0.7 at x = 0.97), 80 cells across the layer growing by 1.14; 20 cells of
# 5 mm about the leading edge, growing to 0.16 m at the outlet (7 680 cells,
# between TMR's 137x97 and 69x49 grids).
# summary.json: flow.cf_at_0p97 and flow.cd_plate against TMR's CFL3D SST
# answers on its finest grid (545x385): Cf(0.97008) = 0.00269085, plate
# C_D = 0.00285332 (reference area 2). The issue asks within 2 %.
name: flat-plate-sst
description: NASA TMR flat plate, Re 5e6 per metre, k-omega SST with resolved walls
grids:
  - name: plate
    generator:
      type: cartesian-box
      min: [-0.333333, 0.0, -0.05]
      max: [2.0, 1.0, 0.05]
      cells: [96, 80, 1]
      two_d: true
      stretching:
        x: {kind: core, from: -0.05, to: 0.05, core_cells: 20}
        y: {kind: geometric, growth_ratio: 1.14}
      split:
        - {patch: y_min, axis: x, at: 0.0, below: symmetry_ahead, above: plate}
    patches:
      x_min: {type: inlet}
      x_max: {type: outlet}
      y_max: {type: far-field}
      symmetry_ahead: {type: symmetry}
      plate: {type: wall}
flow:
  kinematic_viscosity: 2.0e-7
  free_stream: [1.0, 0.0, 0.0]
  initial_velocity: [1.0, 0.0, 0.0]
turbulence:
  model: sst
  k: 2.25e-7
  omega: 125.0
time:
  mode: steady
  steps: 3000
  tolerance: 1.0e-7
solver:
  convection: linear-upwind
  velocity_relaxation: 0.7
  pressure_relaxation: 0.3
verification:
  type: flat-plate
  wall: plate
  speed: 1.0
  length: 2.0
  span: 0.1
  station: 0.97008
  reference_cf: 0.00269085
  reference_cd: 0.00285332
