#pragma once
// Volumes swept by faces whose vertices move linearly in time from old to
// new positions: the mesh-motion fluxes of a moving grid (DESIGN.md, "One
// time step"). Each face is split into the triangle fan about its vertex
// average that MeshGeometry uses; a triangle moving linearly sweeps
// ∫₀¹ ū·S(s) ds with ū its (constant) mean vertex displacement and S(s) its
// area vector, quadratic in s, so Simpson's rule is exact. Neighbouring
// faces share their edges and both sides of a face use the same fan, so the
// swept volumes of a cell's faces add up to the change of its volume to
// round-off: the geometric conservation law holds exactly, and under a rigid
// motion they add up to zero.

#include <span>
#include <vector>

#include "mesh/Mesh.hpp"

namespace oversea {

/// Volume swept by one polygon from `old_loop` to `new_loop` (same vertices
/// in the same order), positive along its area vector (right-hand rule on
/// the loop). Throws std::invalid_argument if the loops differ in size or
/// have fewer than 3 vertices.
Real face_swept_volume(std::span<const Vec3> old_loop, std::span<const Vec3> new_loop);

/// Swept volume of every face of `mesh` (size n_faces), positive in the
/// direction of its area vector (owner → neighbour, outward on boundaries),
/// for points moving from `old_points` to `new_points` (each size n_points).
/// Throws std::invalid_argument on a size mismatch.
std::vector<Real> swept_volumes(const MeshTopology& mesh, const std::vector<Vec3>& old_points,
                                const std::vector<Vec3>& new_points);

}  // namespace oversea
