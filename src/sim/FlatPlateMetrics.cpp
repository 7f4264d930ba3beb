#include "sim/FlatPlateMetrics.hpp"

#include <cmath>
#include <limits>

namespace oversea {

Real skin_friction_at(const PimpleSolver& solver, Index patch, Real station, Real nu, Real speed,
                      const Communicator& comm) {
  const FvGeometry& g = solver.geometry();
  const Patch& p = g.patches[patch];
  double best = std::numeric_limits<double>::max();
  Real cf = 0;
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
    cf = 2 * nu * ut / (dn * speed * speed);
  }
  struct {
    double distance;
    int rank;
  } mine{best, comm.rank()}, winner{};
  MPI_Allreduce(&mine, &winner, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm.raw());
  double v = cf;
  MPI_Bcast(&v, 1, MPI_DOUBLE, winner.rank, comm.raw());
  return v;
}

Real plate_drag_coefficient(const PimpleSolver& solver, Index patch, Real density, Real speed,
                            Real length, Real span) {
  Vec3 pressure, viscous;
  solver.patch_force(patch, pressure, viscous);
  return viscous.x() / (0.5 * density * speed * speed * length * span);
}

}  // namespace oversea
