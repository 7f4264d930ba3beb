# Added-mass robustness (issue 5; seed appendix B): a circular cylinder
# (D = 1 m, span 0.1 m) half as dense as the water it displaces, released
# from rest, rises under its buoyancy. The grid is turned into the x-z plane
# (z down, the seed's axes, so gravity acts in the plane of the flow) and
# moves with the body: surge and heave free. Its added mass equals the
# displaced fluid's (C_a = 1 for a circle), twice its own mass, so the plain
# fixed point on the body's equations has the gain 2 and must diverge, while
# Newton with the added-mass Jacobian converges in two or three correctors.
# verification light-body runs both: the case's Newton run (outputs here),
# then 10 steps of the fixed point in fixed-point/.
# summary.json: flow.newton_converged, flow.fixed_point_diverged,
# flow.mass_ratio, flow.bodies (final state, correctors per step)
name: light-body
description: buoyant cylinder released in still water, Newton against the plain fixed point
grids:
  - name: cylinder
    generator:
      type: circle-o-grid
      radius: 0.5
      outer_radius: 10.0
      n_around: 64
      first_cell_height: 0.02
      growth_ratio: 1.12
      thickness: 0.1
    transform: {roll_deg: 90}
    patches:
      wall: {type: wall}
      outer: {type: far-field}
bodies:
  - name: cylinder
    grids: [cylinder]
    # half the displaced fluid's mass, rho V = 1 kg/m^3 x pi 0.5^2 x 0.1 m^3
    mass: 0.0392699
    inertia: [0.00249, 0.00491, 0.00249]
    volume: 0.0785398
    free: [surge, heave]
    integrator:
      corrector: newton
      added_mass: [0.0785398, 0.0, 0.0785398, 0.0, 0.0, 0.0]
      min_correctors: 2
      # The first step, an impulsive start, takes the most: with the walls'
      # second-order shear (2026-12-15) its fourth corrector moved the body
      # 1.01e-6 m, just over position_tolerance (1e-6); later steps take 2.
      max_correctors: 5
      fluid_iterations: 2
flow:
  kinematic_viscosity: 0.1
time:
  mode: transient
  scheme: bdf2
  dt: 0.01
  steps: 200
output:
  interval: 50
verification:
  type: light-body
