#pragma once
// A component grid as a case describes it: the generated mesh in its own
// reference frame, its placement (rigid transform), its body surface and the
// boundary type of each patch.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/CaseSection.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/RigidTransform.hpp"
#include "mesh/SurfaceMesh.hpp"
#include "sim/GridMotion.hpp"

namespace oversea {

/// Boundary types a patch can be given. The flow solver gives them meaning;
/// here they are validated names.
const std::vector<std::string>& boundary_types();

/// What a case says about one patch: its boundary type and, where the type
/// takes them, a wall or inlet velocity [m/s] and a static pressure [Pa].
struct PatchSpec {
  std::string type;
  std::optional<Vec3> velocity;
  std::optional<Real> pressure;
  /// Inlet `profile: {type: parabolic, from, to}`: the velocity is the peak
  /// of u = velocity·4s(1 − s), s ∈ [0, 1] the face centre's position along
  /// the segment from → to (a channel's width).
  std::optional<std::array<Vec3, 2>> parabolic_span;
};

/// One grid of a case.
struct ComponentGrid {
  std::string name;
  std::string generator;     ///< generator type that made it, or "plot3d import" / "gmsh import"
  MeshTopology topology;     ///< whole grid (every rank holds all of it)
  MeshGeometry geometry;     ///< in the grid's reference frame
  RigidTransform transform;  ///< reference frame → inertial frame
  std::optional<SurfaceMesh> body_surface;
  std::vector<PatchSpec> patches;  ///< boundary condition of each patch, by patch index
  std::vector<std::string> notes;  ///< the generator's choices
  /// Overset: overrides cell size when grids overlap (higher wins).
  std::optional<int> priority;
  /// The body the grid's surface belongs to (`body:`), so that grids of one
  /// body (a hull and its sail) are not paired for clearance; a free body
  /// listing the grid names it too. Absent: the grid is its own body.
  std::optional<std::string> body;
  /// A prescribed rigid motion (`motion:`); the grid stays where it is placed
  /// when absent.
  std::optional<GridMotion> motion;
};

/// Reads the case's `grids:` list, generates or imports each grid and computes its
/// geometry. Throws InputError naming the file, line and key for a bad entry
/// (duplicate or malformed name, generator or grid-file errors, unknown patch
/// or type).
std::vector<ComponentGrid> read_component_grids(const CaseSection& root);

}  // namespace oversea
