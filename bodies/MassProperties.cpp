#include "bodies/MassProperties.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"

namespace oversea {

namespace {

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

std::string str(const Mat3& m) {
  std::ostringstream o;
  o << "[[" << m(0, 0) << ", " << m(0, 1) << ", " << m(0, 2) << "], [" << m(1, 0) << ", " << m(1, 1)
    << ", " << m(1, 2) << "], [" << m(2, 0) << ", " << m(2, 1) << ", " << m(2, 2) << "]]";
  return o.str();
}

}  // namespace

Mat3 MassProperties::inertia_about_cg() const {
  const Vec3& r = centre_of_gravity;
  return inertia - mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
}

void MassProperties::validate(const std::string& body) const {
  // Checked every time step (mass may change): build messages only on failure.
  const auto fail = [&](const std::string& message) {
    throw InputError("body '" + body + "': " + message);
  };
  if (!(std::isfinite(mass) && mass > 0))
    fail("mass must be positive and finite [kg], got " + std::to_string(mass));
  if (!(inertia.allFinite() && centre_of_gravity.allFinite() && centre_of_buoyancy.allFinite()))
    fail("inertia, centre of gravity and centre of buoyancy must be finite");
  const Real scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    fail("inertia tensor must be symmetric (Ixy = Iyx, ...), got " + str(inertia));
  // Checked about the CG: a tensor about another point adds a point-mass term
  // that can hide an impossible body (or a CG offset inconsistent with it).
  const Mat3 icg = inertia_about_cg();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (icg + icg.transpose()),
                                                Eigen::EigenvaluesOnly);
  const Vec3 principal = eig.eigenvalues();  // ascending
  const auto moments = [&] {
    return std::to_string(principal(0)) + ", " + std::to_string(principal(1)) + ", " +
           std::to_string(principal(2)) + " kg m²";
  };
  if (!(principal(0) > 1e-12 * scale))
    fail("inertia about the CG must be positive definite; its principal moments are " + moments() +
         " (give the tensor about the body origin, consistent with the CG offset, with "
         "products of inertia entered as −Ixy off the diagonal)");
  if (principal(0) + principal(1) < principal(2) * (1 - 1e-12))
    fail("principal moments of inertia about the CG " + moments() +
         " violate the triangle inequality I1 + I2 >= I3: no real body has them");
  if (!(std::isfinite(volume) && volume >= 0))
    fail("displaced volume must be >= 0 [m³], got " + std::to_string(volume));
  if (!(std::isfinite(density) && density >= 0))
    fail("water density must be >= 0 [kg/m³], got " + std::to_string(density));
  if (!(std::isfinite(gravity) && gravity >= 0))
    fail("gravity must be >= 0 [m/s²], got " + std::to_string(gravity));
}

MassSchedule constant_mass(const MassProperties& properties) {
  return [properties](Real) { return properties; };
}

Mat6 rigid_body_mass_matrix(const MassProperties& p) {
  Mat6 m = Mat6::Zero();
  const Mat3 s = p.mass * skew(p.centre_of_gravity);
  m.topLeftCorner<3, 3>() = p.mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -s;
  m.bottomLeftCorner<3, 3>() = s;
  m.bottomRightCorner<3, 3>() = p.inertia;
  return m;
}

}  // namespace oversea
