#pragma once
// Mesh quality measures reported by `oversea mesh`, per cell (for VTK) and as
// statistics, and the checks that reject a broken mesh.

#include <string>
#include <vector>

#include "mesh/MeshGeometry.hpp"

namespace oversea {

/// Per-cell quality fields (worst over the cell's faces where face-based).
struct CellQuality {
  /// Angle between a face's area vector and the owner→neighbour centroid line
  /// (owner centroid → face centroid on boundaries) [degrees].
  std::vector<Real> non_orthogonality_deg;
  /// Distance from the face centroid to where the centroid line crosses the
  /// face plane, divided by the centroid distance [-].
  std::vector<Real> skewness;
  /// Longest over shortest centroid-to-face-centroid distance [-] (the
  /// edge-length ratio for a box-shaped cell).
  std::vector<Real> aspect_ratio;
  /// |Σ S_f| / Σ |S_f|: zero for a closed cell [-].
  std::vector<Real> closedness;
};

/// Statistics over the owned cells of one grid.
struct MeshQualityStats {
  Index n_cells = 0, n_faces = 0, n_internal_faces = 0;
  Real min_volume = 0, max_volume = 0, total_volume = 0;
  Real max_non_orthogonality_deg = 0, mean_non_orthogonality_deg = 0;
  Real max_skewness = 0;
  Real max_aspect_ratio = 0;
  Real max_closedness = 0;
  Index worst_volume_cell = -1, worst_non_orthogonality_cell = -1, worst_closedness_cell = -1;
};

/// Computes the per-cell fields.
CellQuality cell_quality(const MeshTopology& topology, const MeshGeometry& geometry);

/// Summarises the per-cell fields over owned cells.
MeshQualityStats quality_stats(const MeshTopology& topology, const MeshGeometry& geometry,
                               const CellQuality& quality);

/// Throws InputError naming the grid and the first offending cell (with its
/// centroid) if any owned cell has a non-positive volume or is not closed
/// (closedness above `closedness_tolerance`).
void check_mesh(const std::string& grid_name, const MeshTopology& topology,
                const MeshGeometry& geometry, const CellQuality& quality,
                Real closedness_tolerance = 1e-8);

}  // namespace oversea
