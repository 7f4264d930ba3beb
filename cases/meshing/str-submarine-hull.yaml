# Body-of-revolution O-grid about a parametric submarine hull with the
# proportions of the study's DRDC-STR-like submarine (shared/PHYSICS.md,
# "Geometry"): L = 70 m, L/D = 8.75 (D = 8 m), rounded nose, cylindrical
# midbody, parabolic tail closed by a small spherical cap. The study's offsets
# are not available; nose and tail fractions are chosen so the bare hull
# displaces about 3000 t of sea water (2950 m^3), the study's displacement.
# No sail or fins yet. The grid alone, for meshing: first_cell_height is not
# sized for the full-scale wall functions (y+ 30-80) of a flow run.
name: str-submarine-hull
description: STR-like 70 m submarine bare hull O-grid (parametric)
grids:
  - name: hull
    generator:
      type: body-of-revolution
      profile:
        type: submarine
        length: 70.0
        length_to_diameter: 8.75
        nose_fraction: 0.15
        tail_fraction: 0.25
        nose_exponent: 2.0
        tail_exponent: 2.0
        tail_cap_fraction: 0.1
      n_axial: 128
      n_around: 48
      end_spacing: 0.05
      outer_distance: 8.0
      first_cell_height: 0.03
      growth_ratio: 1.2
      # The hull is convex, so straight wall-normal offsets cannot cross
      # (max non-orthogonality 2.8 deg, against 33 deg with the default 1.0).
      normal_smoothing: 0.0
    patches:
      outer: {type: overset}
