#include "mesh/RigidTransform.hpp"

namespace oversea {

RigidTransform RigidTransform::inverse() const {
  RigidTransform inv;
  inv.rotation = rotation.conjugate();
  inv.translation = -(inv.rotation * translation);
  return inv;
}

RigidTransform operator*(const RigidTransform& a, const RigidTransform& b) {
  RigidTransform c;
  c.rotation = (a.rotation * b.rotation).normalized();
  c.translation = a.rotation * b.translation + a.translation;
  return c;
}

RigidTransform RigidTransform::from_euler(Real yaw, Real pitch, Real roll,
                                          const Vec3& translation) {
  // Body-to-inertial rotation R = Rz(ψ) Ry(θ) Rx(φ): yaw, then pitch, then roll.
  RigidTransform t;
  t.rotation = Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
               Eigen::AngleAxisd(roll, Vec3::UnitX());
  t.translation = translation;
  return t;
}

MeshGeometry transform_geometry(const MeshGeometry& reference, const RigidTransform& transform) {
  MeshGeometry g;
  const Mat3 r = transform.rotation.toRotationMatrix();
  g.face_area.resize(reference.face_area.size());
  g.face_centre.resize(reference.face_centre.size());
  g.cell_centre.resize(reference.cell_centre.size());
  for (std::size_t f = 0; f < reference.face_area.size(); ++f) {
    g.face_area[f] = r * reference.face_area[f];
    g.face_centre[f] = r * reference.face_centre[f] + transform.translation;
  }
  for (std::size_t c = 0; c < reference.cell_centre.size(); ++c) {
    g.cell_centre[c] = r * reference.cell_centre[c] + transform.translation;
  }
  g.cell_volume = reference.cell_volume;
  return g;
}

std::vector<Vec3> transform_points(const std::vector<Vec3>& points,
                                   const RigidTransform& transform) {
  const Mat3 r = transform.rotation.toRotationMatrix();
  std::vector<Vec3> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    out[i] = r * points[i] + transform.translation;
  return out;
}

}  // namespace oversea
