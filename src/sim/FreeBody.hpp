#pragma once
// Free bodies of a case (issue 5): the `bodies:` section. Each body carries
// one or more component grids, which move rigidly with it; its loads are the
// pressure and viscous forces on every wall patch of those grids, and its
// motion follows from the 6-DOF equations (bodies/), integrated by the BDF2
// predictor–corrector inside every flow time step.
//
//   bodies:
//     - name: cylinder
//       grids: [cylinder]          # the grids that move with it
//       origin: [0, 0, 0]          # body origin at t = 0 [m], inertial (default:
//                                  # the first grid's placement)
//       mass: 392.7                # [kg]
//       centre_of_gravity: [0, 0, 0]   # from the origin, body axes [m]
//       inertia: [10, 10, 10]      # Ix, Iy, Iz about the origin [kg m^2]
//       volume: 0.0785             # displaced [m^3] (buoyancy; default 0)
//       centre_of_buoyancy: [0, 0, 0]  # default: the centre of gravity
//       # or, without mass: and inertia: (both or neither), a uniform solid
//       # filling the union of the body surfaces of its grids (sim/BodyMassProperties):
//       solid_density: 1025        # [kg/m^3], default the fluid's (neutrally
//                                  # buoyant); volume, centre_of_gravity and
//                                  # centre_of_buoyancy then default to the
//                                  # surfaces' volume and its centroid
//       gravity: 9.80665           # along inertial +z (z down, seed axes)
//       velocity: [0, 0, 0, 0, 0, 0]   # initial u v w p q r, body axes
//       free: [surge, heave]       # free DOFs (default all six)
//       external_force: [0, 0, 0]  # constant push, inertial axes [N]
//       motion: {type: constant-velocity, velocity: [1, 0, 0]}  # held on this
//       release_time: 2.0          # course until then [s], free after it
//                                  # (motion without release_time: always held)
//       integrator:
//         corrector: newton        # or relaxed-fixed-point
//         relaxation: 0.5          # fixed point's gamma (1: plain)
//         min_correctors: 2
//         max_correctors: 3
//         fluid_iterations: 2      # flow outer iterations between correctors
//         position_tolerance: 1.0e-6
//         angle_tolerance: 1.0e-4
//         added_mass: [m11 .. m66] # diagonal of Newton's added-mass estimate
//         # or equivalent_spheroid: {length, diameter}
//         # or coefficient_jacobian: {length, speed, coefficients: {table,
//         #    configuration, values: {...}}}  (the coefficient model's added
//         #    mass and its damping straight ahead at speed, as the seed's CFD runs)
//       subsystems:                # optional: a submarine's planes, propeller,
//         length: 70               # tanks, actuators and their commands, whose
//         control_surfaces: {...}  # loads add to the flow's (seed 2.4) and whose
//         propeller: {...}         # tanks set the mass (the body's mass is then
//         ballast: {...}           # the dry body's); keys as in a fast-mode
//         actuators: {...}         # case (sim/ManoeuvreCase.hpp)
//         commands: {...}
//         autopilot: {...}
//         zig_zag: {...}

#include <optional>
#include <string>
#include <vector>

#include "bodies/BodyState.hpp"
#include "bodies/DofMask.hpp"
#include "bodies/IntegratorOptions.hpp"
#include "bodies/MassProperties.hpp"
#include "bodies/SubmarineSubsystems.hpp"
#include "core/CaseSection.hpp"
#include "sim/GridMotion.hpp"

namespace oversea {

/// A body given without mass: and inertia:: a uniform solid filling its body
/// surfaces, whose mass properties are known only once the grids are
/// (body_mass_properties, at the start of a run).
struct UniformSolidSpec {
  Real density = 0;  ///< ρs [kg/m³]
  /// Overrides of what the surfaces give: CG and CB from the origin, body
  /// axes [m]; displaced volume [m³].
  std::optional<Vec3> centre_of_gravity, centre_of_buoyancy;
  std::optional<Real> volume;
};

/// One free body as the case gives it.
struct FreeBodySpec {
  std::string name;
  std::vector<std::string> grids;
  std::optional<Vec3> origin;  ///< absent: the first grid's placement
  /// As given; for a uniform solid only ρ and g until body_mass_properties.
  MassProperties mass;
  std::optional<UniformSolidSpec> uniform_solid;  ///< absent: mass and inertia given
  bool volume_given = false;                      ///< `volume:` in the case
  DofMask dofs;
  IntegratorOptions integrator;
  int fluid_iterations = 2;  ///< outer iterations between correctors
  Vec6 velocity = Vec6::Zero();
  Vec3 external_force = Vec3::Zero();  ///< inertial axes [N]
  /// Held on this course (`motion:`, its centre by default the origin) until
  /// release_time, free after it; absent: free from the start.
  std::optional<GridMotion> motion;
  Real release_time = 0;  ///< +inf when held for the whole run
  /// A submarine's subsystems (`subsystems:`), their loads added to the flow's.
  std::optional<SubmarineSubsystemsOptions> subsystems;
  std::string where;  ///< file:line of the entry
};

/// Reads the optional `bodies:` list; the fluid's `density` enters the
/// buoyancy. Throws InputError naming file, line and key for bad or
/// inconsistent input (mass not positive, inertia not positive definite,
/// only one of mass and inertia, duplicate names, a grid in two bodies).
std::vector<FreeBodySpec> read_free_bodies(const CaseSection& root, Real density);

}  // namespace oversea
