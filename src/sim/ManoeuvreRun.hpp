#pragma once
// The fast-mode time loop (issue 8): the case's submarine stepped by the
// BDF2 predictor–corrector with coefficient loads, writing the same outputs
// as a CFD run (history.csv with the body's columns, summary figures, a
// trajectory for ParaView), plus the subsystems' state and roll stability
// (U_S, φ_E) every step, and the manoeuvre's figures of merit.

#include "core/Json.hpp"
#include "core/Log.hpp"
#include "sim/ManoeuvreCase.hpp"
#include "sim/OutputDirectory.hpp"

namespace oversea {

/// Runs `mc` with outputs in `out`; returns the figures for summary.json
/// (`manoeuvre`: steps, simulated and wall time, real-time factor, final
/// state, and per kind: rising — time_to_surface_s, emergence_roll_deg,
/// instability_time_s; turning-circle — advance_m, transfer_m,
/// tactical_diameter_m, steady_turning_diameter_m; zig-zag —
/// first_overshoot_deg, second_overshoot_deg, period_s). NumericalError
/// (exit status 3) if the state stops being finite, after writing the
/// history up to the last good step.
Json run_manoeuvre(const ManoeuvreCase& mc, const OutputDirectory& out, bool write_vtk, Log& log);

}  // namespace oversea
