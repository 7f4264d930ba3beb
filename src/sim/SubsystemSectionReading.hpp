#pragma once
// Reader of a submarine's subsystems (control planes, propeller, ballast
// tanks, actuators) and of what drives them (command schedules, autopilot,
// zig-zag), shared by the fast mode (`submarine:` and the top-level
// sections) and CFD bodies (`bodies[i].subsystems:`). Angles are degrees in
// the file, radians in the options; the speed actuator's are m/s.

#include <optional>

#include "bodies/SubmarineSubsystems.hpp"
#include "core/CaseSection.hpp"

namespace oversea {

/// `components` holds `control_surfaces`, `propeller`, `ballast` and
/// `actuators` (each optional); `commands` (`stern_planes`, `rudder`,
/// `bow_planes`, `speed`: lists of {time, value}, and `initial`),
/// `autopilot` and `zig_zag` may be absent. `length` and `density` make the
/// plane coefficients dimensional; `mass` is the body's (the dry body when
/// there are tanks); the commanded speed starts at `initial_speed`.
/// InputError naming file, line and key.
SubmarineSubsystemsOptions read_subsystems(const CaseSection& components,
                                           const std::optional<CaseSection>& commands,
                                           const std::optional<CaseSection>& autopilot,
                                           const std::optional<CaseSection>& zig_zag, Real length,
                                           Real density, const MassProperties& mass,
                                           Real initial_speed);

}  // namespace oversea
