#include "bodies/SpheroidAddedMass.hpp"

#include <cmath>
#include <numbers>

#include "core/Error.hpp"

namespace oversea {

LambCoefficients lamb_spheroid_coefficients(Real length_over_diameter) {
  require_input(std::isfinite(length_over_diameter) && length_over_diameter >= 1,
                "equivalent spheroid: length/diameter must be >= 1 (prolate), got " +
                    std::to_string(length_over_diameter));
  const Real ratio = 1 / length_over_diameter;  // b/a
  const Real e = std::sqrt(1 - ratio * ratio);
  // The closed forms cancel like 1/e³ near the sphere; below this the sphere's
  // values are closer than the round-off of the formulas (differences ~e²).
  if (e < 1e-2)
    return {0.5, 0.5, 0.0};
  const Real e2 = e * e, e3 = e2 * e;
  const Real log_term = std::log((1 + e) / (1 - e));
  const Real alpha0 = 2 * (1 - e2) / e3 * (0.5 * log_term - e);
  const Real beta0 = 1 / e2 - (1 - e2) / (2 * e3) * log_term;
  LambCoefficients k;
  k.k1 = alpha0 / (2 - alpha0);
  k.k2 = beta0 / (2 - beta0);
  k.kprime = e2 * e2 * (beta0 - alpha0) / ((2 - e2) * (2 * e2 - (2 - e2) * (beta0 - alpha0)));
  return k;
}

HydrodynamicDerivatives equivalent_spheroid_derivatives(Real length, Real diameter, Real density,
                                                        const Vec3& centre) {
  require_input(std::isfinite(length) && std::isfinite(diameter) && length > 0 && diameter > 0,
                "equivalent spheroid: length and diameter must be positive [m], got " +
                    std::to_string(length) + " and " + std::to_string(diameter));
  require_input(diameter <= length, "equivalent spheroid: diameter " + std::to_string(diameter) +
                                        " m exceeds length " + std::to_string(length) +
                                        " m (only prolate spheroids are covered)");
  require_input(
      std::isfinite(density) && density > 0,
      "equivalent spheroid: density must be positive [kg/m³], got " + std::to_string(density));
  require_input(centre.allFinite(), "equivalent spheroid: centre must be finite");
  const Real a = 0.5 * length, b = 0.5 * diameter;
  const Real fluid_mass = density * 4.0 / 3.0 * std::numbers::pi * a * b * b;
  const Real fluid_inertia = fluid_mass * (a * a + b * b) / 5;
  const LambCoefficients k = lamb_spheroid_coefficients(length / diameter);
  Vec6 diag;
  diag << k.k1 * fluid_mass, k.k2 * fluid_mass, k.k2 * fluid_mass, 0, k.kprime * fluid_inertia,
      k.kprime * fluid_inertia;
  // Velocities at the centre are T s with T = [[I, −S(c)], [0, I]]; kinetic
  // energy ½ sᵀ Tᵀ M_c T s gives the matrix about the body origin.
  Mat6 t = Mat6::Identity();
  Mat3 s;
  s << 0, -centre.z(), centre.y(), centre.z(), 0, -centre.x(), -centre.y(), centre.x(), 0;
  t.topRightCorner<3, 3>() = -s;
  HydrodynamicDerivatives d;
  d.added_mass = t.transpose() * diag.asDiagonal() * t;
  return d;
}

}  // namespace oversea
