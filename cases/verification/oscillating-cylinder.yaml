# In-line oscillating cylinder in fluid at rest (Dutsch et al. 1998; issue 5):
# D = 1 m, Um = 1 m/s, KC = Um/(f D) = 5, Re = Um D/nu = 100, so f = 0.2 Hz,
# nu = 0.01 m^2/s and x(t) = -A sin(2 pi f t), A = KC D/(2 pi) = 0.7958 m
# (../shared/reference/dutsch1998.json). The issue's setup: an O-grid to
# r = 2 D moves with the cylinder over a fixed Cartesian background (0.1 m
# cells over [-4, 4] x [-3, 3] m, stretched to 15 m). Every step the O-grid's
# cells move rigidly (mesh-motion fluxes from swept volumes), the grids are
# assembled again, and background cells the cylinder uncovers take their
# donors' values before they enter the systems.
# verification frame-comparison solves the case a second time with both
# grids fixed in the frame that moves with the cylinder (apparent force -a,
# far field -v_frame), and compares the two wall-force histories over the
# last two periods: force_rms_error, their RMS difference over the force
# amplitude (the issue asks <= 0.02). oscillating-cylinder-one-grid.yaml is
# the same flow on a lone O-grid to 12 D.
# Fast version (one period, coarse), as tests/cli/test_moving.py runs it:
#   --set grids.background.generator.cells=[60,52,1]
#   --set grids.background.generator.stretching.x.core_cells=40
#   --set grids.background.generator.stretching.y.core_cells=30
#   --set grids.cylinder.generator.n_around=64
#   --set grids.cylinder.generator.first_cell_height=0.02
#   --set grids.cylinder.generator.growth_ratio=1.15
#   --set time.dt=0.04 --set time.steps=125 --set verification.analysis_start=0
# summary.json: flow.force_rms_error, flow.max_orphans, flow.max_revived_cells,
# flow.assembly_s_per_step, flow.motion; frame run in frame/
name: oscillating-cylinder
description: in-line oscillating cylinder, Re 100, KC 5, O-grid moving over a background
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-15.0, -15.0, -0.05]
      max: [15.0, 15.0, 0.05]
      cells: [110, 92, 1]
      two_d: true
      stretching:
        x: {kind: core, from: -4.0, to: 4.0, core_cells: 80}
        y: {kind: core, from: -3.0, to: 3.0, core_cells: 60}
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
      n_around: 128
      first_cell_height: 0.01
      growth_ratio: 1.08
      thickness: 0.1
    patches:
      wall: {type: wall}
      outer: {type: overset}
    motion:
      type: harmonic
      centre: [0.0, 0.0, 0.0]
      amplitude: [-0.795775, 0.0, 0.0]
      frequency: 0.2
flow:
  kinematic_viscosity: 0.01
time:
  mode: transient
  scheme: bdf2
  dt: 0.01
  steps: 2000
output:
  interval: 500
verification:
  type: frame-comparison
  wall: cylinder/wall
  analysis_start: 10.0
