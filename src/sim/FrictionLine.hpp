#pragma once
// The ITTC-1957 model–ship correlation line, the friction coefficient naval
// architects compare a hull's resistance with: C_F = 0.075 / (log10 Re − 2)².
// With a form factor, (1 + k)·C_F is the viscous resistance the line
// predicts for a deeply submerged hull at any Reynolds number.

#include "core/Types.hpp"

namespace oversea {

/// C_F at Reynolds number `reynolds` (= U L / ν on the hull's length).
/// Throws InputError below Re = 1e3, where the line means nothing (it is
/// singular at Re = 100).
Real ittc1957_friction(Real reynolds);

}  // namespace oversea
