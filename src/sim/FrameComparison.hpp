#pragma once
// Verification of moving grids against a translating frame (issue 5): the
// case's one moving grid is solved twice — moving through the fluid (over
// the case's fixed grids, in an overset case: re-assembled every step), and
// with every grid fixed in the frame that moves with it (apparent force −a,
// far field u∞ − v_frame) — and the wall force histories compared. The two are the
// same flow (pressure included: the apparent force is a body force, so no
// pressure shift enters the wall force), so their difference measures what
// the mesh-motion fluxes, moving walls and time terms get wrong.

#include <vector>

#include "core/Communicator.hpp"
#include "core/Json.hpp"
#include "core/Log.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/FlowCase.hpp"
#include "sim/FlowRun.hpp"
#include "sim/OutputDirectory.hpp"

namespace oversea {

/// RMS over samples t ≥ t_start of |F_a − F_b|, divided by the amplitude
/// (half the range) of F_a's component with the largest range. The
/// histories must be sampled at the same times. Throws InputError if no
/// sample is at or after t_start, std::invalid_argument if they differ.
Real force_rms_error(const std::vector<std::pair<Real, Vec3>>& a,
                     const std::vector<std::pair<Real, Vec3>>& b, Real t_start);

/// Runs the moving grid (outputs in `out`) and the frame run (in
/// out/frame/), and returns the moving run's flow summary with
/// `force_rms_error` (left out, with a warning, when the run ends before
/// verification.analysis_start) and `frame_run` added. Throws
/// InputError unless exactly one grid moves, and only translates.
/// Collective.
Json run_frame_comparison(std::vector<ComponentGrid> grids, const FlowCase& flow,
                          const FlowRunOptions& options, const OutputDirectory& out,
                          const Communicator& comm, Log& log);

}  // namespace oversea
