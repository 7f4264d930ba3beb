# A cylinder O-grid (D = 1 m, to r = 2 m) overset on a 2-D Cartesian
# background: `oversea mesh` cuts the background's cells inside the cylinder,
# lets the finer O-grid solve the overlap (implicit hole cutting), and writes
# each grid's iblank (1 field, 0 hole, -1 receptor, -2 orphan) for ParaView.
name: cylinder-overset
description: cylinder O-grid over a Cartesian background (assembly only)
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-8.0, -8.0, -0.05]
      max: [16.0, 8.0, 0.05]
      cells: [120, 80, 1]
      two_d: true
    patches:
      x_min: {type: far-field}
      x_max: {type: far-field}
      y_min: {type: far-field}
      y_max: {type: far-field}
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 2.0
      n_around: 96
      first_cell_height: 0.005
      growth_ratio: 1.1
      thickness: 0.1
    patches:
      wall: {type: wall}
      outer: {type: overset}
assembly:
  fringe_layers: 2
  max_orphans: 0
