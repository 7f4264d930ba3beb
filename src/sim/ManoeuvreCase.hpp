#pragma once
// A fast-mode case (issue 8): `hydrodynamics: coefficients` — one submarine
// whose loads come from the coefficient model, with its control planes,
// propeller, ballast tanks, actuators, command schedules, autopilot or
// zig-zag rule, run through the same BDF2 integrators as a CFD body. Angles
// are in degrees in the file and radians here (DESIGN.md). Layout:
//
//   hydrodynamics: coefficients
//   include: str-like-submarine.yaml     # the boat, shared by the cases
//   time: {dt: 0.05, steps: 1200}
//   submarine:
//     name: submarine
//     length: 70                          # L of the coefficients [m]
//     density: 1025
//     dry: {mass, centre_of_gravity, inertia, volume, centre_of_buoyancy, gravity}
//     ballast: {tanks: [{volume, centroid, height, fill}], reservoir_air_mass,
//               blowing_constant, blow_start_time, air_temperature}
//     coefficients: {table: file.csv, configuration: "...",
//                    horizontal_configuration: "...", mirror_horizontal_plane: true,
//                    values: {K_v: -0.0035, ...}}   # values override the table
//     control_surfaces: {Z_deltas, M_deltas, Y_deltar, N_deltar, Z_deltab, M_deltab,
//                        X_deltas_deltas, X_deltar_deltar, X_deltab_deltab,
//                        stern_plane_limit, rudder_limit, bow_plane_limit, stall_angle}
//     propeller: {diameter, thrust_coefficients, torque_coefficients,
//                 thrust_deduction_factor, wake_fraction, wake_decay, wake_exponent,
//                 self_propulsion_advance_ratio | self_propulsion_resistance: {force, speed},
//                 max_advance_ratio}
//     actuators: {stern_planes | rudder | bow_planes | speed:
//                   {natural_frequency, damping_ratio, rate_limit, lower_limit, upper_limit}}
//     free: [surge, ...]
//     integrator: {...}                    # as a CFD body's
//     jacobian_scale: 1
//   initial: {position: [x0, y0, z0], yaw, pitch, roll (or "equilibrium"),
//             velocity: [u, v, w, p, q, r]}
//   commands: {stern_planes: [[t, deg], ...], rudder, bow_planes, speed: [[t, m/s]],
//              initial: {stern_planes, rudder, bow_planes, speed}}
//   autopilot: {depth: {proportional, integral, derivative}, pitch, heading,
//               max_pitch_command, stern_plane_limit, rudder_limit, stern_plane_sign,
//               rudder_sign, reaction_delay,
//               orders: [{time, depth | pitch | heading | speed}]}
//   zig_zag: {plane: vertical | horizontal, deflection, switch_angle, start_time, plane_sign}
//   manoeuvre: {type: rising | turning-circle | zig-zag | free, emergence_depth}

#include <filesystem>
#include <string>

#include "bodies/FastManoeuvre.hpp"
#include "core/CaseSection.hpp"

namespace oversea {

/// What the figures of merit of a fast-mode run are about.
enum class ManoeuvreKind { free, rising, turning_circle, zig_zag };

/// Everything a fast-mode run needs.
struct ManoeuvreCase {
  FastManoeuvreOptions options;
  BodyState initial;
  bool initial_roll_at_equilibrium = false;  ///< `initial.roll: equilibrium` (5.5)
  Real dt = 0.05;
  int steps = 0;
  ManoeuvreKind kind = ManoeuvreKind::free;
  /// rising: the run ends when the body origin rises to this depth [m] (the
  /// seed's "theoretical ocean surface": no free surface is modelled).
  Real emergence_depth = 0;
};

/// Whether the case asks for the fast mode (`hydrodynamics: coefficients`).
/// InputError for any other value (`cfd` is the default and needs grids).
bool is_fast_mode(const CaseSection& root);

/// Reads the fast-mode sections of `root`; files (coefficient tables) are
/// relative to `case_directory`. InputError naming file, line and key.
ManoeuvreCase read_manoeuvre_case(const CaseSection& root,
                                  const std::filesystem::path& case_directory);

}  // namespace oversea
