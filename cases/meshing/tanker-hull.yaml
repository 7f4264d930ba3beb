# Body-fitted grid about a parametric full-form tanker hull below its
# waterline, with the particulars of the study's SSPA720 tanker
# (shared/PHYSICS.md, "Geometry"): L = 300 m, draught 17.9 m, 161 000 t; its
# offsets are not available, so the beam (36.6 m) is solved from the
# displacement and an assumed block coefficient of 0.80. The waterline plane
# is the sea surface (patch waterplane, a symmetry plane); hull frame x from
# the bow aft, z down. `oversea mesh` logs the form, the wetted area and the
# centre of buoyancy of the triangulated hull against the form's.
name: tanker-hull
description: full-form 300 m tanker hull grid below the waterline (parametric)
grids:
  - name: tanker
    generator:
      type: ship-hull
      hull:
        length: 300.0
        draught: 17.9
        displacement: 161000.0
        block_coefficient: 0.80
        section_exponent: 8.0
      n_axial: 96
      n_around: 32
      outer_distance: 20.0
      first_cell_height: 0.05
      growth_ratio: 1.2
    patches:
      outer: {type: overset}
