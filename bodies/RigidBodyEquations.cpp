#include "bodies/RigidBodyEquations.hpp"

#include <Eigen/LU>

namespace oversea {

Vec6 inertial_coupling(const MassProperties& p, const Vec6& s) {
  const Vec3 v = s.head<3>();
  const Vec3 w = s.tail<3>();
  const Vec3& rg = p.centre_of_gravity;
  const Vec3 wxv = w.cross(v);
  Vec6 b;
  b.head<3>() = p.mass * (wxv + w.cross(w.cross(rg)));
  b.tail<3>() = w.cross(p.inertia * w) + p.mass * rg.cross(wxv);
  return b;
}

Vec6 hydrostatic_load(const MassProperties& p, const Eigen::Quaterniond& attitude) {
  // Unit gravity direction in body axes: third row of R, [−sθ, cθ sφ, cθ cφ].
  const Vec3 down = attitude.normalized().conjugate() * Vec3::UnitZ();
  const Vec3 weight = p.weight() * down;
  const Vec3 buoyancy = -p.buoyancy() * down;
  Vec6 f;
  f.head<3>() = weight + buoyancy;
  f.tail<3>() = p.centre_of_gravity.cross(weight) + p.centre_of_buoyancy.cross(buoyancy);
  return f;
}

Vec3 position_rate(const Eigen::Quaterniond& attitude, const Vec6& s) {
  return attitude.normalized() * Vec3(s.head<3>());
}

Vec4 quaternion_rate(const Eigen::Quaterniond& attitude, const Vec3& w) {
  const Eigen::Quaterniond q = attitude.normalized();
  const Eigen::Quaterniond d = q * Eigen::Quaterniond(0, w.x(), w.y(), w.z());
  return 0.5 * Vec4(d.w(), d.x(), d.y(), d.z());
}

Vec6 rigid_body_acceleration(const Mat6& mass_matrix, const MassProperties& p, const Vec6& s,
                             const Eigen::Quaterniond& attitude, const Vec6& external_load,
                             const DofMask& mask) {
  // Fixed rows become ṡ_k = 0; the columns of fixed DOFs then drop out of the
  // free rows, i.e. M_ff ṡ_f = (f − b)_f.
  Mat6 a = mass_matrix;
  Vec6 rhs = hydrostatic_load(p, attitude) + external_load - inertial_coupling(p, s);
  for (int i = 0; i < 6; ++i) {
    if (mask.is_free(i))
      continue;
    a.row(i).setZero();
    a.col(i).setZero();
    a(i, i) = 1;
    rhs(i) = 0;
  }
  return a.partialPivLu().solve(rhs);
}

Vec6 equation_imbalance(const MassProperties& p, const Vec6& s, const Vec6& sdot,
                        const Eigen::Quaterniond& attitude, const Vec6& hydrodynamic_load) {
  return hydrostatic_load(p, attitude) + hydrodynamic_load - inertial_coupling(p, s) -
         rigid_body_mass_matrix(p) * sdot;
}

}  // namespace oversea
