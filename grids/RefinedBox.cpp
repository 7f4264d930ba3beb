#include "grids/RefinedBox.hpp"

#include <algorithm>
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

// A box of cells [lo, hi) in one level's cell units.
struct Range {
  Cell lo{}, hi{};
  bool contains(const Cell& c) const {
    for (int d = 0; d < 3; ++d) {
      if (c[d] < lo[d] || c[d] >= hi[d])
        return false;
    }
    return true;
  }
};

// The boxes of every level (level 0: the whole box) and their bounds.
struct Levels {
  std::vector<std::vector<Range>> boxes;
  std::vector<Range> bounds;
  int finest() const { return static_cast<int>(boxes.size()) - 1; }
  bool exists(int l, const Cell& c) const {
    return std::any_of(boxes[l].begin(), boxes[l].end(),
                       [&](const Range& r) { return r.contains(c); });
  }
  // Boxes are snapped to their parents' cells, so a cell is refined when its
  // first child is in a finer box.
  bool refined(int l, const Cell& c) const {
    return l < finest() && exists(l + 1, {2 * c[0], 2 * c[1], 2 * c[2]});
  }
};

Levels snap_boxes(const RefinedBoxOptions& o, const std::string& where) {
  const Cell n = {o.nx, o.ny, o.nz};
  // Levels given, or a chain of nested boxes (each one level finer).
  const bool chained = std::all_of(o.boxes.begin(), o.boxes.end(),
                                   [](const RefinementBox& b) { return b.level == 0; });
  int finest = 0;
  for (std::size_t b = 0; b < o.boxes.size(); ++b) {
    const int level = chained ? static_cast<int>(b) + 1 : o.boxes[b].level;
    if (level < 1) {
      throw InputError(where + "refinement box " + std::to_string(b + 1) +
                       ": give every box a level (1 or more) or none");
    }
    finest = std::max(finest, level);
  }
  Levels levels;
  levels.boxes.resize(static_cast<std::size_t>(finest + 1));
  levels.boxes[0].push_back({{0, 0, 0}, n});
  const Vec3 size = o.max - o.min;
  for (int level = 1; level <= finest; ++level) {
    const int parent = level - 1;
    for (std::size_t b = 0; b < o.boxes.size(); ++b) {
      if ((chained ? static_cast<int>(b) + 1 : o.boxes[b].level) != level)
        continue;
      Range snapped;  // in the parent's cells
      Vec3 h;
      for (int d = 0; d < 3; ++d) {
        h[d] = size[d] / static_cast<Real>(n[d] << parent);
        snapped.lo[d] =
            static_cast<std::int64_t>(std::floor((o.boxes[b].min[d] - o.min[d]) / h[d] + 1e-9));
        snapped.hi[d] =
            static_cast<std::int64_t>(std::ceil((o.boxes[b].max[d] - o.min[d]) / h[d] - 1e-9));
      }
      // Inside one parent box with a parent cell to spare on every side,
      // except where both reach the domain's boundary.
      auto fits = [&](const Range& p) {
        for (int d = 0; d < 3; ++d) {
          const std::int64_t domain_hi = n[d] << parent;
          const bool lo_ok = snapped.lo[d] >= p.lo[d] + 1 || (snapped.lo[d] == 0 && p.lo[d] == 0);
          const bool hi_ok =
              snapped.hi[d] <= p.hi[d] - 1 || (snapped.hi[d] == domain_hi && p.hi[d] == domain_hi);
          if (!(snapped.hi[d] > snapped.lo[d]) || !lo_ok || !hi_ok)
            return false;
        }
        return true;
      };
      if (std::none_of(levels.boxes[parent].begin(), levels.boxes[parent].end(), fits)) {
        std::ostringstream m;
        m << where << "refinement box " << b + 1 << " (level " << level << ", x "
          << o.min.x() + snapped.lo[0] * h.x() << " to " << o.min.x() + snapped.hi[0] * h.x()
          << ", y " << o.min.y() + snapped.lo[1] * h.y() << " to "
          << o.min.y() + snapped.hi[1] * h.y() << ", z " << o.min.z() + snapped.lo[2] * h.z()
          << " to " << o.min.z() + snapped.hi[2] * h.z() << " m once snapped) must lie inside "
          << (parent == 0 ? std::string("the box") : "one level-" + std::to_string(parent) + " box")
          << " and keep one of its cells (" << h.x() << " x " << h.y() << " x " << h.z()
          << " m) clear of its sides, except at the domain's boundary";
        throw InputError(m.str());
      }
      levels.boxes[level].push_back({{2 * snapped.lo[0], 2 * snapped.lo[1], 2 * snapped.lo[2]},
                                     {2 * snapped.hi[0], 2 * snapped.hi[1], 2 * snapped.hi[2]}});
    }
    if (levels.boxes[level].empty()) {
      throw InputError(where + "no refinement box at level " + std::to_string(level) +
                       ", between levels " + std::to_string(level - 1) + " and " +
                       std::to_string(level + 1));
    }
  }
  for (const auto& boxes : levels.boxes) {
    Range bound = boxes.front();
    for (const Range& r : boxes) {
      for (int d = 0; d < 3; ++d) {
        bound.lo[d] = std::min(bound.lo[d], r.lo[d]);
        bound.hi[d] = std::max(bound.hi[d], r.hi[d]);
      }
    }
    levels.bounds.push_back(bound);
  }
  return levels;
}

// Calls f(level, cell) for every leaf: every cell of every level that no
// finer box refines, level by level, k outermost.
template <class F>
void for_each_leaf(const Levels& levels, F&& f) {
  for (int l = 0; l <= levels.finest(); ++l) {
    const Range& bound = levels.bounds[l];
    for (std::int64_t k = bound.lo[2]; k < bound.hi[2]; ++k) {
      for (std::int64_t j = bound.lo[1]; j < bound.hi[1]; ++j) {
        for (std::int64_t i = bound.lo[0]; i < bound.hi[0]; ++i) {
          const Cell c = {i, j, k};
          if (levels.exists(l, c) && !levels.refined(l, c))
            f(l, c);
        }
      }
    }
  }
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
  for_each_leaf(levels, [&](int l, const Cell& c) {
    const std::int64_t size = scale >> l;
    for (int q = 0; q < 8; ++q)
      corners.insert(key_of((c[0] + (q & 1)) * size, (c[1] + ((q >> 1) & 1)) * size,
                            (c[2] + (q >> 2)) * size));
  });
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
  for_each_leaf(levels, [&](int l, const Cell& c) {
    const std::int64_t size = scale >> l;  // this level's cell, in lattice units
    ++leaves[l];
    const Cell corner = {c[0] * size, c[1] * size, c[2] * size};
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
  });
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
    if (l == 0)
      continue;
    const Vec3 h = step * static_cast<Real>(scale >> l);
    for (const Range& r : levels.boxes[l]) {
      note << " in [" << o.min.x() + r.lo[0] * h.x() << ", " << o.min.x() + r.hi[0] * h.x()
           << "] x [" << o.min.y() + r.lo[1] * h.y() << ", " << o.min.y() + r.hi[1] * h.y()
           << "] x [" << o.min.z() + r.lo[2] * h.z() << ", " << o.min.z() + r.hi[2] * h.z() << "]";
    }
  }
  grid.notes.push_back(note.str());
  return grid;
}

}  // namespace oversea
