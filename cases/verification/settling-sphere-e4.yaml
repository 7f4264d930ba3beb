# Settling sphere, ten Cate et al. (2002) case E4 (issue 5;
# ../shared/reference/ten_cate_2002.json): a nylon sphere (d = 15 mm,
# 1120 kg/m^3) released from rest 127.5 mm above the bottom of a closed
# 100 x 100 x 160 mm container of silicon oil (rho 960 kg/m^3, mu 0.058
# Pa s, so nu = 6.042e-05 m^2/s), settles under gravity. Measured terminal
# velocity 0.128 m/s (Re 31.9). Axes as in the seed: z down, the container's
# top at z = 0 and its bottom at z = 0.16 m, gravity along +z.
# The sphere's O-grid (to r = 20 mm, 16 cells an edge) moves with it over
# a Cartesian background (1.25 mm cells about the path) with no-slip
# walls; every corrector re-assembles the two. Its weight and buoyancy are added analytically; the flow gives
# the rest (drag, added mass, history). Newton's Jacobian takes the added
# mass of a sphere, half the displaced fluid's.
# verification settling-sphere: terminal_velocity, the largest settling
# speed (before the bottom slows it), against reference_velocity; the issue
# asks within 5 %.
# summary.json: flow.terminal_velocity, flow.reference_velocity,
# flow.terminal_velocity_error, flow.bodies
name: settling-sphere-e4
description: ten Cate et al. (2002) E4, a sphere settling in a closed container, Re 31.9
grids:
  - name: container
    generator:
      type: cartesian-box
      min: [-0.05, -0.05, 0.0]
      max: [0.05, 0.05, 0.16]
      cells: [56, 56, 116]
      # 1.25 mm cells (d/12) where the sphere passes, growing outside: on
      # the uniform 2.5 mm cells of E1 the terminal velocity was 0.12111
      # m/s (-5.4 %), here 0.12212 m/s (-4.6 %).
      stretching:
        x: {kind: core, from: -0.0225, to: 0.0225, core_cells: 36}
        y: {kind: core, from: -0.0225, to: 0.0225, core_cells: 36}
        z: {kind: core, from: 0.01, to: 0.13, core_cells: 96}
    patches:
      x_min: {type: wall}
      x_max: {type: wall}
      y_min: {type: wall}
      y_max: {type: wall}
      z_min: {type: wall}
      z_max: {type: wall}
  - name: sphere
    generator:
      type: sphere-o-grid
      radius: 0.0075
      outer_radius: 0.02
      n_per_edge: 16
      first_cell_height: 0.0003
      growth_ratio: 1.15
    transform: {translation: [0.0, 0.0, 0.0325]}
    patches:
      wall: {type: wall}
      outer: {type: overset}
bodies:
  - name: sphere
    grids: [sphere]
    mass: 1.979203e-03
    inertia: [4.453208e-08, 4.453208e-08, 4.453208e-08]
    volume: 1.767146e-06
    gravity: 9.81
    free: [surge, sway, heave]
    integrator:
      corrector: newton
      added_mass: [8.482300e-04, 8.482300e-04, 8.482300e-04, 0.0, 0.0, 0.0]
      max_correctors: 4
assembly:
  # A background cell whose centre falls between the sphere's triangulated
  # surface and its O-grid's curved wall faces finds no donor now and then
  # (2 cells at t = 0.82 s in E1): it is kept out of the flow as a hole.
  max_orphans: 20
flow:
  density: 960
  kinematic_viscosity: 6.041667e-05
time:
  mode: transient
  scheme: bdf2
  dt: 0.005
  steps: 200
output:
  interval: 50
verification:
  type: settling-sphere
  body: sphere
  reference_velocity: 0.128
