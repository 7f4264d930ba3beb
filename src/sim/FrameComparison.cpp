#include "sim/FrameComparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Error.hpp"
#include "sim/CaseAssembly.hpp"

namespace oversea {

Real force_rms_error(const std::vector<std::pair<Real, Vec3>>& a,
                     const std::vector<std::pair<Real, Vec3>>& b, Real t_start) {
  if (a.size() != b.size())
    throw std::invalid_argument("force_rms_error: histories of different lengths");
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  Real sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::abs(a[k].first - b[k].first) > 1e-9 * std::max(1.0, std::abs(a[k].first)))
      throw std::invalid_argument("force_rms_error: histories sampled at different times");
    if (a[k].first < t_start)
      continue;
    lo = lo.cwiseMin(a[k].second);
    hi = hi.cwiseMax(a[k].second);
    sum += (a[k].second - b[k].second).squaredNorm();
    ++n;
  }
  if (n == 0) {
    throw InputError(
        "verification.analysis_start: no step at or after t = " + std::to_string(t_start) + " s");
  }
  const Real amplitude = 0.5 * (hi - lo).maxCoeff();
  return std::sqrt(sum / static_cast<Real>(n)) / std::max(amplitude, 1e-300);
}

Json run_frame_comparison(std::vector<ComponentGrid> grids, const FlowCase& flow,
                          const FlowRunOptions& options, const OutputDirectory& out,
                          const Communicator& comm, Log& log) {
  // One grid moves; in an overset case the others stay (a background).
  const ComponentGrid* moving = nullptr;
  int n_moving = 0;
  for (const ComponentGrid& g : grids) {
    if (g.motion) {
      moving = &g;
      ++n_moving;
    }
  }
  if (n_moving != 1 || (grids.size() > 1 && !options.assembly)) {
    throw InputError(
        "verification.type frame-comparison: needs exactly one grid with a motion (its frame "
        "run solves the grids fixed in the frame moving with it); the case has " +
        std::to_string(n_moving));
  }
  if (moving->motion->rotates) {
    throw InputError("verification.type frame-comparison: grid '" + moving->name +
                     "' rotates, and a frame only translates");
  }
  if (flow.frame)
    throw InputError("verification.type frame-comparison: the case must not set flow.frame");
  const std::string wall = flow.verification->wall_patch;
  // The frame run: the same grids, fixed where they start (an overset case
  // assembled once, there), in the frame that moves with the moving one.
  std::vector<ComponentGrid> fixed = grids;
  FlowCase in_frame = flow;
  in_frame.frame = moving->motion;
  for (ComponentGrid& g : fixed)
    g.motion.reset();
  std::unique_ptr<CaseAssembly> fixed_assembly;
  if (options.assembly)
    fixed_assembly = assemble_case(fixed, options.assembly_options, log);

  std::vector<std::pair<Real, Vec3>> moving_forces, frame_forces;
  FlowRunOptions moving_options = options;
  moving_options.force_history = &moving_forces;
  moving_options.force_patch = wall;
  log.info("frame comparison: the grid moving through the fluid");
  Json j = run_flow(std::move(grids), flow, moving_options, out, comm, log);

  FlowRunOptions frame_options = options;
  frame_options.assembly = fixed_assembly.get();
  frame_options.force_history = &frame_forces;
  frame_options.force_patch = wall;
  const OutputDirectory frame_out(out.root() / "frame", comm.rank() == 0);
  comm.barrier();
  log.info("frame comparison: the grid fixed in the frame moving with it");
  const Json frame = run_flow(std::move(fixed), in_frame, frame_options, frame_out, comm, log);

  const Real t_start = flow.verification->analysis_start;
  if (moving_forces.empty() || moving_forces.back().first < t_start) {
    // A short run (CI's two steps) ends before the window: no figure.
    log.warn("frame comparison: the run ends before verification.analysis_start = " +
             std::to_string(t_start) + " s; no force_rms_error");
    return j;
  }
  const Real error = force_rms_error(moving_forces, frame_forces, t_start);
  j["force_rms_error"] = error;
  Json f = Json::object();
  f["output"] = (out.root() / "frame").string();
  f["time_loop_wall_s"] = frame.at("time_loop_wall_s");
  j["frame_run"] = f;
  log.info("frame comparison: RMS difference of the wall force '" + wall + "' from t = " +
           std::to_string(t_start) + " s is " + std::to_string(error) + " of its amplitude");
  return j;
}

}  // namespace oversea
