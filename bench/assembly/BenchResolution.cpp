#include "BenchResolution.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/Error.hpp"

namespace oversea::bench {
namespace {

Index scaled(Real reference, Real factor, Index at_least) {
  return std::max(at_least, static_cast<Index>(std::lround(reference * factor)));
}

}  // namespace

Index BenchResolution::n_cells() const {
  return background_nx * background_ny * background_nz +
         hull_n_axial * hull_n_around * hull_n_radial +
         sail_n_axial * sail_n_around * sail_n_radial +
         6 * sphere_n_per_edge * sphere_n_per_edge * sphere_n_radial;
}

BenchResolution resolution_for_factor(Real f) {
  BenchResolution r;
  r.factor = f;
  // Reference counts (f = 1): 524 k background, 369 k hull, 61 k sail and
  // 104 k sphere cells. The background's 0.094 m cells are coarser than the
  // body grids' outer layers, so implicit hole cutting gives the overlaps to
  // the body grids.
  r.background_nx = scaled(128, f, 8);
  r.background_ny = scaled(64, f, 4);
  r.background_nz = scaled(64, f, 4);
  r.hull_n_axial = scaled(160, f, 8);
  r.hull_n_around = scaled(64, f, 8);
  r.hull_n_radial = scaled(36, f, 4);
  r.sail_n_axial = scaled(64, f, 8);
  r.sail_n_around = scaled(40, f, 8);
  r.sail_n_radial = scaled(24, f, 4);
  r.sphere_n_per_edge = scaled(24, f, 4);
  r.sphere_n_radial = scaled(30, f, 4);
  return r;
}

BenchResolution resolution_for_cells(Index target_cells) {
  // Below this the body grids are barely two donor cells deep, so the fringes
  // about their bodies' holes reach their outer boundaries: orphans at every
  // size (and at some sizes up to about 100 000 cells; bench/README.md).
  require_input(target_cells >= 40000, "assembly bench: --cells " + std::to_string(target_cells) +
                                           " is too small; give at least 40000");
  // Counts grow as f³ up to rounding: start from the cube root, then step the
  // factor to the closest total.
  const Real reference = static_cast<Real>(resolution_for_factor(1).n_cells());
  Real f = std::cbrt(static_cast<Real>(target_cells) / reference);
  BenchResolution best = resolution_for_factor(f);
  for (int i = -20; i <= 20; ++i) {
    const BenchResolution r = resolution_for_factor(f * (1 + 0.002 * i));
    if (std::abs(r.n_cells() - target_cells) < std::abs(best.n_cells() - target_cells))
      best = r;
  }
  return best;
}

}  // namespace oversea::bench
