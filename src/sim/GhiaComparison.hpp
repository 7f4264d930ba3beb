#pragma once
// Lid-driven cavity against Ghia, Ghia & Shin (1982), J. Comput. Phys. 48,
// Tables I–II: u on the vertical centreline x = 0.5 and v on the horizontal
// centreline y = 0.5 of the unit cavity, lid u = 1 at y = 1.

#include <filesystem>

#include "core/Communicator.hpp"
#include "flow/PimpleSolver.hpp"

namespace oversea {

/// Largest differences from the tabulated values (velocity over lid speed).
struct GhiaComparison {
  double max_abs_error_u = 0;
  double max_abs_error_v = 0;
  int n_points = 0;
};

/// Samples the solution at Ghia's stations (interior ones; the end points are
/// boundary values) by linear reconstruction in the nearest cell, at the
/// cavity's mid-depth, and compares. Collective.
GhiaComparison compare_with_ghia(const PimpleSolver& solver, const std::filesystem::path& data_file,
                                 int reynolds, const Communicator& comm);

}  // namespace oversea
