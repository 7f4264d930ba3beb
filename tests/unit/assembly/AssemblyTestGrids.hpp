#pragma once
// Small analytic grids and body surfaces for the assembly tests (unit_assembly
// may not link grids/, so these are built here with MeshBuilder).

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <vector>

#include "assembly/OversetGrid.hpp"
#include "mesh/MeshBuilder.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/SurfaceMesh.hpp"
#include "support/HexBox.hpp"
#include "support/TestSolids.hpp"

namespace oversea::test {

/// A mesh with its geometry, kept at a stable address (OversetGrid points to it).
struct OwnedGrid {
  MeshTopology topology;
  MeshGeometry geometry;
};

inline std::unique_ptr<OwnedGrid> own(MeshTopology topology) {
  auto g = std::make_unique<OwnedGrid>();
  g->topology = std::move(topology);
  g->geometry = compute_geometry(g->topology);
  return g;
}

/// Cartesian box of hexahedra, patches x_min … z_max.
inline std::unique_ptr<OwnedGrid> box_grid(const Vec3& lo, const Vec3& hi, int nx, int ny, int nz) {
  return own(hex_box(linspace(lo.x(), hi.x(), nx), linspace(lo.y(), hi.y(), ny),
                     linspace(lo.z(), hi.z(), nz)));
}

/// Annular O-grid about the z axis, one hexahedron thick on z ∈ [z0, z1]:
/// n_around × n_radial cells numbered around fastest, radii growing
/// geometrically from r_in to r_out; patches wall, outer, back, front.
inline std::unique_ptr<OwnedGrid> annulus_grid(Real r_in, Real r_out, int n_around, int n_radial,
                                               Real z0, Real z1) {
  MeshBuilder b;
  auto node = [&](int i, int j, int k) {
    return Index((i % n_around) + n_around * (j + (n_radial + 1) * k));
  };
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= n_radial; ++j)
      for (int i = 0; i < n_around; ++i) {
        const Real r = r_in * std::pow(r_out / r_in, Real(j) / n_radial);
        const Real t = 2 * std::numbers::pi * i / n_around;
        b.add_point(Vec3(r * std::cos(t), r * std::sin(t), k == 0 ? z0 : z1));
      }
  for (int j = 0; j < n_radial; ++j)
    for (int i = 0; i < n_around; ++i) {
      const std::array<Index, 8> v = {
          node(i, j, 0), node(i, j + 1, 0), node(i + 1, j + 1, 0), node(i + 1, j, 0),
          node(i, j, 1), node(i, j + 1, 1), node(i + 1, j + 1, 1), node(i + 1, j, 1)};
      b.add_cell(CellShape::hexahedron, v);
    }
  for (const char* p : {"wall", "outer", "back", "front"})
    b.declare_patch(p);
  for (int i = 0; i < n_around; ++i) {
    for (int side = 0; side < 2; ++side) {
      const int j = side == 0 ? 0 : n_radial;
      const std::array<Index, 4> f = {node(i, j, 0), node(i + 1, j, 0), node(i + 1, j, 1),
                                      node(i, j, 1)};
      b.add_boundary_face(f, side == 0 ? "wall" : "outer");
    }
  }
  for (int j = 0; j < n_radial; ++j)
    for (int i = 0; i < n_around; ++i) {
      for (int k = 0; k <= 1; ++k) {
        const std::array<Index, 4> f = {node(i, j, k), node(i, j + 1, k), node(i + 1, j + 1, k),
                                        node(i + 1, j, k)};
        b.add_boundary_face(f, k == 0 ? "back" : "front");
      }
    }
  return own(b.build("annulus"));
}

/// Spherical shell r ∈ [r_in, r_out] about the origin: a cubed sphere with
/// n × n equiangular cells per cube face and n_radial layers growing
/// geometrically; patches wall, outer.
inline std::unique_ptr<OwnedGrid> cubed_sphere_shell(Real r_in, Real r_out, int n, int n_radial) {
  MeshBuilder b;
  std::map<std::array<int, 4>, Index> ids;  // cube lattice node and layer → point
  auto point = [&](std::array<int, 3> lattice, int layer) {
    const std::array<int, 4> key = {lattice[0], lattice[1], lattice[2], layer};
    const auto it = ids.find(key);
    if (it != ids.end())
      return it->second;
    Vec3 d;
    for (int a = 0; a < 3; ++a)
      d[a] = std::tan(std::numbers::pi / 4 * (-1.0 + 2.0 * lattice[a] / n));
    const Real r = r_in * std::pow(r_out / r_in, Real(layer) / n_radial);
    const Index id = b.add_point(r * d.normalized());
    ids.emplace(key, id);
    return id;
  };
  b.declare_patch("wall");
  b.declare_patch("outer");
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
      auto lattice = [&](int i, int j) {
        std::array<int, 3> l{};
        l[axis] = side * n;
        l[u_axis] = i;
        l[v_axis] = j;
        return l;
      };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          // Base quad counter-clockwise seen from outside, so its normal
          // points to the next layer as VTK_HEXAHEDRON wants.
          std::array<std::array<int, 3>, 4> quad = {lattice(i, j), lattice(i + 1, j),
                                                    lattice(i + 1, j + 1), lattice(i, j + 1)};
          if (side == 0)
            std::swap(quad[1], quad[3]);
          for (int l = 0; l < n_radial; ++l) {
            std::array<Index, 8> v;
            for (int q = 0; q < 4; ++q) {
              v[q] = point(quad[q], l);
              v[q + 4] = point(quad[q], l + 1);
            }
            b.add_cell(CellShape::hexahedron, v);
            if (l == 0)
              b.add_boundary_face(std::span<const Index>(v.data(), 4), "wall");
            if (l == n_radial - 1)
              b.add_boundary_face(std::span<const Index>(v.data() + 4, 4), "outer");
          }
        }
    }
  return own(b.build("shell"));
}

/// Closed cylinder of radius r about the z axis on [z0, z1], outward.
inline SurfaceMesh cylinder_surface(Real r, Real z0, Real z1, int n_around) {
  SurfaceMesh s;
  s.name = "cylinder";
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < n_around; ++i) {
      const Real t = 2 * std::numbers::pi * i / n_around;
      s.points.emplace_back(r * std::cos(t), r * std::sin(t), k == 0 ? z0 : z1);
    }
  const Index bottom = static_cast<Index>(s.points.size());
  s.points.emplace_back(0, 0, z0);
  s.points.emplace_back(0, 0, z1);
  const Index top = bottom + 1;
  for (int i = 0; i < n_around; ++i) {
    const Index a = i, b = (i + 1) % n_around, c = a + n_around, d = b + n_around;
    s.triangles.push_back({a, b, d});
    s.triangles.push_back({a, d, c});
    s.triangles.push_back({bottom, b, a});
    s.triangles.push_back({top, c, d});
  }
  return s;
}

}  // namespace oversea::test
