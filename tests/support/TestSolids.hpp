#pragma once
// Closed outward triangulations of analytic solids for the tests of volume
// moments, point-in-solid queries and unions: a box turned and moved, and a
// latitude-longitude ellipsoid (vertices on the surface, so inscribed).

#include <cmath>
#include <numbers>

#include "mesh/SurfaceMesh.hpp"

namespace oversea::test {

/// Box [0, a] × [0, b] × [0, c] mapped by x ↦ R x + t, two triangles a face.
inline SurfaceMesh box_surface(const Vec3& size, const Mat3& rotation = Mat3::Identity(),
                               const Vec3& translation = Vec3::Zero()) {
  SurfaceMesh s;
  s.name = "box";
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) * size.x(), ((k >> 1) & 1) * size.y(), ((k >> 2) & 1) * size.z());
    s.points.push_back(rotation * corner + translation);
  }
  // Each face as a quad counter-clockwise seen from outside, split in two.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

/// Ellipsoid x²/a² + y²/b² + z²/c² = 1 about `centre`: n_lat bands from
/// pole to pole (along z), n_lon points around each ring, outward.
inline SurfaceMesh ellipsoid_surface(const Vec3& semi_axes, int n_lat, int n_lon,
                                     const Vec3& centre = Vec3::Zero()) {
  SurfaceMesh s;
  s.name = "ellipsoid";
  const Real pi = std::numbers::pi;
  s.points.push_back(centre + Vec3(0, 0, -semi_axes.z()));
  for (int j = 1; j < n_lat; ++j) {
    const Real phi = -pi / 2 + pi * j / n_lat;
    for (int i = 0; i < n_lon; ++i) {
      const Real t = 2 * pi * i / n_lon;
      s.points.push_back(centre +
                         semi_axes.cwiseProduct(Vec3(std::cos(phi) * std::cos(t),
                                                     std::cos(phi) * std::sin(t), std::sin(phi))));
    }
  }
  s.points.push_back(centre + Vec3(0, 0, semi_axes.z()));
  const Index north = static_cast<Index>(s.points.size()) - 1;
  auto ring = [&](int j, int i) { return Index(1 + (j - 1) * n_lon + (i % n_lon)); };
  for (int i = 0; i < n_lon; ++i) {
    s.triangles.push_back({0, ring(1, i + 1), ring(1, i)});
    s.triangles.push_back({north, ring(n_lat - 1, i), ring(n_lat - 1, i + 1)});
  }
  for (int j = 1; j < n_lat - 1; ++j)
    for (int i = 0; i < n_lon; ++i) {
      s.triangles.push_back({ring(j, i), ring(j, i + 1), ring(j + 1, i + 1)});
      s.triangles.push_back({ring(j, i), ring(j + 1, i + 1), ring(j + 1, i)});
    }
  return s;
}

/// Latitude-longitude sphere of radius r about `centre`, outward.
inline SurfaceMesh sphere_surface(Real r, int n_lat, int n_lon, const Vec3& centre = Vec3::Zero()) {
  SurfaceMesh s = ellipsoid_surface(Vec3(r, r, r), n_lat, n_lon, centre);
  s.name = "sphere";
  return s;
}

}  // namespace oversea::test
