#include "sim/WallYPlus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"

namespace oversea {

WallYPlusRange wall_y_plus_range(const PimpleSolver& solver, Index patch, Real nu,
                                 const Communicator& comm) {
  const FvGeometry& g = solver.geometry();
  const Patch& p = g.patches[patch];
  const std::vector<Real>& nut = solver.face_eddy_viscosity();
  double low = std::numeric_limits<double>::max();
  double high = 0;
  double sums[2] = {0, 0};  // Σ y+ A, Σ A
  for (Index f = p.first_face; f < p.first_face + p.n_faces; ++f) {
    const Index c = g.owner[f];
    const bool hole =
        !solver.overset().role.empty() && solver.overset().role[c] == OversetRole::hole;
    if (c >= g.n_owned_cells || hole)
      continue;
    const Vec3 n = g.area[f] / g.area_magnitude[f];
    const Vec3 u = solver.velocity(c);
    const Real ut = (u - u.dot(n) * n).norm();
    const Real dn = std::abs((g.face_centre[f] - g.cell_centre[c]).dot(n));
    const Real nu_wall = nu + (nut.empty() ? 0.0 : nut[f]);
    const Real y_plus = std::sqrt(nu_wall * ut * dn) / nu;  // Δn √(ν_w u_t/Δn) / ν
    low = std::min<double>(low, y_plus);
    high = std::max<double>(high, y_plus);
    sums[0] += y_plus * g.area_magnitude[f];
    sums[1] += g.area_magnitude[f];
  }
  MPI_Allreduce(MPI_IN_PLACE, &low, 1, MPI_DOUBLE, MPI_MIN, comm.raw());
  MPI_Allreduce(MPI_IN_PLACE, &high, 1, MPI_DOUBLE, MPI_MAX, comm.raw());
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, comm.raw());
  if (!(sums[1] > 0))
    throw InputError("patch '" + p.name + "' has no wall faces for y+");
  return {low, sums[0] / sums[1], high};
}

}  // namespace oversea
