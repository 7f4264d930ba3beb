#pragma once
// Added-mass robustness of the body–flow coupling (issue 5, seed appendix
// B): a body lighter than the fluid it displaces, integrated twice — with
// the Newton corrector and its added-mass Jacobian, as the case gives it,
// and with the plain fixed point (relaxation 1), whose iteration map has
// the gain added mass / mass > 1 and so diverges. The summary says whether
// each did what the analysis predicts.

#include <vector>

#include "core/Communicator.hpp"
#include "core/Json.hpp"
#include "core/Log.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/FlowCase.hpp"
#include "sim/FlowRun.hpp"
#include "sim/OutputDirectory.hpp"

namespace oversea {

/// Runs the case with its bodies' Newton correctors (outputs in `out`),
/// then up to `fixed_point_steps` steps with plain fixed-point correctors
/// (in out/fixed-point/, a numerical failure there being the divergence),
/// and returns the Newton run's flow summary with `newton_converged`,
/// `fixed_point_diverged`, `mass_ratio` (lightest body's mass over its
/// displaced fluid's) and `fixed_point_run` added. InputError unless the
/// case has a free body and every body's corrector is newton. Collective.
Json run_light_body_comparison(const std::vector<ComponentGrid>& grids, const FlowCase& flow,
                               const FlowRunOptions& options, const OutputDirectory& out,
                               const Communicator& comm, Log& log, int fixed_point_steps = 10);

}  // namespace oversea
