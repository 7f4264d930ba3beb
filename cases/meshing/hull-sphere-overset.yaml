# Overset assembly in 3-D (meshing only): a prolate-spheroid hull pitched by
# 5 degrees and a sphere, each in its own body-fitted O-grid, over a stretched
# Cartesian background. `oversea mesh` cuts the background's cells inside the
# bodies, gives each overlap to the finer grid, and writes iblank for ParaView.
name: hull-sphere-overset
description: spheroid hull and sphere O-grids over a stretched background (3-D assembly)
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-6.0, -3.0, -3.0]
      max: [10.0, 3.0, 3.0]
      cells: [64, 32, 32]
      stretching:
        y: {kind: both-ends, first_cell_height: 0.12}
    patches:
      x_min: {type: inlet}
      x_max: {type: outlet}
  - name: hull
    generator:
      type: body-of-revolution
      profile: {type: spheroid, semi_axis_x: 2.0, semi_axis_r: 0.3}
      n_axial: 64
      n_around: 32
      end_spacing: 0.01
      outer_distance: 0.8
      first_cell_height: 0.002
      growth_ratio: 1.2
    patches:
      outer: {type: overset}
    transform:
      pitch_deg: 5.0
  - name: sphere
    generator:
      type: sphere-o-grid
      radius: 0.5
      outer_radius: 1.2
      n_per_edge: 12
      first_cell_height: 0.005
      growth_ratio: 1.2
    patches:
      outer: {type: overset}
    transform:
      translation: [5.0, 0.0, 0.0]
