#pragma once
// First-cell y+ over a wall patch: what a wall-function run's resolution
// actually was, measured from the converged flow rather than estimated.

#include "core/Communicator.hpp"
#include "flow/PimpleSolver.hpp"

namespace oversea {

struct WallYPlusRange {
  Real min = 0;
  Real mean = 0;  ///< weighted by face area
  Real max = 0;
};

/// y+ = Δn u_τ/ν of every owned wall cell that is not a hole of patch `patch`: Δn its centre's
/// distance from the face, u_τ = √|τ_w/ρ| with τ_w/ρ = (ν + ν_t,face) u_t/Δn
/// (a wall function's shear is in the face's eddy viscosity, as the loads
/// take it). Collective; an InputError if the patch has no faces anywhere.
WallYPlusRange wall_y_plus_range(const PimpleSolver& solver, Index patch, Real nu,
                                 const Communicator& comm);

}  // namespace oversea
