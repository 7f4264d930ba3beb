#pragma once
// A structured block of hexahedra on given node coordinates, with one patch
// per side (x_min, x_max, y_min, y_max, z_min, z_max), for tests that need a
// mesh without the grid generators. `map` moves each node (shear, jitter).

#include <functional>
#include <vector>

#include "mesh/MeshBuilder.hpp"

namespace oversea::test {

/// n + 1 equally spaced values on [a, b].
inline std::vector<Real> linspace(Real a, Real b, int n) {
  std::vector<Real> v(n + 1);
  for (int i = 0; i <= n; ++i)
    v[i] = a + (b - a) * i / n;
  return v;
}

/// The block's topology, cells numbered i fastest, then j, then k.
inline MeshTopology hex_box(const std::vector<Real>& xs, const std::vector<Real>& ys,
                            const std::vector<Real>& zs,
                            const std::function<Vec3(const Vec3&, int, int, int)>& map = {}) {
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1,
            nz = static_cast<int>(zs.size()) - 1;
  MeshBuilder b;
  auto id = [&](int i, int j, int k) { return Index((k * (ny + 1) + j) * (nx + 1) + i); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const Vec3 x(xs[i], ys[j], zs[k]);
        b.add_point(map ? map(x, i, j, k) : x);
      }
  const auto faces = local_faces(CellShape::hexahedron);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::vector<Index> c = {
            id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
            id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        b.add_cell(CellShape::hexahedron, c);
        const bool on[6] = {k == 0, k == nz - 1, j == 0, i == nx - 1, j == ny - 1, i == 0};
        const char* names[6] = {"z_min", "z_max", "y_min", "x_max", "y_max", "x_min"};
        for (int lf = 0; lf < 6; ++lf) {
          if (!on[lf])
            continue;
          std::vector<Index> loop;
          for (int q : faces[lf])
            loop.push_back(c[q]);
          b.add_boundary_face(loop, names[lf]);
        }
      }
  return b.build("box");
}

}  // namespace oversea::test
