# In-line oscillating cylinder in fluid at rest (Dutsch et al. 1998; issue 5):
# D = 1 m, Um = 1 m/s, KC = Um/(f D) = 5, Re = Um D/nu = 100, so f = 0.2 Hz,
# nu = 0.01 m^2/s and x(t) = -A sin(2 pi f t), A = KC D/(2 pi) = 0.7958 m
# (../shared/reference/dutsch1998.json). An O-grid to 12 D moves with the
# cylinder through still fluid: mesh-motion fluxes, moving wall, far field
# switching by the flux relative to its moving faces.
# verification frame-comparison solves the same grid a second time, fixed
# in the frame that moves with the cylinder (apparent force -a, far field
# -v_frame), and compares the two wall-force histories over the last two
# periods: force_rms_error, their RMS difference over the force amplitude
# (the issue asks <= 0.02). oscillating-cylinder.yaml is the issue's own
# setup: an O-grid moving over a fixed background.
# Fast version (one period, coarse): --set grids.cylinder.generator.n_around=48
#   --set time.steps=125 --set time.dt=0.04 --set verification.analysis_start=0
# summary.json: flow.force_rms_error, flow.motion; frame run in frame/
name: oscillating-cylinder-one-grid
description: in-line oscillating cylinder, Re 100, KC 5, moving O-grid against a translating frame
grids:
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 12.0
      n_around: 128
      first_cell_height: 0.01
      growth_ratio: 1.08
      thickness: 0.1
    patches:
      wall: {type: wall}
      outer: {type: far-field}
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
  wall: wall
  analysis_start: 10.0
