#include "grids/MultiBlockGrid.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "core/Error.hpp"
#include "grids/CellOrientation.hpp"
#include "grids/FaceKey.hpp"
#include "grids/PointWelding.hpp"
#include "mesh/MeshBuilder.hpp"

namespace oversea {
namespace {

constexpr std::array<std::string_view, 6> k_face_names = {"imin", "imax", "jmin",
                                                          "jmax", "kmin", "kmax"};

std::string cell_text(Index i, Index j, Index k) {
  return "cell (i, j, k) = (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ", " +
         std::to_string(k + 1) + ")";
}

// Corner points of cell (i, j, k) in VTK hexahedron order, which has a
// positive volume when (i, j, k) is right-handed.
std::array<Index, 8> hex_corners(const StructuredBlock& b, Index i, Index j, Index k) {
  return {b.index(i, j, k),
          b.index(i + 1, j, k),
          b.index(i + 1, j + 1, k),
          b.index(i, j + 1, k),
          b.index(i, j, k + 1),
          b.index(i + 1, j, k + 1),
          b.index(i + 1, j + 1, k + 1),
          b.index(i, j + 1, k + 1)};
}

// Calls visit(quad, i, j, k) for every quadrilateral of face `face` of block
// `b`, the quad as four point indices of the block (a loop), (i, j, k) the
// lowest point of the quad.
template <class Visit>
void for_each_face_quad(const StructuredBlock& b, BlockFace face, Visit&& visit) {
  const int axis = static_cast<int>(face) / 2;
  const bool at_max = static_cast<int>(face) % 2 == 1;
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  std::array<Index, 3> p{};
  p[axis] = at_max ? b.dims[axis] - 1 : 0;
  for (Index s = 0; s + 1 < b.dims[w]; ++s) {
    for (Index r = 0; r + 1 < b.dims[u]; ++r) {
      std::array<Index, 4> quad;
      const std::array<std::array<Index, 2>, 4> corners = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
      for (int c = 0; c < 4; ++c) {
        std::array<Index, 3> q = p;
        q[u] = r + corners[c][0];
        q[w] = s + corners[c][1];
        quad[c] = b.index(q[0], q[1], q[2]);
      }
      std::array<Index, 3> low = p;
      low[u] = r;
      low[w] = s;
      visit(quad, low[0], low[1], low[2]);
    }
  }
}

bool on_block_face(const StructuredBlock& b, Index i, Index j, Index k) {
  return i == 0 || j == 0 || k == 0 || i == b.dims[0] - 1 || j == b.dims[1] - 1 ||
         k == b.dims[2] - 1;
}

}  // namespace

std::string_view to_string(BlockFace face) {
  return k_face_names[static_cast<std::size_t>(face)];
}

std::vector<std::string> block_face_names() {
  return {k_face_names.begin(), k_face_names.end()};
}

GeneratedGrid make_multi_block_grid(std::span<const StructuredBlock> blocks,
                                    const MultiBlockOptions& options,
                                    const std::string& grid_name) {
  const std::string source = options.source.empty() ? "grid '" + grid_name + "'" : options.source;
  auto block_text = [](std::size_t b) { return "block " + std::to_string(b + 1); };
  if (blocks.empty())
    throw InputError(source + ": no blocks");

  // Global numbering of the blocks' points, block after block.
  std::vector<Index> first_point(blocks.size() + 1, 0);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const StructuredBlock& block = blocks[b];
    for (int d = 0; d < 3; ++d) {
      if (block.dims[d] < 2) {
        throw InputError(source + ": " + block_text(b) + " has " + std::to_string(block.dims[0]) +
                         " x " + std::to_string(block.dims[1]) + " x " +
                         std::to_string(block.dims[2]) +
                         " points; expected at least 2 in each direction (a 3-D block)");
      }
    }
    if (static_cast<Index>(block.points.size()) != block.n_points())
      throw std::logic_error("make_multi_block_grid: a block's point count differs from its dims");
    first_point[b + 1] = first_point[b] + block.n_points();
  }

  // Which patch each block face's boundary goes to.
  std::map<std::pair<std::size_t, BlockFace>, std::string> named;
  std::vector<std::string> patch_order;
  for (const BlockFacePatch& p : options.patches) {
    if (p.block < 0 || static_cast<std::size_t>(p.block) >= blocks.size()) {
      throw InputError(source + ": patch '" + p.patch + "' is on block " +
                       std::to_string(p.block + 1) + ", but the grid has " +
                       std::to_string(blocks.size()) + " block(s)");
    }
    if (!named.emplace(std::pair{static_cast<std::size_t>(p.block), p.face}, p.patch).second) {
      throw InputError(source + ": " + block_text(p.block) + " " + std::string(to_string(p.face)) +
                       " is given a patch twice");
    }
    if (std::find(patch_order.begin(), patch_order.end(), p.patch) == patch_order.end())
      patch_order.push_back(p.patch);
  }

  // Weld the points on block faces (interior points cannot meet another
  // block), at a tolerance relative to the grid's size.
  Vec3 lo = blocks[0].points[0], hi = lo;
  for (const StructuredBlock& block : blocks) {
    for (const Vec3& p : block.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const Real diagonal = (hi - lo).norm();
  if (!(diagonal > 0))
    throw InputError(source + ": all points coincide");
  std::vector<Vec3> face_points;
  std::vector<Index> face_point_ids;  // global ids of face_points
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const StructuredBlock& block = blocks[b];
    for (Index k = 0; k < block.dims[2]; ++k) {
      for (Index j = 0; j < block.dims[1]; ++j) {
        for (Index i = 0; i < block.dims[0]; ++i) {
          if (on_block_face(block, i, j, k)) {
            face_points.push_back(block.points[block.index(i, j, k)]);
            face_point_ids.push_back(first_point[b] + block.index(i, j, k));
          }
        }
      }
    }
  }
  const WeldedPoints welded = weld_points(face_points, options.weld_tolerance * diagonal);

  // Final point numbers in order of first appearance.
  MeshBuilder builder;
  std::vector<Index> point_of(first_point.back(), -1);
  std::vector<Index> point_of_welded(welded.points.size(), -1);
  {
    std::vector<Index> welded_of(first_point.back(), -1);
    for (std::size_t f = 0; f < face_point_ids.size(); ++f)
      welded_of[face_point_ids[f]] = welded.index_of[f];
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      for (Index p = 0; p < blocks[b].n_points(); ++p) {
        const Index g = first_point[b] + p;
        const Index w = welded_of[g];
        if (w >= 0) {
          if (point_of_welded[w] < 0)
            point_of_welded[w] = builder.add_point(welded.points[w]);
          point_of[g] = point_of_welded[w];
        } else {
          point_of[g] = builder.add_point(blocks[b].points[p]);
        }
      }
    }
  }

  // Cells, mirrored in a left-handed block, which the sign of the block's
  // total volume tells.
  GeneratedGrid grid;
  std::vector<std::string> mirrored;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const StructuredBlock& block = blocks[b];
    const Index g0 = first_point[b];
    std::vector<Real> volume;
    volume.reserve(static_cast<std::size_t>(block.dims[0] - 1) * (block.dims[1] - 1) *
                   (block.dims[2] - 1));
    Real total = 0;
    std::array<Vec3, 8> corners;
    for (Index k = 0; k + 1 < block.dims[2]; ++k) {
      for (Index j = 0; j + 1 < block.dims[1]; ++j) {
        for (Index i = 0; i + 1 < block.dims[0]; ++i) {
          const auto c = hex_corners(block, i, j, k);
          for (int v = 0; v < 8; ++v)
            corners[v] = block.points[c[v]];
          volume.push_back(signed_cell_volume(CellShape::hexahedron, corners));
          total += volume.back();
        }
      }
    }
    const bool mirror = total < 0;
    if (mirror)
      mirrored.push_back(block_text(b));
    std::size_t n = 0;
    for (Index k = 0; k + 1 < block.dims[2]; ++k) {
      for (Index j = 0; j + 1 < block.dims[1]; ++j) {
        for (Index i = 0; i + 1 < block.dims[0]; ++i) {
          std::array<Index, 8> cell = hex_corners(block, i, j, k);
          for (Index& v : cell)
            v = point_of[g0 + v];
          if (has_repeated_vertex(cell)) {
            throw InputError(source + ": " + block_text(b) + " " + cell_text(i, j, k) +
                             " is collapsed (two of its corners coincide, e.g. on a singular "
                             "axis); expected hexahedra with 8 distinct corners");
          }
          const Real v = mirror ? -volume[n] : volume[n];
          ++n;
          if (!(v > 0)) {
            std::ostringstream what;
            what << source << ": " << block_text(b) << " " << cell_text(i, j, k) << " has volume "
                 << v << " m^3 in a " << (mirror ? "left" : "right")
                 << "-handed block; expected every cell of a block to have the same handedness "
                    "(a folded or tangled block)";
            throw InputError(what.str());
          }
          if (mirror)
            mirror_cell(CellShape::hexahedron, cell);
          builder.add_cell(CellShape::hexahedron, cell);
        }
      }
    }
  }

  // Boundary: the block-face quads no other block face shares.
  std::unordered_map<FaceKey, int, FaceKeyHash> uses;
  auto final_quad = [&](std::size_t b, const std::array<Index, 4>& quad) {
    std::array<Index, 4> q;
    for (int c = 0; c < 4; ++c)
      q[c] = point_of[first_point[b] + quad[c]];
    return q;
  };
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (int f = 0; f < 6; ++f) {
      for_each_face_quad(blocks[b], static_cast<BlockFace>(f),
                         [&](const std::array<Index, 4>& quad, Index, Index, Index) {
                           ++uses[face_key(final_quad(b, quad))];
                         });
    }
  }
  for (const std::string& name : patch_order)
    builder.declare_patch(name);
  Index n_interface = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (int f = 0; f < 6; ++f) {
      const BlockFace face = static_cast<BlockFace>(f);
      const auto it = named.find({b, face});
      const std::string& patch = it != named.end() ? it->second : options.default_patch;
      Index n_boundary = 0;
      for_each_face_quad(
          blocks[b], face, [&](const std::array<Index, 4>& quad, Index i, Index j, Index k) {
            const auto q = final_quad(b, quad);
            const int n_uses = uses.at(face_key(q));
            if (n_uses > 2) {
              throw InputError(source + ": " + block_text(b) + " " + std::string(to_string(face)) +
                               " at " + cell_text(i, j, k) + ": the face is shared by " +
                               std::to_string(n_uses) +
                               " block faces (at most 2: overlapping blocks?)");
            }
            if (n_uses == 1) {
              builder.add_boundary_face(q, patch);
              ++n_boundary;
            } else {
              ++n_interface;
            }
          });
      if (it != named.end() && n_boundary == 0) {
        throw InputError(source + ": " + block_text(b) + " " + std::string(to_string(face)) +
                         " (patch '" + patch +
                         "') has no boundary faces: it is shared with another block");
      }
    }
  }

  try {
    grid.topology = builder.build(grid_name);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  std::ostringstream note;
  note << blocks.size() << " block(s), " << first_point.back() << " points welded to "
       << grid.topology.n_points() << " (tolerance " << options.weld_tolerance
       << " of the bounding-box diagonal), " << n_interface / 2 << " faces between blocks";
  grid.notes.push_back(note.str());
  if (!mirrored.empty()) {
    std::string list;
    for (const auto& m : mirrored)
      list += (list.empty() ? "" : ", ") + m;
    grid.notes.push_back("left-handed, cells reordered to positive volume: " + list);
  }
  return grid;
}

}  // namespace oversea
