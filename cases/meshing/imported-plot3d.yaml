# A grid read from a user's file instead of a generator: a two-block
# formatted Plot3D duct (data/two-blocks.p3d, 320 hexahedra), the second block
# left-handed (its i runs in -x) and with a bump on its floor. Plot3D holds no
# boundary names, so `patches` names block faces; the faces the blocks share
# are welded into interior faces, and every other boundary face goes to
# `default_patch`. `oversea mesh` prints the import's notes (welded points,
# the mirrored block) and writes the grid for ParaView.
name: imported-plot3d
description: two-block Plot3D duct imported with named patches (meshing only)
grids:
  - name: duct
    import:
      format: plot3d
      file: data/two-blocks.p3d    # relative to this file
      plot3d_form: formatted
      patches:
        - {block: 1, face: imin, patch: inlet}
        - {block: 2, face: imin, patch: outlet}   # block 2's i runs from x = 3 to 1
        - {block: 1, face: kmin, patch: floor}
        - {block: 2, face: kmin, patch: floor}
      default_patch: sides
    patches:
      inlet: {type: inlet}
      outlet: {type: outlet}
      floor: {type: wall}
      sides: {type: slip}
