#include "grids/CartesianBox.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/Error.hpp"
#include "grids/WallClustering.hpp"
#include "mesh/MeshBuilder.hpp"

namespace oversea {
namespace {

// Node coordinates of one direction, exactly `lo` and `hi` at the ends.
std::vector<Real> axis_nodes(const std::string& where, const std::string& axis, Real lo, Real hi,
                             Index n, const AxisStretching& spacing,
                             std::vector<std::string>& notes) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo)) {
    std::ostringstream m;
    m << where << axis << "_max (" << hi << ") must exceed " << axis << "_min (" << lo << ")";
    throw InputError(m.str());
  }
  if (n < 1) {
    std::ostringstream m;
    m << where << "n" << axis << " (" << n << ") must be at least 1";
    throw InputError(m.str());
  }
  const std::string context = where + axis + "_spacing: ";
  const Real length = hi - lo;
  WallClustering layers;
  std::string kind;
  switch (spacing.kind) {
    case AxisSpacing::uniform:
      layers = uniform_clustering(length, n, context);
      kind = "uniform";
      break;
    case AxisSpacing::geometric:
      layers = clustering_by_ratio(length, n, spacing.growth_ratio, context);
      kind = "geometric";
      break;
    case AxisSpacing::both_ends:
      layers = both_ends_clustering(length, n, spacing.first_cell_height, context);
      kind = "clustered to both ends";
      break;
  }
  if (layers.thicknesses.empty())
    throw std::logic_error(context + "unknown AxisSpacing");
  std::ostringstream note;
  note << axis << ": [" << lo << ", " << hi << "] m, " << kind << ": " << layers.describe();
  notes.push_back(note.str());
  std::vector<Real> nodes = layers.coordinates();
  for (Real& x : nodes)
    x += lo;
  nodes.back() = hi;
  return nodes;
}

}  // namespace

GeneratedGrid make_cartesian_box(const CartesianBoxOptions& options, const std::string& grid_name) {
  const std::string where = "grid '" + grid_name + "': ";
  GeneratedGrid grid;
  const auto xs = axis_nodes(where, "x", options.x_min, options.x_max, options.nx,
                             options.x_spacing, grid.notes);
  const auto ys = axis_nodes(where, "y", options.y_min, options.y_max, options.ny,
                             options.y_spacing, grid.notes);
  std::vector<Real> zs;
  if (options.two_d) {
    if (!(std::isfinite(options.z_min) && std::isfinite(options.z_max) &&
          options.z_max > options.z_min)) {
      std::ostringstream m;
      m << where << "z_max (" << options.z_max << ") must exceed z_min (" << options.z_min << ")";
      throw InputError(m.str());
    }
    zs = {options.z_min, options.z_max};
    std::ostringstream note;
    note << "two_d: one cell in z over [" << options.z_min << ", " << options.z_max << "] m";
    if (options.nz != 1)
      note << " (nz = " << options.nz << " ignored)";
    grid.notes.push_back(note.str());
  } else {
    zs = axis_nodes(where, "z", options.z_min, options.z_max, options.nz, options.z_spacing,
                    grid.notes);
  }

  const Index nx = static_cast<Index>(xs.size()) - 1;
  const Index ny = static_cast<Index>(ys.size()) - 1;
  const Index nz = static_cast<Index>(zs.size()) - 1;
  auto node = [&](Index i, Index j, Index k) { return i + (nx + 1) * (j + (ny + 1) * k); };

  const Real a = options.distortion;
  if (!(std::abs(a) < 1.0 / (2 * std::numbers::pi))) {
    std::ostringstream m;
    m << where << "distortion " << a << " must be below 1/(2 pi) = 0.159 in magnitude "
      << "(larger folds cells)";
    throw InputError(m.str());
  }
  const Real lx = options.x_max - options.x_min, ly = options.y_max - options.y_min,
             lz = options.z_max - options.z_min;
  auto place = [&](Real x, Real y, Real z) {
    if (a == 0.0)
      return Vec3(x, y, z);
    const Real pi = std::numbers::pi;
    const Real sx = (x - options.x_min) / lx, sy = (y - options.y_min) / ly,
               sz = (z - options.z_min) / lz;
    const Real dx = a * lx * std::sin(pi * sx) * std::sin(2 * pi * sy);
    const Real dy = a * ly * std::sin(pi * sy) * std::sin(2 * pi * sx);
    const Real dz = options.two_d ? 0.0 : a * lz * std::sin(pi * sz) * std::sin(2 * pi * sx);
    return Vec3(x + dx, y + dy, z + dz);
  };
  if (a != 0.0) {
    std::ostringstream note;
    note << "distortion " << a << ": interior points displaced by up to " << std::abs(a)
         << " of the box size (sinusoidal)";
    grid.notes.push_back(note.str());
  }

  MeshBuilder builder;
  for (Index k = 0; k <= nz; ++k) {
    for (Index j = 0; j <= ny; ++j) {
      for (Index i = 0; i <= nx; ++i)
        builder.add_point(place(xs[i], ys[j], zs[k]));
    }
  }
  // VTK hexahedron: bottom quad counter-clockwise seen from +z, then the top.
  for (Index k = 0; k < nz; ++k) {
    for (Index j = 0; j < ny; ++j) {
      for (Index i = 0; i < nx; ++i) {
        const std::array<Index, 8> v = {node(i, j, k),
                                        node(i + 1, j, k),
                                        node(i + 1, j + 1, k),
                                        node(i, j + 1, k),
                                        node(i, j, k + 1),
                                        node(i + 1, j, k + 1),
                                        node(i + 1, j + 1, k + 1),
                                        node(i, j + 1, k + 1)};
        builder.add_cell(CellShape::hexahedron, v);
      }
    }
  }

  const std::string z_lo = options.two_d ? "back" : "z_min";
  const std::string z_hi = options.two_d ? "front" : "z_max";
  for (const std::string& p : {std::string("x_min"), std::string("x_max"), std::string("y_min"),
                               std::string("y_max"), z_lo, z_hi}) {
    builder.declare_patch(p);
  }
  for (Index k = 0; k < nz; ++k) {
    for (Index j = 0; j < ny; ++j) {
      for (Index side = 0; side < 2; ++side) {
        const Index i = side == 0 ? 0 : nx;
        const std::array<Index, 4> f = {node(i, j, k), node(i, j + 1, k), node(i, j + 1, k + 1),
                                        node(i, j, k + 1)};
        builder.add_boundary_face(f, side == 0 ? "x_min" : "x_max");
      }
    }
  }
  for (Index k = 0; k < nz; ++k) {
    for (Index i = 0; i < nx; ++i) {
      for (Index side = 0; side < 2; ++side) {
        const Index j = side == 0 ? 0 : ny;
        const std::array<Index, 4> f = {node(i, j, k), node(i + 1, j, k), node(i + 1, j, k + 1),
                                        node(i, j, k + 1)};
        builder.add_boundary_face(f, side == 0 ? "y_min" : "y_max");
      }
    }
  }
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i) {
      for (Index side = 0; side < 2; ++side) {
        const Index k = side == 0 ? 0 : nz;
        const std::array<Index, 4> f = {node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                                        node(i, j + 1, k)};
        builder.add_boundary_face(f, side == 0 ? z_lo : z_hi);
      }
    }
  }
  grid.topology = builder.build(grid_name);
  return grid;
}

}  // namespace oversea
