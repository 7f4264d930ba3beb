#include "sim/CylinderMetrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/FieldSampling.hpp"

namespace oversea {

void cylinder_force_coefficients(const PimpleSolver& solver, Index patch,
                                 const CylinderReference& ref, Real& cd, Real& cl) {
  Vec3 fp, fv;
  solver.patch_force(patch, fp, fv);
  const Vec3 f = fp + fv;
  const Real q = 0.5 * ref.density * ref.speed * ref.speed * ref.diameter * ref.span;
  cd = f.x() / q;
  cl = f.y() / q;
}

Real recirculation_length(const PimpleSolver& solver, const CylinderReference& ref,
                          const Communicator& comm) {
  const VelocitySampler sample(solver, comm);
  const Real r = 0.5 * ref.diameter;
  const Real step = 0.01 * ref.diameter;
  Real previous_x = r, previous_u = 0;
  bool reversed = false;
  for (Real x = r + step; x < r + 20 * ref.diameter; x += step) {
    const Real u = sample(ref.centre + Vec3(x, 0.0, 0.0)).x();
    if (u < 0)
      reversed = true;
    if (reversed && u >= 0) {
      // Linear interpolation between the last two samples.
      const Real x0 = previous_x - previous_u * (x - previous_x) / (u - previous_u);
      return (x0 - r) / ref.diameter;
    }
    previous_x = x;
    previous_u = u;
  }
  return 0.0;
}

Real wall_pressure_near(const PimpleSolver& solver, Index patch, const Vec3& x,
                        const Communicator& comm) {
  const FvGeometry& g = solver.geometry();
  const Patch& p = g.patches[patch];
  double best = std::numeric_limits<double>::max();
  Real value = 0;
  for (Index f = p.first_face; f < p.first_face + p.n_faces; ++f) {
    if (g.owner[f] >= g.n_owned_cells)
      continue;
    const double d = (g.face_centre[f] - x).squaredNorm();
    if (d < best) {
      best = d;
      value = solver.state().pressure.boundary[g.boundary_index(f)];
    }
  }
  struct {
    double distance;
    int rank;
  } mine{best, comm.rank()}, winner{};
  MPI_Allreduce(&mine, &winner, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm.raw());
  double v = value;
  MPI_Bcast(&v, 1, MPI_DOUBLE, winner.rank, comm.raw());
  return v;
}

bool shedding_statistics(const std::vector<Real>& time, const std::vector<Real>& cd,
                         const std::vector<Real>& cl, Real t_start, const CylinderReference& ref,
                         SheddingStatistics& out, const std::vector<Real>& delta_p) {
  std::vector<Real> t, d, l;
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (time[k] >= t_start) {
      t.push_back(time[k]);
      d.push_back(cd[k]);
      l.push_back(cl[k]);
    }
  }
  if (t.size() < 4)
    return false;
  Real mean_l = 0;
  for (Real v : l)
    mean_l += v;
  mean_l /= static_cast<Real>(l.size());
  std::vector<Real> crossings;
  for (std::size_t k = 1; k < l.size(); ++k) {
    const Real a = l[k - 1] - mean_l, b = l[k] - mean_l;
    if (a < 0 && b >= 0)
      crossings.push_back(t[k - 1] - a * (t[k] - t[k - 1]) / (b - a));
  }
  if (crossings.size() < 3)
    return false;
  // Whole periods only, so the means are not biased by a partial cycle.
  const Real t0 = crossings.front(), t1 = crossings.back();
  out.periods = static_cast<int>(crossings.size()) - 1;
  const Real period = (t1 - t0) / out.periods;
  out.strouhal = ref.diameter / (period * ref.speed);
  Real sum_d = 0, sum_l2 = 0, weight = 0, lo = 1e300, hi = -1e300, d_hi = -1e300;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k] < t0 || t[k] > t1)
      continue;
    const Real dt = t[k] - t[k - 1];
    sum_d += dt * d[k];
    sum_l2 += dt * (l[k] - mean_l) * (l[k] - mean_l);
    weight += dt;
    lo = std::min(lo, l[k]);
    hi = std::max(hi, l[k]);
    d_hi = std::max(d_hi, d[k]);
  }
  out.cd_mean = sum_d / weight;
  out.cl_rms = std::sqrt(sum_l2 / weight);
  out.cl_amplitude = 0.5 * (hi - lo);
  out.cd_max = d_hi;
  out.cl_max = hi;
  if (delta_p.size() == time.size()) {
    // The lift maximum of each whole period, latest first, until one is
    // followed by half a period of samples.
    const std::size_t first = time.size() - t.size();
    for (std::size_t c = crossings.size() - 1; c > 0; --c) {
      const std::size_t none = t.size();
      std::size_t peak = none;
      for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] >= crossings[c - 1] && t[k] <= crossings[c] && (peak == none || l[k] > l[peak]))
          peak = k;
      }
      if (peak == none || t[peak] + 0.5 * period > t.back())
        continue;
      const Real target = t[peak] + 0.5 * period;
      std::size_t k = peak;
      while (t[k + 1] < target)
        ++k;
      const Real s = (target - t[k]) / (t[k + 1] - t[k]);
      out.delta_p_half_period = (1 - s) * delta_p[first + k] + s * delta_p[first + k + 1];
      break;
    }
  }
  return true;
}

}  // namespace oversea
