#pragma once
// One-dimensional layer distributions along a segment of given length: the
// wall-normal spacing of O-grids and body grids, and the stretching of Cartesian
// boxes. Layer 0 touches the wall (the start of the segment).
//
// Every function validates its arguments and throws InputError whose message
// starts with `context` (e.g. "grid 'sphere': ") and names the argument, so a
// generator can pass its options straight through; the argument names match the
// option names the generators use (first_cell_height, growth_ratio).

#include <string>
#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// Thicknesses of consecutive layers along a segment, first layer at the wall.
struct WallClustering {
  /// Thickness of every layer, index 0 at the wall [m].
  std::vector<Real> thicknesses;
  /// Ratio of neighbouring thicknesses: h[k+1]/h[k] for geometric layers, 1 for
  /// uniform ones, the largest neighbour ratio (≥ 1, either direction) for
  /// two-sided clustering [-].
  Real growth_ratio = 1.0;
  /// Length the layers fill [m]; coordinates().back() is exactly this.
  Real length = 0.0;

  /// Number of layers.
  Index n_layers() const { return static_cast<Index>(thicknesses.size()); }
  /// Thickness of the layer at the wall [m].
  Real first() const { return thicknesses.front(); }
  /// Thickness of the layer farthest from the wall [m].
  Real last() const { return thicknesses.back(); }
  /// Distances of the n_layers + 1 layer interfaces from the wall [m]: 0 first,
  /// the segment length last (both exact, so generated points meet the
  /// prescribed boundaries without round-off).
  std::vector<Real> coordinates() const;
  /// One-line summary for GeneratedGrid::notes, e.g. "37 layers, growth ratio
  /// 1.1183, first 0.005 m, last 0.43 m".
  std::string describe() const;
};

/// Geometric layers from `first_cell_height`: the fewest layers whose growth
/// ratio stays ≤ `growth_ratio` (the maximum, ≥ 1) and still reach `length`; the
/// ratio is then re-solved (bisection) so the layers sum to exactly `length` with
/// the first one exactly `first_cell_height`. Lengths in metres.
WallClustering clustering_by_max_ratio(Real length, Real first_cell_height, Real growth_ratio,
                                       const std::string& context);

/// `n_layers` geometric layers from `first_cell_height`, the ratio solved
/// (bisection) so they sum to exactly `length`. The ratio is below 1 when
/// n_layers · first_cell_height exceeds `length`; one layer fills `length`
/// whatever `first_cell_height` is.
WallClustering clustering_by_count(Real length, Real first_cell_height, Index n_layers,
                                   const std::string& context);

/// The wall-normal layers of a body grid: `n_radial` layers by count when it
/// is positive, otherwise the fewest whose growth stays within `growth_ratio`.
WallClustering wall_normal_layers(Real outer_distance, Real first_cell_height, Real growth_ratio,
                                  Index n_radial, const std::string& context);

/// `n_layers` geometric layers with the given ratio h[k+1]/h[k] (> 0; below 1
/// clusters toward the far end), scaled to sum to `length`.
WallClustering clustering_by_ratio(Real length, Index n_layers, Real growth_ratio,
                                   const std::string& context);

/// `n_layers` equal layers filling `length`.
WallClustering uniform_clustering(Real length, Index n_layers, const std::string& context);

/// `n_layers` layers clustered symmetrically toward both ends by the two-sided
/// tanh distribution x_i = L/2 · (1 + tanh(β(2i/n − 1)) / tanh β), with β solved
/// so the first and last layers are `first_cell_height` thick (≤ length/n_layers;
/// equal gives uniform layers).
WallClustering both_ends_clustering(Real length, Index n_layers, Real first_cell_height,
                                    const std::string& context);

}  // namespace oversea
