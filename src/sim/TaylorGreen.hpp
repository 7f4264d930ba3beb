#pragma once
// Order of accuracy in time of the transient solver: the decaying Taylor–Green
// vortex, an exact solution of the Navier–Stokes equations,
//   u = −cos x sin y F, v = sin x cos y F, p = −¼(cos 2x + cos 2y) F², F = e^{−2νt},
// with its exact, time-dependent velocity on every non-empty boundary. The
// case's grid is solved to the same end time with Δt, Δt/2, Δt/4, …; the
// differences between successive solutions cancel the spatial error, so their
// ratio gives the temporal order alone.

#include <vector>

#include "core/Communicator.hpp"
#include "core/Json.hpp"
#include "core/Log.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/FlowCase.hpp"

namespace oversea {

/// Exact velocity of the Taylor–Green vortex at time t for viscosity ν.
Vec3 taylor_green_velocity(const Vec3& x, Real t, Real nu);
/// Exact kinematic pressure of the Taylor–Green vortex.
Real taylor_green_pressure(const Vec3& x, Real t, Real nu);

/// Runs the time-step study (`levels` step sizes, halving from flow.dt, each to
/// flow.steps·flow.dt) and returns the observed order (summary key
/// observed_order_time) with the errors. Collective.
Json run_taylor_green(const ComponentGrid& grid, const FlowCase& flow, int levels,
                      const Communicator& comm, Log& log);

}  // namespace oversea
