# The fully appended DARPA SUBOFF (AFF-8: bare hull, fairwater sail and four
# stern appendages) at model scale, from the equations of Groves, Huang &
# Chang (1989), DTRC/SHD-1298-01, as shared/reference/suboff_hull.json gives
# them, assembled over a refined background. Hull frame: x from the nose aft
# (m), the sail on top (-z, z down).
#   Sail: its own section (forebody, parallel middle, afterbody; t/c 0.181),
#   chord 0.36830 m (1.208333 ft) from x = 0.92445 m (3.032986 ft), the
#   uniform profile up to 0.45958 m from the axis (the report's 1.507813 ft),
#   then the report's elliptic cap: at every chordwise station a quarter
#   ellipse half the local half-thickness high, z2 = [z1^2 - (2(y - y0))^2]^(1/2),
#   so its crest rises to the apex at 0.47625 m (1.5625 ft) over the
#   parallel part and falls to the cap's base at both edges.
#   Root plane 0.2 m from the axis, inside the bow, which cuts the rest.
#   Stern appendages at 0, 90, 180 and 270 deg: SUBOFF's section, chord
#   c(y) = 0.88859 - 0.466308 y ft (y from the axis; linear in span, as the
#   taper is), trailing edge straight at x = 4.007 m (taper_axis 1), tips on
#   the 0.254 m radius. Root planes 0.061 m (0.2 ft) from the axis.
# The trailing edges are rounded to 0.002 c, which moves them 0.65 % of the
# chord forward; the leading edges are placed so the fins' rounded edges
# end at 4.007 m. For meshing: the first cells are not sized for a run.
#
# The hull-appendage junctions assemble without orphans: there each grid's
# receptors fall in the other's receptors, or in its cells that straddle
# the other's wall, and take the field cells around those (`oversea mesh`:
# "receptors from field cells around a non-field cell"); the hull's cells
# beside the thin fins' holes, outside the fins' grids, take the
# background's. Until receptor donors were refused (they chained into
# singular blocks) this case had 798 orphans.
# summary.json: cells_total, orphans_total, assembly_time_s.
name: suboff-appended
description: DARPA SUBOFF AFF-8 (hull, sail, four stern appendages), model scale, assembled
grids:
  - name: background
    generator:
      type: refined-box
      min: [-2.0, -2.0, -2.0]
      max: [10.0, 2.0, 2.0]
      cells: [48, 16, 16]
      # 0.25 m cells, halved four times to 1.6 cm about the sail and the
      # stern appendages (two boxes on the finest level).
      boxes:
        - {min: [-0.6, -0.6, -0.8], max: [5.2, 0.6, 0.6], level: 1}
        - {min: [-0.3, -0.45, -0.65], max: [4.8, 0.45, 0.45], level: 2}
        - {min: [-0.1, -0.36, -0.58], max: [4.6, 0.36, 0.36], level: 3}
        - {min: [0.8, -0.12, -0.54], max: [1.42, 0.12, -0.16], level: 4}
        - {min: [3.62, -0.31, -0.31], max: [4.25, 0.31, 0.31], level: 4}
    patches:
      x_min: {type: inlet}
      x_max: {type: outlet}
  - name: hull
    body: suboff
    generator:
      type: body-of-revolution
      profile: {type: suboff, scale: 1.0}
      n_axial: 128
      n_around: 48
      end_spacing: 0.004
      outer_distance: 0.12
      first_cell_height: 0.002
      growth_ratio: 1.2
      normal_smoothing: 0.5
    patches:
      outer: {type: overset}
  - name: sail
    body: suboff
    generator:
      type: naca-appendage
      section:
        profile: suboff-sail
        chord: 0.36830
        span: 0.27625
        tip_cap: 0.016669
        tip_cap_shape: elliptic
        root_depth: 0.02
      n_span: 32
      n_around: 48
      outer_distance: 0.05
      first_cell_height: 0.001
      growth_ratio: 1.2
    transform: {roll_deg: 180, translation: [0.92445, 0.0, -0.2]}
    patches:
      outer: {type: overset}
  - name: rudder-upper
    body: suboff
    generator:
      type: naca-appendage
      section:
        profile: suboff-fin
        chord: 0.24241
        span: 0.19304
        taper: 0.62868
        taper_axis: 1.0
        root_depth: 0.01
      n_span: 24
      n_around: 32
      outer_distance: 0.05
      first_cell_height: 0.0008
      growth_ratio: 1.2
    transform: {roll_deg: 180, translation: [3.76618, 0.0, -0.06096]}
    patches:
      outer: {type: overset}
  - name: rudder-lower
    body: suboff
    generator:
      type: naca-appendage
      section:
        profile: suboff-fin
        chord: 0.24241
        span: 0.19304
        taper: 0.62868
        taper_axis: 1.0
        root_depth: 0.01
      n_span: 24
      n_around: 32
      outer_distance: 0.05
      first_cell_height: 0.0008
      growth_ratio: 1.2
    transform: {translation: [3.76618, 0.0, 0.06096]}
    patches:
      outer: {type: overset}
  - name: stern-plane-starboard
    body: suboff
    generator:
      type: naca-appendage
      section:
        profile: suboff-fin
        chord: 0.24241
        span: 0.19304
        taper: 0.62868
        taper_axis: 1.0
        root_depth: 0.01
      n_span: 24
      n_around: 32
      outer_distance: 0.05
      first_cell_height: 0.0008
      growth_ratio: 1.2
    transform: {roll_deg: -90, translation: [3.76618, 0.06096, 0.0]}
    patches:
      outer: {type: overset}
  - name: stern-plane-port
    body: suboff
    generator:
      type: naca-appendage
      section:
        profile: suboff-fin
        chord: 0.24241
        span: 0.19304
        taper: 0.62868
        taper_axis: 1.0
        root_depth: 0.01
      n_span: 24
      n_around: 32
      outer_distance: 0.05
      first_cell_height: 0.0008
      growth_ratio: 1.2
    transform: {roll_deg: 90, translation: [3.76618, -0.06096, 0.0]}
    patches:
      outer: {type: overset}
