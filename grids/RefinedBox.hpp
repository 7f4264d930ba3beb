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

/// One refinement box: the region to refine [m], in the box's own frame.
struct RefinementBox {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
};

/// Options of make_refined_box.
struct RefinedBoxOptions {
  Vec3 min = Vec3::Zero(), max = Vec3::Ones();
  /// Level-0 cells per direction (uniform spacing in each).
  Index nx = 10, ny = 10, nz = 10;
  /// Nested boxes, coarsest first: box l is refined to level l + 1 and must
  /// lie inside box l − 1.
  std::vector<RefinementBox> boxes;
};

/// Builds the grid, patches x_min … z_max as a cartesian-box's. Throws
/// InputError naming the box (from 1) and the side, for a box outside its
/// parent or too close to the parent's edge.
GeneratedGrid make_refined_box(const RefinedBoxOptions& options, const std::string& grid_name);

}  // namespace oversea
