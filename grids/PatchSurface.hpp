#pragma once
// The closed surface of a body taken from a grid's wall patch, for grids
// that come without one (imported grids): hole cutting needs the body's
// surface, and a body-fitted grid's wall patch is that surface.

#include <optional>
#include <string>

#include "mesh/Mesh.hpp"
#include "mesh/SurfaceMesh.hpp"

namespace oversea {

/// The faces of patch `patch` triangulated (fans from each face's first
/// vertex) and oriented into the grid's domain, i.e. out of the body the
/// patch wraps; only the patch's points are kept. nullopt when the grid has
/// no such patch. Whether it is closed is for the caller to check
/// (SurfaceMesh::is_closed_and_oriented).
std::optional<SurfaceMesh> patch_surface(const MeshTopology& topology, const std::string& patch,
                                         const std::string& surface_name);

}  // namespace oversea
