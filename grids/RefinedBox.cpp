#include "grids/RefinedBox.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "core/Error.hpp"
#include "mesh/MeshBuilder.hpp"

namespace oversea {
namespace {

using Cell = std::array<std::int64_t, 3>;

constexpr std::array<const char*, 6> k_side_patch = {"x_min", "x_max", "y_min",
                                                     "y_max", "z_min", "z_max"};

// The index ranges [lo, hi) of every level, in that level's cell units.
struct Levels {
  std::vector<Cell> lo, hi;
  int finest() const { return static_cast<int>(lo.size()) - 1; }
  bool exists(int l, const Cell& c) const {
    for (int d = 0; d < 3; ++d) {
      if (c[d] < lo[l][d] || c[d] >= hi[l][d])
        return false;
    }
    return true;
  }
  bool refined(int l, const Cell& c) const {
    if (l >= finest())
      return false;
    for (int d = 0; d < 3; ++d) {
      if (2 * c[d] < lo[l + 1][d] || 2 * c[d] + 2 > hi[l + 1][d])
        return false;
    }
    return true;
  }
};

Levels snap_boxes(const RefinedBoxOptions& o, const std::string& where) {
  Levels levels;
  const Cell n = {o.nx, o.ny, o.nz};
  levels.lo.push_back({0, 0, 0});
  levels.hi.push_back(n);
  const Vec3 size = o.max - o.min;
  for (std::size_t b = 0; b < o.boxes.size(); ++b) {
    const int parent = static_cast<int>(b);
    Cell lo{}, hi{};
    for (int d = 0; d < 3; ++d) {
      const Real h = size[d] / static_cast<Real>(n[d] << parent);  // the parent's spacing
      const auto p_lo =
          static_cast<std::int64_t>(std::floor((o.boxes[b].min[d] - o.min[d]) / h + 1e-9));
      const auto p_hi =
          static_cast<std::int64_t>(std::ceil((o.boxes[b].max[d] - o.min[d]) / h - 1e-9));
      const std::int64_t parent_lo = levels.lo[parent][d], parent_hi = levels.hi[parent][d];
      const std::int64_t domain_hi = n[d] << parent;
      const bool lo_ok = p_lo >= parent_lo + 1 || (p_lo == 0 && parent_lo == 0);
      const bool hi_ok = p_hi <= parent_hi - 1 || (p_hi == domain_hi && parent_hi == domain_hi);
      if (!(p_hi > p_lo) || !lo_ok || !hi_ok) {
        std::ostringstream m;
        m << where << "refinement box " << b + 1 << " ("
          << "xyz"[d] << " from " << o.boxes[b].min[d] << " to " << o.boxes[b].max[d]
          << " m) must lie inside "
          << (parent == 0 ? std::string("the box") : "refinement box " + std::to_string(parent))
          << " ("
          << "xyz"[d] << " from " << o.min[d] + parent_lo * h << " to " << o.min[d] + parent_hi * h
          << " m) and keep one of its cells (" << h
          << " m) clear of its sides, except at the domain's boundary";
        throw InputError(m.str());
      }
      lo[d] = 2 * p_lo;
      hi[d] = 2 * p_hi;
    }
    levels.lo.push_back(lo);
    levels.hi.push_back(hi);
  }
  return levels;
}

}  // namespace

GeneratedGrid make_refined_box(const RefinedBoxOptions& o, const std::string& grid_name) {
  const std::string where = "grid '" + grid_name + "': ";
  for (int d = 0; d < 3; ++d) {
    if (!(o.max[d] > o.min[d]))
      throw InputError(where + "max must exceed min in every direction");
  }
  if (o.nx < 1 || o.ny < 1 || o.nz < 1)
    throw InputError(where + "cells must be at least 1 in every direction");
  const Levels levels = snap_boxes(o, where);
  const int finest = levels.finest();
  const std::int64_t scale = std::int64_t{1} << finest;  // finest lattice steps per level-0 cell
  const Cell n = {o.nx, o.ny, o.nz};
  const Vec3 step((o.max.x() - o.min.x()) / static_cast<Real>(o.nx * scale),
                  (o.max.y() - o.min.y()) / static_cast<Real>(o.ny * scale),
                  (o.max.z() - o.min.z()) / static_cast<Real>(o.nz * scale));

  MeshBuilder builder;
  for (const char* patch : k_side_patch)
    builder.declare_patch(patch);
  auto key_of = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (static_cast<std::uint64_t>(i) << 42) | (static_cast<std::uint64_t>(j) << 21) |
           static_cast<std::uint64_t>(k);
  };
  // Every corner of every cell: the hanging nodes where a finer level meets a
  // coarser one are among them, and a coarser cell's faces must pass through
  // those on their edges so that its faces close up point to point (VTK and
  // ParaView want watertight polyhedra).
  std::unordered_set<std::uint64_t> corners;
  for (int l = 0; l <= finest; ++l) {
    const std::int64_t size = scale >> l;
    for (std::int64_t k = levels.lo[l][2]; k < levels.hi[l][2]; ++k) {
      for (std::int64_t j = levels.lo[l][1]; j < levels.hi[l][1]; ++j) {
        for (std::int64_t i = levels.lo[l][0]; i < levels.hi[l][0]; ++i) {
          if (levels.refined(l, {i, j, k}))
            continue;
          for (int q = 0; q < 8; ++q)
            corners.insert(
                key_of((i + (q & 1)) * size, (j + ((q >> 1) & 1)) * size, (k + (q >> 2)) * size));
        }
      }
    }
  }
  std::unordered_map<std::uint64_t, Index> point_index;
  auto lattice_point = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    const std::uint64_t key = key_of(i, j, k);
    const auto found = point_index.find(key);
    if (found != point_index.end())
      return found->second;
    const Vec3 x = o.max.cwiseMin(o.min + Vec3(static_cast<Real>(i) * step.x(),
                                               static_cast<Real>(j) * step.y(),
                                               static_cast<Real>(k) * step.z()));
    const Index p = builder.add_point(x);
    point_index.emplace(key, p);
    return p;
  };
  // The square of side `size` (lattice units) at `corner` normal to axis d,
  // through the hanging nodes at its edges' midpoints.
  auto square = [&](Cell corner, int d, std::int64_t size) {
    const int a = (d + 1) % 3, b = (d + 2) % 3;
    std::array<Cell, 4> c{};
    const std::array<std::pair<int, int>, 4> steps = {std::pair{0, 0}, std::pair{1, 0},
                                                      std::pair{1, 1}, std::pair{0, 1}};
    for (int q = 0; q < 4; ++q) {
      c[q] = corner;
      c[q][a] += steps[q].first * size;
      c[q][b] += steps[q].second * size;
    }
    std::vector<Index> loop;
    for (int q = 0; q < 4; ++q) {
      loop.push_back(lattice_point(c[q][0], c[q][1], c[q][2]));
      if (size % 2 == 0) {
        const Cell& e = c[(q + 1) % 4];
        const Cell mid = {(c[q][0] + e[0]) / 2, (c[q][1] + e[1]) / 2, (c[q][2] + e[2]) / 2};
        if (corners.count(key_of(mid[0], mid[1], mid[2])))
          loop.push_back(lattice_point(mid[0], mid[1], mid[2]));
      }
    }
    return loop;
  };

  std::vector<Index> leaves(static_cast<std::size_t>(finest + 1), 0);
  for (int l = 0; l <= finest; ++l) {
    const std::int64_t size = scale >> l;  // this level's cell, in lattice units
    for (std::int64_t k = levels.lo[l][2]; k < levels.hi[l][2]; ++k) {
      for (std::int64_t j = levels.lo[l][1]; j < levels.hi[l][1]; ++j) {
        for (std::int64_t i = levels.lo[l][0]; i < levels.hi[l][0]; ++i) {
          const Cell c = {i, j, k};
          if (levels.refined(l, c))
            continue;
          ++leaves[l];
          const Cell corner = {i * size, j * size, k * size};
          std::vector<std::vector<Index>> faces;
          bool split = false;
          for (int d = 0; d < 3; ++d) {
            for (int side = 0; side < 2; ++side) {
              Cell neighbour = c;
              neighbour[d] += side == 0 ? -1 : 1;
              Cell face_corner = corner;
              face_corner[d] += side * size;
              const bool outside = neighbour[d] < 0 || neighbour[d] >= (n[d] << l);
              if (!outside && levels.exists(l, neighbour) && levels.refined(l, neighbour)) {
                split = true;  // four faces of the finer cells
                const int a = (d + 1) % 3, b = (d + 2) % 3;
                for (int da = 0; da < 2; ++da) {
                  for (int db = 0; db < 2; ++db) {
                    Cell q = face_corner;
                    q[a] += da * size / 2;
                    q[b] += db * size / 2;
                    faces.push_back(square(q, d, size / 2));
                  }
                }
              } else {
                faces.push_back(square(face_corner, d, size));
                split = split || faces.back().size() > 4;
                if (outside)
                  builder.add_boundary_face(faces.back(), k_side_patch[2 * d + side]);
              }
            }
          }
          if (!split) {
            std::array<Index, 8> v{};
            for (int q = 0; q < 8; ++q) {
              const std::int64_t dx = (q == 1 || q == 2 || q == 5 || q == 6) ? size : 0;
              const std::int64_t dy = (q == 2 || q == 3 || q == 6 || q == 7) ? size : 0;
              const std::int64_t dz = q >= 4 ? size : 0;
              v[q] = lattice_point(corner[0] + dx, corner[1] + dy, corner[2] + dz);
            }
            builder.add_cell(CellShape::hexahedron, v);
          } else {
            builder.add_polyhedron(faces);
          }
        }
      }
    }
  }
  GeneratedGrid grid;
  grid.topology = builder.build(grid_name);
  std::ostringstream note;
  note << "refined box: " << finest + 1 << " level(s)";
  for (int l = 0; l <= finest; ++l) {
    const Real factor = 1.0 / static_cast<Real>(std::int64_t{1} << l);
    note << (l == 0 ? ": " : "; ") << "level " << l << " " << leaves[l] << " cells of "
         << (o.max.x() - o.min.x()) / o.nx * factor << " x "
         << (o.max.y() - o.min.y()) / o.ny * factor << " x "
         << (o.max.z() - o.min.z()) / o.nz * factor << " m";
    if (l > 0) {
      const Real hx = step.x() * static_cast<Real>(scale >> l);
      const Real hy = step.y() * static_cast<Real>(scale >> l);
      const Real hz = step.z() * static_cast<Real>(scale >> l);
      note << " in [" << o.min.x() + levels.lo[l][0] * hx << ", "
           << o.min.x() + levels.hi[l][0] * hx << "] x [" << o.min.y() + levels.lo[l][1] * hy
           << ", " << o.min.y() + levels.hi[l][1] * hy << "] x ["
           << o.min.z() + levels.lo[l][2] * hz << ", " << o.min.z() + levels.hi[l][2] * hz << "]";
    }
  }
  grid.notes.push_back(note.str());
  return grid;
}

}  // namespace oversea
