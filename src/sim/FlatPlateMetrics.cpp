#include "sim/FlatPlateMetrics.hpp"

#include <cmath>
#include <limits>

namespace oversea {

namespace {

// τ_w/ρ (signed along +x) and y of the wall face nearest x = station, on
// the rank that holds it, broadcast.
void wall_shear_at(const PimpleSolver& solver, Index patch, Real station, Real nu,
                   const Communicator& comm, Real& shear, Real& y) {
  const FvGeometry& g = solver.geometry();
  const Patch& p = g.patches[patch];
  double best = std::numeric_limits<double>::max();
  double found[2] = {0, 0};
  for (Index f = p.first_face; f < p.first_face + p.n_faces; ++f) {
    if (g.owner[f] >= g.n_owned_cells)
      continue;
    const double d = std::abs(g.face_centre[f].x() - station);
    if (d >= best)
      continue;
    best = d;
    const Index c = g.owner[f];
    const Vec3 n = g.area[f] / g.area_magnitude[f];
    const Vec3 u = solver.velocity(c);
    const Vec3 tangential = u - u.dot(n) * n;
    const Real dn = std::abs((g.face_centre[f] - g.cell_centre[c]).dot(n));
    // Signed along +x: separated flow gives a negative C_f.
    const Real ut = tangential.norm() * (tangential.x() < 0 ? -1.0 : 1.0);
    // A wall function's shear is in the face's eddy viscosity.
    const std::vector<Real>& nut = solver.face_eddy_viscosity();
    const Real nu_wall = nu + (nut.empty() ? 0.0 : nut[f]);
    found[0] = nu_wall * ut / dn;
    found[1] = dn;
  }
  struct {
    double distance;
    int rank;
  } mine{best, comm.rank()}, winner{};
  MPI_Allreduce(&mine, &winner, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm.raw());
  MPI_Bcast(found, 2, MPI_DOUBLE, winner.rank, comm.raw());
  shear = found[0];
  y = found[1];
}

}  // namespace

Real skin_friction_at(const PimpleSolver& solver, Index patch, Real station, Real nu, Real speed,
                      const Communicator& comm) {
  Real shear, y;
  wall_shear_at(solver, patch, station, nu, comm, shear, y);
  return 2 * shear / (speed * speed);
}

Real wall_y_plus_at(const PimpleSolver& solver, Index patch, Real station, Real nu,
                    const Communicator& comm) {
  Real shear, y;
  wall_shear_at(solver, patch, station, nu, comm, shear, y);
  return y * std::sqrt(std::abs(shear)) / nu;
}

Real plate_drag_coefficient(const PimpleSolver& solver, Index patch, Real density, Real speed,
                            Real length, Real span) {
  Vec3 pressure, viscous;
  solver.patch_force(patch, pressure, viscous);
  return viscous.x() / (0.5 * density * speed * speed * length * span);
}

}  // namespace oversea
