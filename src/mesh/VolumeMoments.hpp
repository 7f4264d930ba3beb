#pragma once
// Volume integrals of a solid up to second order — ∫dV, ∫x dV, ∫x xᵀ dV —
// accumulated from its oriented boundary triangles by the divergence
// theorem: each triangle (a, b, c) adds the signed tetrahedron (o, a, b, c)
// from a fixed reference point o, for which the integrals are closed-form
// (exact for a polyhedron). Only a closed, outward boundary gives the moments
// of a solid; a union's boundary may be fed piece by piece (assembly/SolidUnion).
// Per unit density: multiply by ρ for mass, first moment and inertia.

#include "core/Types.hpp"

namespace oversea {

/// Running zeroth, first and second volume moments about a reference point.
class VolumeMoments {
 public:
  /// Moments about `reference` [m]; a point near the solid keeps round-off at
  /// the solid's size rather than its distance from the origin.
  explicit VolumeMoments(const Vec3& reference = Vec3::Zero()) : m_reference(reference) {}

  /// Adds the boundary triangle (a, b, c), counter-clockwise seen from
  /// outside the solid (inertial or any one fixed frame) [m].
  void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c);
  /// Adds the moments of another CLOSED solid, shifted from its reference
  /// point to this one. (An open piece's moments depend on its reference
  /// point: pieces of one boundary must be accumulated about one point.)
  void add(const VolumeMoments& other);

  /// V = ∫dV [m³].
  Real volume() const { return m_volume; }
  /// Centroid ∫x dV / V [m] (undefined for V = 0).
  Vec3 centroid() const { return m_reference + m_first / m_volume; }
  /// Inertia tensor per unit density about the centroid,
  /// J = ∫(|r|² 1 − r rᵀ) dV with r = x − centroid [m⁵]; diagonal Ixx, Iyy,
  /// Izz and off-diagonals −Ixy, … (the tensor sign convention of
  /// bodies/MassProperties).
  Mat3 inertia_about_centroid() const;
  /// The reference point o [m].
  const Vec3& reference() const { return m_reference; }

 private:
  Vec3 m_reference;
  Real m_volume = 0;
  Vec3 m_first = Vec3::Zero();   // ∫(x − o) dV
  Mat3 m_second = Mat3::Zero();  // ∫(x − o)(x − o)ᵀ dV
};

}  // namespace oversea
