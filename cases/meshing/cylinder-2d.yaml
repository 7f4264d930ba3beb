# 2-D O-grid about a circular cylinder (D = 1 m) overset on a channel-like
# Cartesian background one cell thick: the layout of the Re = 100 cylinder of
# PEER-BASELINE.md (128 x 40 O-grid, first cell 0.006 D, r in [0.5, 1.5]).
name: cylinder-2d
description: 2-D cylinder O-grid over a Cartesian background (meshing only)
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-15.0, -15.0, -0.5]
      max: [30.0, 15.0, 0.5]
      cells: [220, 110, 1]
      two_d: true
    patches:
      x_min: {type: inlet}
      x_max: {type: outlet}
      y_min: {type: symmetry}
      y_max: {type: symmetry}
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 1.5
      n_around: 128
      n_radial: 40
      first_cell_height: 0.006
    patches:
      outer: {type: overset}
