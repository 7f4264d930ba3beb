# Cubed-sphere O-grid about a sphere of diameter 1 m: `oversea mesh` writes it
# for ParaView (vtk/grids.pvd) with its quality fields and body surface.
name: sphere
description: cubed-sphere O-grid about a unit-diameter sphere
grids:
  - name: sphere
    generator:
      type: sphere-o-grid
      radius: 0.5
      outer_radius: 5.0
      n_per_edge: 16
      first_cell_height: 0.005
      growth_ratio: 1.15
    patches:
      wall: {type: wall}
      outer: {type: far-field}
