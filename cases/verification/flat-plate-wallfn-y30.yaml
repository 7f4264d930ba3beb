# The NASA TMR flat plate of flat-plate-sst.yaml (issue 6; Re = 5e6 per
# metre, the same free stream and turbulence) with wall functions: the
# automatic wall treatment (turbulence.wall_treatment: automatic) on a grid
# whose first cell is 3.23e-4 m high, its centre at y+ about 30 at x = 0.97
# (u_tau 0.0366 m/s), 44 cells across the layer growing by 1.15. The issue
# asks Cf within 5 % of the resolved answer (flat-plate-sst.yaml: 0.0026763
# on its grid; TMR's finest-grid 0.00269085 is the reference here).
# summary.json: flow.cf_at_0p97, flow.cd_plate.
name: flat-plate-wallfn-y30
description: NASA TMR flat plate, Re 5e6 per metre, SST with wall functions, first-cell y+ 30
grids:
  - name: plate
    generator:
      type: cartesian-box
      min: [-0.333333, 0.0, -0.05]
      max: [2.0, 1.0, 0.05]
      cells: [96, 44, 1]
      two_d: true
      stretching:
        x: {kind: core, from: -0.05, to: 0.05, core_cells: 20}
        y: {kind: geometric, growth_ratio: 1.15}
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
  wall_treatment: automatic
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
