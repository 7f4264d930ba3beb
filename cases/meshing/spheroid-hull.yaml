# Body-of-revolution O-grid about a 6:1 prolate spheroid (length 6 m,
# diameter 1 m) pitched 5 degrees nose-up: the hull-grid generator the
# submarine grids of later issues build on. Prisms at nose and tail, hexahedra
# elsewhere; compare summary.json's body_surface.volume with pi/6 * 6 * 1 m^3.
name: spheroid-hull
description: 6:1 prolate spheroid hull grid, pitched 5 deg
grids:
  - name: hull
    generator:
      type: body-of-revolution
      profile: {type: spheroid, semi_axis_x: 3.0, semi_axis_r: 0.5}
      n_axial: 96
      n_around: 48
      end_spacing: 0.01
      outer_distance: 0.75
      first_cell_height: 0.002
      growth_ratio: 1.2
    transform:
      pitch_deg: 5.0
    patches:
      outer: {type: overset}
