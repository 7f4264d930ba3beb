#pragma once
// Readers of the parts of a body's case section that CFD bodies (`bodies:`)
// and fast-mode submarines (`submarine:`) share: mass properties, free
// degrees of freedom, the BDF2 integrator's options, six-number vectors.

#include <filesystem>
#include <string>

#include "bodies/CoefficientHydrodynamics.hpp"
#include "bodies/DofMask.hpp"
#include "bodies/IntegratorOptions.hpp"
#include "bodies/MassProperties.hpp"
#include "core/CaseSection.hpp"
#include "core/Error.hpp"

namespace oversea {

/// Runs `validate` (a bodies/ options check) and rethrows its InputError
/// prefixed with the section's file:line and key path.
template <class Validate>
void validated(const CaseSection& s, Validate&& validate) {
  try {
    validate();
  } catch (const InputError& e) {
    throw InputError(s.where() + ": " + s.path() + ": " + e.what());
  }
}

/// `key: [a, b, c, d, e, f]` of section `s`, or `fallback` if absent
/// (InputError naming the key unless six numbers).
Vec6 read_six(const CaseSection& s, const std::string& key, const Vec6& fallback);

/// mass, centre_of_gravity, inertia [Ix, Iy, Iz] about the origin, volume,
/// centre_of_buoyancy (default: the CG), gravity; ρ from the fluid. Not
/// validated: the caller does, with its body's name.
MassProperties read_mass_properties(const CaseSection& s, Real density);

/// `free: [surge, …]` (default all six).
DofMask read_free_dofs(const CaseSection& s);

/// A coefficient model from its section: `table` (a file in the format of
/// reference/suboff_coefficients.csv, relative to `directory`) with the rows
/// of `configuration` (vertical plane) and `horizontal_configuration`,
/// `mirror_horizontal_plane`, and `values` overriding or adding single
/// coefficients; validated (InputError naming the key).
CoefficientHydrodynamicsOptions read_coefficient_model(const CaseSection& coefficients, Real length,
                                                       Real density,
                                                       const std::filesystem::path& directory);

/// The optional `integrator:` section of `s` into `options` (and the flow
/// iterations between correctors into `fluid_iterations`, if given), then
/// validated for `body`. Newton's Jacobian: `added_mass` (diagonal),
/// `equivalent_spheroid: {length, diameter}`, or `coefficient_jacobian:
/// {length, speed, coefficients: {...}}` (tables relative to the case file).
void read_integrator_options(const CaseSection& s, Real density, const std::string& body,
                             IntegratorOptions& options, int* fluid_iterations);

}  // namespace oversea
