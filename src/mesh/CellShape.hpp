#pragma once
// Cell shapes known to the mesh, with their local faces in VTK vertex order.

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// Shape of a cell. The four standard shapes carry their vertices in VTK order
/// (VTK_TETRA, VTK_PYRAMID, VTK_WEDGE, VTK_HEXAHEDRON); a polyhedron carries an
/// explicit list of faces instead.
enum class CellShape : std::uint8_t { tetrahedron, pyramid, prism, hexahedron, polyhedron };

/// Lower-case name of a shape, for messages.
std::string_view to_string(CellShape shape);

/// Number of vertices of a standard shape (not defined for polyhedra).
int vertex_count(CellShape shape);

/// Local faces of a standard shape, each as indices into the cell's VTK vertex
/// list, ordered so that the right-hand normal points out of the cell.
std::span<const std::vector<int>> local_faces(CellShape shape);

}  // namespace oversea
