# Body-fitted O-grid about the STR-like submarine's sail alone (shared/PHYSICS.md,
# "Geometry"): NACA 0020, chord 1.5 D = 12 m, span 6/7 D = 6.857 m from the
# root plane (z = 0, where the sail meets the hull) to the tip. The root
# section runs 1 m below the root plane, inside the hull, whose body cuts those
# cells when the sail grid is assembled with it; both ends are rounded caps the
# grid folds its two sides onto. The trailing edge is rounded to 0.002 c.
# The grid alone, for meshing; cases/interaction/ put it on the hull.
name: str-sail
description: STR-like sail O-grid (NACA 0020), for meshing
grids:
  - name: sail
    generator:
      type: naca-appendage
      section:
        chord: 12.0
        thickness_ratio: 0.20
        span: 6.857
        root_depth: 1.0
      n_span: 40
      n_around: 64
      outer_distance: 3.0
      first_cell_height: 0.02
      growth_ratio: 1.2
    patches:
      outer: {type: overset}
