#include "sim/TaylorGreen.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "sim/GridFlow.hpp"

namespace oversea {
namespace {

Real l2_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                   const std::vector<Real>& volume, const Communicator& comm) {
  Real sum = 0, v = 0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    sum += volume[c] * (a[c] - b[c]).squaredNorm();
    v += volume[c];
  }
  return std::sqrt(comm.sum(sum) / comm.sum(v));
}

}  // namespace

Vec3 taylor_green_velocity(const Vec3& x, Real t, Real nu) {
  const Real f = std::exp(-2 * nu * t);
  return {-std::cos(x.x()) * std::sin(x.y()) * f, std::sin(x.x()) * std::cos(x.y()) * f, 0.0};
}

Real taylor_green_pressure(const Vec3& x, Real t, Real nu) {
  const Real f = std::exp(-2 * nu * t);
  return -0.25 * (std::cos(2 * x.x()) + std::cos(2 * x.y())) * f * f;
}

Json run_taylor_green(const ComponentGrid& grid, const FlowCase& flow, int levels,
                      const Communicator& comm, Log& log) {
  if (flow.pimple.steady)
    throw InputError("verification.type taylor-green needs time.mode: transient");
  const Real nu = flow.fluid.kinematic_viscosity;
  const Real end_time = flow.dt * flow.steps;
  std::vector<std::vector<Vec3>> solutions;
  std::vector<Real> volume, exact_errors;
  for (int level = 0; level < levels; ++level) {
    const int steps = flow.steps << level;
    const Real dt = end_time / steps;
    BoundaryOverride exact = [&grid, nu](const LocalMesh& mesh,
                                         Index p) -> std::unique_ptr<FlowBoundary> {
      if (grid.patches[p].type == "empty")
        return nullptr;
      return make_prescribed_velocity_boundary(
          mesh, p, [nu](const Vec3& x, Real t) { return taylor_green_velocity(x, t, nu); });
    };
    GridFlow gf(grid, flow, comm, log, exact);
    PimpleSolver& solver = gf.solver();
    solver.initialise([nu](const Vec3& x) { return taylor_green_velocity(x, 0.0, nu); },
                      [nu](const Vec3& x) { return taylor_green_pressure(x, 0.0, nu); });
    for (int s = 0; s < steps; ++s)
      solver.step(dt);
    const FvGeometry& g = solver.geometry();
    std::vector<Vec3> u(g.n_owned_cells), exact_u(g.n_owned_cells);
    for (Index c = 0; c < g.n_owned_cells; ++c) {
      u[c] = solver.velocity(c);
      exact_u[c] = taylor_green_velocity(g.cell_centre[c], end_time, nu);
    }
    volume.assign(g.volume.begin(), g.volume.begin() + g.n_owned_cells);
    exact_errors.push_back(l2_difference(u, exact_u, volume, comm));
    std::ostringstream line;
    line << "Taylor-Green: dt " << dt << " (" << steps << " steps to t = " << end_time
         << "): |u - u_exact| L2 " << exact_errors.back();
    log.info(line.str());
    solutions.push_back(std::move(u));
  }
  Json j = Json::object();
  Json diffs = Json::array();
  std::vector<Real> d;
  for (std::size_t k = 1; k < solutions.size(); ++k) {
    d.push_back(l2_difference(solutions[k - 1], solutions[k], volume, comm));
    diffs.push_back(d.back());
  }
  Json errs = Json::array();
  for (Real e : exact_errors)
    errs.push_back(e);
  j["end_time"] = end_time;
  j["error_u_l2"] = errs;
  j["difference_u_l2"] = diffs;
  // The finest pair of differences: |u_Δt − u_Δt/2| / |u_Δt/2 − u_Δt/4| = 2^p.
  j["observed_order_time"] = std::log(d[d.size() - 2] / d.back()) / std::log(2.0);
  log.info("Taylor-Green: observed order in time " +
           std::to_string(j.at("observed_order_time").number()));
  return j;
}

}  // namespace oversea
