# The tanker-over-submarine configuration of the study's overtaking runs
# (shared/PHYSICS.md, "Tanker overtaking", C1: sail-tip clearance c0 = 4 m
# under the keel), assembled once: the STR-like submarine (hull, sail and
# three of its four '+' tail fins) with its centre of buoyancy under the
# tanker's midship, both heading North (+x), half domain y <= 0 (the port
# side) with a vertical symmetry plane through both centrelines, and the sea
# surface z = 0 a symmetry plane (inertial axes: x North, y East, z down).
# The domain is the study's 10 Lt x 2 Lt x 2 Lt (half of it across), on a
# refined-box background whose finest level (2.3 m) surrounds the
# submarine. In the study the tanker starts 475 m astern; here it is over
# the submarine, where the grids overlap most.
#
# Geometry: the tanker is tanker-hull.yaml's (300 m, 17.9 m draught,
# 161 000 t). The submarine's axis is 32.757 m deep, so its sail tip (4 m
# hull radius + 6.857 m span above the axis) is 21.9 m deep, 4.0 m below the
# keel; the study's CB-to-sail-tip distance is 10.9 m. The starboard fin lies
# outside the half domain. `oversea mesh` reports per grid the cells, holes,
# receptors and orphans, the assembly time, and the sail-to-keel clearance
# from an FCL distance query between the bodies' triangulations.
# The submarine's grids alone assemble without orphans too
# (submarine-appended.yaml). Flow: both hulls still, a 3 m/s stream from
# ahead (SST, dt 0.01 s). The grids are coarse (y+ in the thousands), so a
# run is a check of the coupling of seven grids, not a prediction; the
# first step takes about 300 pressure iterations, later ones about 140.
# summary.json: cells_total, orphans_total, assembly_time_s, clearance_m.
name: overtaking-static
description: STR-like submarine 4 m under a 300 m tanker's keel, half domain, assembled
grids:
  - name: background
    generator:
      type: refined-box
      min: [-1500.0, -300.0, 0.0]
      max: [1500.0, 0.0, 600.0]
      cells: [80, 8, 16]
      boxes:
        - {min: [-450.0, -150.0, 0.0], max: [450.0, 0.0, 190.0]}
        - {min: [-300.0, -75.0, 0.0], max: [300.0, 0.0, 110.0]}
        - {min: [-200.0, -45.0, 0.0], max: [200.0, 0.0, 65.0]}
        - {min: [-60.0, -18.0, 14.0], max: [60.0, 0.0, 52.0]}
    patches:
      y_max: {type: symmetry}
      z_min: {type: symmetry}
  - name: tanker
    generator:
      type: ship-hull
      hull: {length: 300.0, draught: 17.9, displacement: 161000.0, block_coefficient: 0.80}
      n_axial: 96
      n_around: 16
      outer_distance: 15.0
      first_cell_height: 0.1
      growth_ratio: 1.25
      sides: y-positive
    # Hull frame: x from the bow aft, z down; turned to head North with the
    # midship over the submarine's centre of buoyancy.
    transform: {yaw_deg: 180, translation: [150.0, 0.0, 0.0]}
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
      n_axial: 96
      n_around: 24
      end_spacing: 0.1
      outer_distance: 5.0
      first_cell_height: 0.05
      growth_ratio: 1.25
      normal_smoothing: 0.0
      sector: y-positive
    # Nose at x = 35 m, so the midlength is at x = 0.
    transform: {yaw_deg: 180, translation: [35.0, 0.0, 32.757]}
    patches:
      outer: {type: overset}
  - name: sail
    body: submarine
    generator:
      type: naca-appendage
      section: {chord: 12.0, thickness_ratio: 0.20, span: 6.857, root_depth: 1.0}
      n_span: 32
      n_around: 48
      outer_distance: 3.0
      first_cell_height: 0.05
      growth_ratio: 1.25
      sides: y-negative
    # Sail frame: chord aft from the leading edge, span up from the root
    # plane at the hull's top (4 m above the axis); leading edge 17 m aft of
    # the nose.
    transform: {yaw_deg: 180, roll_deg: 180, translation: [18.0, 0.0, 28.757]}
    patches:
      outer: {type: overset}
  - name: fin-upper
    body: submarine
    generator:
      type: naca-appendage
      section: {chord: 4.0, thickness_ratio: 0.15, span: 3.4, taper: 0.8, root_depth: 0.5}
      n_span: 24
      n_around: 32
      outer_distance: 1.5
      first_cell_height: 0.03
      growth_ratio: 1.25
      sides: y-negative
    # Fins' leading edges 59 m aft of the nose, root planes 2.6 m from the
    # axis (inside the tail cone along the whole chord), tips 6 m out.
    transform: {yaw_deg: 180, roll_deg: 180, translation: [-24.0, 0.0, 30.157]}
    patches:
      outer: {type: overset}
  - name: fin-lower
    body: submarine
    generator:
      type: naca-appendage
      section: {chord: 4.0, thickness_ratio: 0.15, span: 3.4, taper: 0.8, root_depth: 0.5}
      n_span: 24
      n_around: 32
      outer_distance: 1.5
      first_cell_height: 0.03
      growth_ratio: 1.25
      sides: y-positive
    transform: {yaw_deg: 180, translation: [-24.0, 0.0, 35.357]}
    patches:
      outer: {type: overset}
  - name: fin-port
    body: submarine
    generator:
      type: naca-appendage
      section: {chord: 4.0, thickness_ratio: 0.15, span: 3.4, taper: 0.8, root_depth: 0.5}
      n_span: 24
      n_around: 32
      outer_distance: 1.5
      first_cell_height: 0.03
      growth_ratio: 1.25
    transform: {yaw_deg: 180, roll_deg: -90, translation: [-24.0, -2.6, 32.757]}
    patches:
      outer: {type: overset}
flow:
  density: 1025.0
  kinematic_viscosity: 1.19e-6
  free_stream: [-3.0, 0.0, 0.0]
  initial_velocity: [-3.0, 0.0, 0.0]
turbulence:
  model: sst
  intensity: 0.05
  viscosity_ratio: 5.0
  wall_treatment: automatic
time:
  mode: transient
  dt: 0.01
  steps: 20
