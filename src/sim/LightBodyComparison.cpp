#include "sim/LightBodyComparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"

namespace oversea {

Json run_light_body_comparison(const std::vector<ComponentGrid>& grids, const FlowCase& flow,
                               const FlowRunOptions& options, const OutputDirectory& out,
                               const Communicator& comm, Log& log, int fixed_point_steps) {
  if (flow.bodies.empty())
    throw InputError("verification.type light-body: the case has no free body (bodies:)");
  Real mass_ratio = std::numeric_limits<Real>::infinity();
  for (const FreeBodySpec& b : flow.bodies) {
    if (b.integrator.corrector != "newton") {
      throw InputError(b.where + ": body '" + b.name +
                       "': verification.type light-body runs the Newton corrector first and "
                       "the fixed point after it; set integrator.corrector: newton");
    }
  }
  log.info("light body: the Newton corrector with its added-mass Jacobian");
  Json j = run_flow(grids, flow, options, out, comm, log);
  // From the run's mass properties: a uniform solid's are known only there.
  for (std::size_t k = 0; k < flow.bodies.size(); ++k) {
    const Json& m = j.at("bodies").array_items()[k].at("mass_properties");
    const Real volume = m.at("volume").number();
    if (volume > 0) {
      mass_ratio =
          std::min(mass_ratio, m.at("mass").number() / (flow.bodies[k].mass.density * volume));
    }
  }
  bool newton_converged = true;
  for (const Json& b : j.at("bodies").array_items())
    newton_converged = newton_converged && b.at("unconverged_steps").number() == 0;

  FlowCase plain = flow;
  plain.steps = std::min(flow.steps, fixed_point_steps);
  for (FreeBodySpec& b : plain.bodies) {
    b.integrator.corrector = "relaxed-fixed-point";
    b.integrator.fixed_point.relaxation = b.integrator.fixed_point.initial_relaxation = 1.0;
  }
  const OutputDirectory fixed_out(out.root() / "fixed-point", comm.rank() == 0);
  comm.barrier();
  log.info("light body: the plain fixed point (relaxation 1), " + std::to_string(plain.steps) +
           " steps");
  bool diverged = false;
  std::string how;
  try {
    const Json f = run_flow(grids, plain, options, fixed_out, comm, log);
    for (const Json& b : f.at("bodies").array_items())
      diverged = diverged || b.at("diverging_steps").number() > 0;
    how = diverged ? "its corrections grew in some step" : "it converged";
  } catch (const NumericalError& e) {
    // What a diverging coupling does to the flow: the expected outcome.
    diverged = true;
    how = std::string("the run failed: ") + e.what();
  }
  log.info(std::string("light body: Newton ") +
           (newton_converged ? "converged" : "did NOT converge") +
           " in every step; the fixed point " + (diverged ? "diverged" : "did NOT diverge") + " (" +
           how + ")");
  j["newton_converged"] = newton_converged;
  j["fixed_point_diverged"] = diverged;
  if (std::isfinite(mass_ratio))
    j["mass_ratio"] = mass_ratio;
  Json f = Json::object();
  f["output"] = (out.root() / "fixed-point").string();
  f["steps"] = plain.steps;
  f["outcome"] = how;
  j["fixed_point_run"] = f;
  return j;
}

}  // namespace oversea
