#pragma once
// Flow incidence and flow orientation of a body's translation (seed A.7 and
// ch. 5.4): the angles in which steady-translation loads and the roll
// stability derivative ∂K'/∂Φ are tabulated.

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Incidence Θ ∈ [0, π] between the body x axis and its velocity, and
/// orientation Φ ∈ (−π, π] of the cross-flow about the x axis.
struct FlowAngles {
  Real incidence = 0;    ///< Θ = atan2(√(v² + w²), u) [rad]
  Real orientation = 0;  ///< Φ = atan2(−v, −w) [rad]
};

/// Θ and Φ of body velocity [u v w …]. Φ = 0 when the body moves up through
/// the water in its own axes (w < 0, v = 0: a buoyant rise), and a body
/// rising with roll φ sees Φ ≈ φ (the seed's 5.5 takes Φ ∼ φ). Φ = 0 when
/// there is no cross-flow.
FlowAngles flow_angles(const Vec6& velocity);

/// Unit translation [u v w 0 0 0] with incidence Θ and orientation Φ: the
/// inverse of flow_angles().
Vec6 translation_direction(Real incidence, Real orientation);

}  // namespace oversea
