# The STR-like submarine of the overtaking configuration alone: hull, sail
# and three of its '+' tail fins (the fourth lies outside the half domain)
# on the same refined background, half domain y <= 0 with the vertical
# symmetry plane through the centreline, the sea surface z = 0 a symmetry
# plane, 3 m/s ahead (the background's stream runs aft, -x). This is the
# case that tells whether the hull-appendage junctions assemble on their own:
# there each grid's receptors fall in the other's receptors or in its cells
# that straddle the wall, and take the field cells around those (`oversea
# mesh` counts them per grid as "receptors from field cells around a
# non-field cell"). 0 orphans, and flow runs on all six grids together.
# The grids are coarse (the hull's first cell 5 cm, y+ about 5000 at this
# speed), so the run is a check of the coupling, not a prediction.
# summary.json: cells_total, orphans_total, assembly_time_s.
name: submarine-appended
description: STR-like submarine with sail and tail fins on a refined background, half domain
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
