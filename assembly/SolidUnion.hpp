#pragma once
// Volume moments of the union of several closed body surfaces — a hull with
// its sail and fins, whose roots lie inside the hull — without counting the
// overlaps twice. Overlapping surfaces are united by CGAL's corefinement
// (Polygon Mesh Processing), which cuts both along their exact intersection
// curve (exact predicates; the new vertices are rounded to doubles), so the
// moments are those of the union polyhedron to round-off. Surfaces whose
// bounding boxes meet no other's are added as they are.

#include <vector>

#include "mesh/SurfaceMesh.hpp"
#include "mesh/VolumeMoments.hpp"

namespace oversea {

/// Volume, centroid and inertia (per unit density) of the union of the solids
/// bounded by `surfaces`, all in one frame, about `reference` (a point near
/// them). Throws InputError naming the surface if one is not closed and
/// outward, intersects itself, or if a union is not a closed manifold solid.
VolumeMoments union_moments(const std::vector<SurfaceMesh>& surfaces, const Vec3& reference);

}  // namespace oversea
