#pragma once
// Checks shared by the grid-generator tests: cell validity, patch sizes,
// surface orientation, observed order of a refinement sequence.

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "core/Error.hpp"
#include "grids/GeneratedGrid.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/SurfaceMesh.hpp"

namespace oversea::test {

/// Computes the geometry and adds a failure for every cell with a non-positive
/// volume or with |Σ S_f| > 1e-12 · Σ |S_f| (an open or mis-ordered cell).
MeshGeometry expect_valid_cells(const MeshTopology& topology);

/// Sum of all cell volumes [m³].
Real total_volume(const MeshGeometry& geometry);

/// Number of faces of the patch called `name`, or -1 when it is missing.
Index patch_size(const MeshTopology& topology, const std::string& name);

/// Adds a failure unless the surface is closed, consistently oriented and
/// encloses a positive volume.
void expect_closed_outward(const SurfaceMesh& surface);

/// Observed order log(e_coarse/e_fine)/log(2) of two errors on grids refined by 2.
Real observed_order(Real e_coarse, Real e_fine);

/// Checks that a quantity computed with 1, 2 and 4 times the samples (`q`)
/// converges at second order: the observed order at least 1.8, the issue's
/// bound, and 2 ± 0.05, which a clustering that misses a pole's singular
/// slope (order ≈ 1.85) fails. Returns the Richardson extrapolation.
inline Real expect_second_order(const Real (&q)[3], const char* what) {
  const Real p = observed_order(q[1] - q[0], q[2] - q[1]);
  EXPECT_GE(p, 1.8) << what;
  EXPECT_NEAR(p, 2.0, 0.05) << what;
  return q[2] + (q[2] - q[1]) / 3;
}

/// Whether one of the grid's notes contains `text`.
inline bool has_note(const GeneratedGrid& grid, const std::string& text) {
  for (const std::string& note : grid.notes) {
    if (note.find(text) != std::string::npos)
      return true;
  }
  return false;
}

/// Adds a failure unless `make()` throws InputError whose message contains every
/// one of `needles` (a braced list, or any range of C strings).
template <class F, class Needles = std::initializer_list<const char*>>
void expect_input_error(F&& make, const Needles& needles) {
  try {
    make();
    ADD_FAILURE() << "no InputError thrown (expected one mentioning '" << *needles.begin() << "')";
  } catch (const InputError& e) {
    for (const char* needle : needles) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
          << "message '" << e.what() << "' does not mention '" << needle << "'";
    }
  }
}

}  // namespace oversea::test
