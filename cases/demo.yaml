# The built-in demo (`oversea demo`): the most telling case this version can
# run in a few minutes on 2 cores. A 300 m tanker overtakes the STR-like
# submarine with 4 m between its keel and the sail's tip: the study's
# prescribed "P-run" at c = 4 m (shared/PHYSICS.md, tanker overtaking), the
# submarine held straight and level at 3 m/s, the tanker at 7 m/s, both
# heading North (+x). Seen from the submarine (a frame in uniform motion, so
# no apparent force): the sea streams at 3 m/s from ahead and the tanker's
# grid moves forward at 4 m/s over the fixed background and the submarine's
# hull and sail grids, re-assembled every step (hole cutting, donors, 0
# orphans along the whole path), with SST and its wall distance following.
# The bow starts 100 m behind the submarine's midlength and ends 460 m ahead
# of it (140 s at dt 1 s). Half domain (vertical symmetry plane through both
# centrelines; the sea surface z = 0 a symmetry plane, as in the study).
#
# Coarse on purpose (57 000 cells, y+ in the thousands), second-order
# (linear-upwind) convection. (With the tanker's grid offset straight along
# its wall normals, linear-upwind diverged at t = 27-51 s in that grid's
# sliver cells ahead of the bow; its lines now lean off its axis there,
# ship-hull pole_spreading.) Read it for the shape of the interaction, not
# its digits: the held submarine is pushed down ahead of the bow, sucked up
# and pitched bow-down as the bow passes, sucked up and pitched bow-up as
# the stern passes; its axial force peaks at several times its drag.
# Measured on 2 ranks (half body): Z +122 kN at t = 20 s and -141 kN at
# 37 s, M -7.45 MN m at 30 s and +5.39 MN m at 95 s, X -112 kN at 30 s
# against a drag of 11.4 kN once the tanker is far (first-order upwind
# gave twice that drag, 23.1 kN). The study (P-runs): vertical disturbance
# about 0.3-0.5 % of the buoyancy, axial force up to 7 times the drag; here
# (both halves) 0.92 % and 9.8 times. While the tanker's hull is over the
# sail (t = 36-40 s and 80-90 s) the loads saw-tooth from step to step by
# up to 90 kN (the re-assembly of a moving grid; two-body-passing.yaml shows
# the same); 1 and 2 ranks agree to 0.2 % at the peaks.
# Outputs: history.csv (the submarine's loads in body axes, submarine_X/Z/M,
# and the clearance), vtk/overset_flow.pvd every 10 steps (Threshold on
# iblank to hide holes), summary.json, plots/body_loads.png, forces.png.
name: demo
description: a 300 m tanker overtaking the STR-like submarine 4 m under its keel, coarse, half domain
grids:
  - name: background
    generator:
      type: refined-box
      min: [-1500.0, -300.0, 0.0]
      max: [1500.0, 0.0, 600.0]
      cells: [80, 8, 16]
      boxes:
        - {min: [-600.0, -150.0, 0.0], max: [700.0, 0.0, 190.0], level: 1}
        - {min: [-480.0, -60.0, 0.0], max: [580.0, 0.0, 75.0], level: 2}
        - {min: [-90.0, -30.0, 0.0], max: [90.0, 0.0, 56.0], level: 3}
        - {min: [-50.0, -15.0, 16.0], max: [50.0, 0.0, 48.0], level: 4}
    patches:
      y_max: {type: symmetry}
      z_min: {type: symmetry}
  - name: tanker
    generator:
      type: ship-hull
      hull: {length: 300.0, draught: 17.9, displacement: 161000.0, block_coefficient: 0.80}
      n_axial: 64
      n_around: 12
      outer_distance: 30.0
      first_cell_height: 0.2
      growth_ratio: 1.3
      sides: y-positive
    transform: {yaw_deg: 180, translation: [-100.0, 0.0, 0.0]}
    # 7 m/s North, seen from the submarine at 3 m/s.
    motion: {type: constant-velocity, velocity: [4.0, 0.0, 0.0]}
    patches:
      outer: {type: overset}
  - name: hull
    body: submarine
    generator:
      type: body-of-revolution
      profile:
        type: submarine
        length: 70.0
        length_to_diameter: 8.75
        nose_fraction: 0.15
        tail_fraction: 0.25
        nose_exponent: 2.0
        tail_exponent: 2.0
        tail_cap_fraction: 0.1
      n_axial: 64
      n_around: 16
      end_spacing: 0.2
      outer_distance: 5.0
      first_cell_height: 0.1
      growth_ratio: 1.3
      normal_smoothing: 0.0
      sector: y-positive
    transform: {yaw_deg: 180, translation: [35.0, 0.0, 32.757]}
    patches:
      outer: {type: overset}
  - name: sail
    body: submarine
    generator:
      type: naca-appendage
      section: {chord: 12.0, thickness_ratio: 0.20, span: 6.857, root_depth: 1.0}
      n_span: 20
      n_around: 32
      outer_distance: 5.0
      first_cell_height: 0.1
      growth_ratio: 1.3
      sides: y-negative
    transform: {yaw_deg: 180, roll_deg: 180, translation: [18.0, 0.0, 28.757]}
    patches:
      outer: {type: overset}
flow:
  density: 1025.0
  kinematic_viscosity: 1.19e-6
  free_stream: [-3.0, 0.0, 0.0]
  initial_velocity: [-3.0, 0.0, 0.0]
time:
  mode: transient
  dt: 1.0
  steps: 140
turbulence:
  model: sst
  intensity: 0.05
  viscosity_ratio: 5.0
  wall_treatment: automatic
# Held (a motion without release_time): its loads in body axes go to
# history.csv; its mass properties default to a uniform solid of its grids'
# surfaces (not used while it is held).
bodies:
  - name: submarine
    grids: [hull, sail]
    motion: {type: constant-velocity, velocity: [0.0, 0.0, 0.0]}
solver:
  convection: linear-upwind
output:
  interval: 10
