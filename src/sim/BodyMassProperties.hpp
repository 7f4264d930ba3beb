#pragma once
// A free body's mass properties at the start of a run, where its grids are
// known (issue 7): a body given without mass: and inertia: is a uniform solid
// filling the union of its grids' body surfaces; a body that gives them is
// checked against what those surfaces displace (warnings, not errors: a light
// body or a flooded one may differ on purpose).
//
// Frames: the surfaces are placed in the inertial frame at t = 0 by each
// grid's transform; the body's axes at t = 0 are `body_frame` (its origin and
// attitude then); MassProperties hold the CG and CB from the body origin and
// the inertia about the origin, in body axes (bodies/MassProperties.hpp).

#include <string>
#include <vector>

#include "bodies/MassProperties.hpp"
#include "core/Json.hpp"
#include "core/Log.hpp"
#include "mesh/RigidTransform.hpp"
#include "mesh/VolumeMoments.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/FreeBody.hpp"

namespace oversea {

/// Mass properties of a uniform solid of `solid` density whose volume moments
/// (per unit density, inertial frame) are `displaced`, for a body whose axes
/// at t = 0 map to the inertial frame by `body_frame`. ρ and g come from
/// `base`; volume, CG and CB from `solid`'s overrides or else the solid's
/// volume and centroid. With a CG override, the inertia is the solid's about
/// its centroid carried to that CG (parallel axis), then to the origin.
MassProperties uniform_solid_mass(const VolumeMoments& displaced, const UniformSolidSpec& solid,
                                  const RigidTransform& body_frame, const MassProperties& base);

/// What a user would want to hear about `given` mass properties against the
/// volume its surfaces displace [m³]: a mass more than 10 % from the displaced
/// fluid's, a volume (if `volume_given`) more than 5 % from the surfaces', or
/// no volume at all. Each message names the numbers; empty when consistent.
std::vector<std::string> mass_property_warnings(const MassProperties& given, bool volume_given,
                                                Real displaced_volume);

/// The mass properties of free body `spec`, whose grids are `grids[mine]`, as
/// a run starts: uniform_solid_mass of the union of their body surfaces, or
/// the given ones (with mass_property_warnings logged). Validated; logged
/// (mass, CG, inertia). Throws InputError naming the body and grid when a
/// uniform solid has no surfaces or one that is not closed (or cannot be
/// united); given mass properties are then only left unchecked (a warning).
MassProperties body_mass_properties(const FreeBodySpec& spec,
                                    const std::vector<ComponentGrid>& grids,
                                    const std::vector<std::size_t>& mine,
                                    const RigidTransform& body_frame, Log& log);

/// The mass, CG and CB (body axes, from the origin), inertia tensor about the
/// origin and volume of `m`, for summary.json.
Json mass_properties_json(const MassProperties& m);

}  // namespace oversea
