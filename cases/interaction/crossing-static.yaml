# The perpendicular crossing configuration of the study's run C5 (shared/
# PHYSICS.md: tanker heading West, submarine heading North 37.8 m deep, sail
# tip c0 = 9 m under the keel, passing under the tanker 0.75 Lt aft of its
# bow), assembled once with the submarine's sail right under that point
# (mid-chord on the tanker's centreline, so the sail tip's clearance is to
# the flat keel; the centre of buoyancy is 12 m further North). The full domain (no symmetry plane: the headings differ), the
# sea surface z = 0 a symmetry plane (inertial axes: x North, y East, z
# down); a refined-box background whose finest level (2.5 m) surrounds the
# submarine, the tanker in a 5 m level. All four tail fins. The grids are
# those of overtaking-static.yaml, whole instead of halved.
# The caveat of overtaking-static.yaml holds: the tanker's grid overlaps
# the sail-hull junction, whose orphans it serves.
# summary.json: cells_total, orphans_total, assembly_time_s, clearance_m.
name: crossing-static
description: STR-like submarine 9 m under a 300 m tanker's keel, perpendicular headings, assembled
grids:
  - name: background
    generator:
      type: refined-box
      min: [-1000.0, -1000.0, 0.0]
      max: [1000.0, 1000.0, 600.0]
      cells: [50, 50, 15]
      boxes:
        - {min: [-300.0, -400.0, 0.0], max: [300.0, 400.0, 200.0]}
        - {min: [-120.0, -300.0, 0.0], max: [120.0, 160.0, 120.0]}
        - {min: [-90.0, -260.0, 0.0], max: [70.0, 110.0, 70.0]}
        - {min: [-72.0, -20.0, 14.0], max: [48.0, 20.0, 60.0]}
    patches:
      z_min: {type: symmetry}
  - name: tanker
    generator:
      type: ship-hull
      hull: {length: 300.0, draught: 17.9, displacement: 161000.0, block_coefficient: 0.80}
      n_axial: 96
      n_around: 32
      outer_distance: 15.0
      first_cell_height: 0.1
      growth_ratio: 1.25
    # Hull frame: x from the bow aft, z down; heading West with the point
    # 225 m aft of the bow over the submarine.
    transform: {yaw_deg: 90, translation: [0.0, -225.0, 0.0]}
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
      n_around: 48
      end_spacing: 0.1
      outer_distance: 5.0
      first_cell_height: 0.05
      growth_ratio: 1.25
      normal_smoothing: 0.0
    # Nose at x = 23 m, so the sail's mid-chord is at x = 0.
    transform: {yaw_deg: 180, translation: [23.0, 0.0, 37.757]}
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
    # Sail frame: chord aft from the leading edge, span up from the root
    # plane at the hull's top (4 m above the axis); leading edge 17 m aft of
    # the nose.
    transform: {yaw_deg: 180, roll_deg: 180, translation: [6.0, 0.0, 33.757]}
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
    # Fins' leading edges 59 m aft of the nose, root planes 2.6 m from the
    # axis (inside the tail cone along the whole chord), tips 6 m out.
    transform: {yaw_deg: 180, roll_deg: 180, translation: [-36.0, 0.0, 35.157]}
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
    transform: {yaw_deg: 180, translation: [-36.0, 0.0, 40.357]}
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
    transform: {yaw_deg: 180, roll_deg: -90, translation: [-36.0, -2.6, 37.757]}
    patches:
      outer: {type: overset}
  - name: fin-starboard
    body: submarine
    generator:
      type: naca-appendage
      section: {chord: 4.0, thickness_ratio: 0.15, span: 3.4, taper: 0.8, root_depth: 0.5}
      n_span: 24
      n_around: 32
      outer_distance: 1.5
      first_cell_height: 0.03
      growth_ratio: 1.25
    transform: {yaw_deg: 180, roll_deg: 90, translation: [-36.0, 2.6, 37.757]}
    patches:
      outer: {type: overset}
