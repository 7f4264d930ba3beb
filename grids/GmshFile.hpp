#pragma once
// Gmsh MSH 4.1 ASCII mesh files (format 4.1, file-type 0), read into a grid
// and written from one.
//
// Read: $MeshFormat (first), $PhysicalNames, $Entities, $Nodes, $Elements.
// Volume elements become cells: first-order tetrahedra (Gmsh type 4),
// hexahedra (5), prisms (6) and pyramids (7); higher-order elements are an
// error. Gmsh orders a prism's first triangle counter-clockwise seen from
// the second, VTK the other way, so prisms are reordered; any other cell
// stored inverted is recognised by its volume and reordered too (noted).
// Triangles (2) and quadrangles (3) on surfaces give boundary faces: the
// patch is the surface's physical group (the first, if it is in several) —
// its name from $PhysicalNames, or "physical_<tag>" when unnamed; boundary
// faces of the volume in no physical surface go to the default patch.
// Surface elements inside the volume (interior physical surfaces) are
// ignored with a note; points and lines are skipped. Sections that do not
// change the mesh ($NodeData, $Periodic, ...) are skipped with a note;
// partitioned meshes are an error.

#include <filesystem>
#include <string>

#include "grids/GeneratedGrid.hpp"
#include "mesh/Mesh.hpp"

namespace oversea {

/// Reads `file` into a grid named `grid_name` (cells in file order, patches in
/// order of first appearance, then `default_patch` if any face falls to it;
/// points not used by any cell dropped; no body surface). Throws InputError
/// naming the file, the line and what was expected for any malformed content,
/// e.g. "hull.msh:57: $Nodes: node tag 12 listed twice".
GeneratedGrid read_gmsh(const std::filesystem::path& file, const std::string& default_patch,
                        const std::string& grid_name);

/// Like read_gmsh, from the file's text; `file` names it in messages.
GeneratedGrid parse_gmsh(const std::string& text, const std::string& file,
                         const std::string& default_patch, const std::string& grid_name);

/// Writes `topology` as MSH 4.1 ASCII, atomically: the cells in one volume
/// (physical group "volume"), each patch as one surface with a physical group
/// of its name, nodes with tags 1..n in point order. Throws InputError for
/// polyhedral cells, faces of more than 4 vertices or a patch name with a
/// double quote (which MSH cannot store), or if the file cannot be written.
void write_gmsh(const std::filesystem::path& file, const MeshTopology& topology);

}  // namespace oversea
