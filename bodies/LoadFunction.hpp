#pragma once
// The `bodies` seam (DESIGN.md): hydrodynamic loads reach the dynamics only
// through this callback, whether they come from CFD or from coefficients.

#include <functional>

#include "bodies/BodyState.hpp"

namespace oversea {

/// Hydrodynamic (plus control and propeller) load F_H = [X Y Z K M N] in body
/// axes about the body origin [N, N m], at `time` [s] for `state`, whose
/// acceleration is the current iterate's (added mass makes the equations
/// implicit, seed 2.3). Hydrostatics are NOT included: the dynamics add them.
using LoadFunction = std::function<Vec6(Real time, const BodyState& state)>;

}  // namespace oversea
