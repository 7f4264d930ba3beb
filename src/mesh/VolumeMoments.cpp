#include "mesh/VolumeMoments.hpp"

namespace oversea {

void VolumeMoments::add_triangle(const Vec3& a0, const Vec3& b0, const Vec3& c0) {
  const Vec3 a = a0 - m_reference, b = b0 - m_reference, c = c0 - m_reference;
  const Real v = a.dot(b.cross(c)) / 6.0;  // signed: negative where the boundary faces o
  // Tetrahedron with vertices 0, a, b, c (the apex o contributes nothing):
  //   ∫x dV = V (a + b + c) / 4,
  //   ∫x xᵀ dV = V / 20 (a aᵀ + b bᵀ + c cᵀ + s sᵀ), s = a + b + c
  // (the monomial integrals over a simplex, e.g. Tonon, J. Math. Stat. 1 (2005) 8-11).
  const Vec3 s = a + b + c;
  m_volume += v;
  m_first += v / 4.0 * s;
  m_second +=
      v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
}

void VolumeMoments::add(const VolumeMoments& other) {
  // Shift the other's moments to this reference: x − o = (x − o') + e.
  const Vec3 e = other.m_reference - m_reference;
  m_volume += other.m_volume;
  m_first += other.m_first + other.m_volume * e;
  m_second += other.m_second + other.m_first * e.transpose() + e * other.m_first.transpose() +
              other.m_volume * e * e.transpose();
}

Mat3 VolumeMoments::inertia_about_centroid() const {
  // Shift the second moment from o to the centroid (parallel axis):
  // ∫r rᵀ = ∫(x−o)(x−o)ᵀ − V d dᵀ with d = centroid − o.
  const Vec3 d = m_first / m_volume;
  const Mat3 second = m_second - m_volume * d * d.transpose();
  return second.trace() * Mat3::Identity() - second;
}

}  // namespace oversea
