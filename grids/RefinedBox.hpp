#pragma once
// A Cartesian background with nested refinement boxes, as one grid: level 0
// is a box of uniform hexahedra; each refinement box halves the cells of the
// level it lies in, so neighbouring cells differ in size by 2:1 at most. A
// cell next to a finer level has its face there split in four to match the
// finer cells' faces (the cell becomes a polyhedron), so the levels are
// joined face to face, conservatively, with no interpolation between them. Each box is snapped
// outward to the cells of its parent and must keep one parent cell clear of the parent's edge,
// except where both reach the domain's boundary (a symmetry plane through the bodies, say).

#include <string>
#include <vector>

#include "core/Types.hpp"
#include "grids/GeneratedGrid.hpp"

namespace oversea {

/// One refinement box: the region to refine [m], in the box's own frame,
/// and its level (cells 2^level times finer than level 0). Level 0 for
/// every box makes them a chain, each one level finer than the one before.
struct RefinementBox {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  int level = 0;
};

/// Options of make_refined_box.
struct RefinedBoxOptions {
  Vec3 min = Vec3::Zero(), max = Vec3::Ones();
  /// Level-0 cells per direction (uniform spacing in each).
  Index nx = 10, ny = 10, nz = 10;
  /// The boxes: each must lie inside a box one level coarser (or the box
  /// itself, for level 1); boxes of one level may overlap. Without levels,
  /// box l is level l + 1, inside box l − 1.
  std::vector<RefinementBox> boxes;
};

/// Builds the grid, patches x_min … z_max as a cartesian-box's. Throws
/// InputError naming the box (from 1), its level and its snapped extent, for
/// a box outside every coarser box or too close to their sides, or a level
/// with no box.
GeneratedGrid make_refined_box(const RefinedBoxOptions& options, const std::string& grid_name);

}  // namespace oversea
