# Body-of-revolution O-grid about the DARPA SUBOFF bare hull (AFF-1) at model
# scale: length 4.356 m, maximum diameter 0.508 m. The meridian is the analytic
# hull of Groves, Huang & Chang (1989), "Geometric Characteristics of DARPA
# SUBOFF Models", DTRC/SHD-1298-01 (bow, parallel midbody, afterbody, elliptic
# cap), as transcribed in shared/reference/suboff_hull.json. The grid alone,
# for meshing; compare summary.json's body_surface.volume with the hull's
# 0.6992 m^3 (the polygonal sections of 48 sides keep 99.7 % of it).
name: suboff-hull
description: DARPA SUBOFF bare hull O-grid, model scale (Groves et al. 1989)
grids:
  - name: hull
    generator:
      type: body-of-revolution
      profile: {type: suboff, scale: 1.0}
      n_axial: 128
      n_around: 48
      end_spacing: 0.004
      outer_distance: 0.5
      first_cell_height: 0.002
      growth_ratio: 1.2
      # The afterbody is concave ahead of the cap, so the offsets need some
      # smoothing (0 folds the outer layers there); more raises the
      # non-orthogonality at the tail (1.0: 44 deg max, 0.5: 37 deg).
      normal_smoothing: 0.5
    patches:
      outer: {type: overset}
