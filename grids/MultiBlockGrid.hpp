#pragma once
// A multi-block structured grid (as read from a Plot3D file) turned into one
// unstructured grid of hexahedra. Blocks that meet must share their interface
// points (point-matched): coincident points are welded, so the blocks' cells
// share faces there. Block faces, or parts of them, that meet no other block
// are the boundary, and a caller's mapping names their patches — structured
// files carry no boundary information.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/Types.hpp"
#include "grids/GeneratedGrid.hpp"
#include "grids/StructuredBlock.hpp"

namespace oversea {

/// The six faces of a structured block, in this order.
enum class BlockFace { imin, imax, jmin, jmax, kmin, kmax };

/// "imin", "imax", "jmin", "jmax", "kmin" or "kmax".
std::string_view to_string(BlockFace face);

/// The names of the six faces, in BlockFace order (for case-file choices).
std::vector<std::string> block_face_names();

/// The boundary on one face of one block goes to `patch`.
struct BlockFacePatch {
  Index block = 0;  ///< 0-based (case files and messages count blocks from 1)
  BlockFace face = BlockFace::imin;
  std::string patch;
};

/// Options of make_multi_block_grid.
struct MultiBlockOptions {
  /// Names of the boundary parts of given block faces; a block face may be
  /// named once.
  std::vector<BlockFacePatch> patches;
  /// Patch of every boundary face not named by `patches`.
  std::string default_patch = "boundary";
  /// Points closer than this fraction of the grid's bounding-box diagonal
  /// are one point [-].
  Real weld_tolerance = 1e-9;
  /// Name of the grid's source for messages (the file), e.g. "hull.xyz".
  std::string source;
};

/// Builds the grid: one hexahedron per block cell, in block order, i fastest
/// (VTK vertex order, positive volumes: a left-handed block's cells are
/// mirrored); patches in the order of `options.patches`, then the default
/// patch if any face falls to it; no body surface. Notes give the block
/// count, welded points, interface faces and any mirrored block.
/// Throws InputError (naming `options.source`, the block from 1, and the cell
/// (i, j, k) from 1) for a block with fewer than 2 points in a direction, a
/// collapsed or inverted cell, a mapping to a missing block or to a face with
/// no boundary, a block face named twice, or faces shared by more than two cells.
GeneratedGrid make_multi_block_grid(std::span<const StructuredBlock> blocks,
                                    const MultiBlockOptions& options, const std::string& grid_name);

}  // namespace oversea
