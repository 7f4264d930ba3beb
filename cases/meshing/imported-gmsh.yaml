# A tetrahedral grid about a sphere (D = 1 m) made by Gmsh
# (data/sphere-tets.geo, saved as MSH 4.1 ASCII), overset on a Cartesian
# background. The file's physical surfaces name the patches; the closed
# `wall` patch becomes the body surface, so `oversea mesh` cuts the
# background's cells inside the sphere and writes iblank for ParaView.
name: imported-gmsh
description: Gmsh tetrahedral sphere grid over a Cartesian background (assembly only)
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-3.0, -3.0, -3.0]
      max: [3.0, 3.0, 3.0]
      cells: [24, 24, 24]
    patches:
      x_min: {type: inlet}
      x_max: {type: outlet}
  - name: sphere
    import:
      format: gmsh
      file: data/sphere-tets.msh   # relative to this file
    patches:
      outer: {type: overset}
assembly:
  fringe_layers: 2
  max_orphans: 0
