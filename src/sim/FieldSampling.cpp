#include "sim/FieldSampling.hpp"

#include <limits>

#include "fv/Gradient.hpp"

namespace oversea {

VelocitySampler::VelocitySampler(const PimpleSolver& solver, const Communicator& comm)
    : m_solver(solver), m_comm(comm) {
  const FvGeometry& g = solver.geometry();
  const LeastSquaresWeights ls = make_least_squares_weights(g);
  for (int i = 0; i < 3; ++i) {
    m_gradients[i] = gradient(g, solver.state().velocity[i], GradientScheme::least_squares, ls);
  }
}

Vec3 VelocitySampler::operator()(const Vec3& x) const {
  const FvGeometry& g = m_solver.geometry();
  double best = std::numeric_limits<double>::max();
  Index cell = -1;
  // On overset grids only cells the flow equations solve count: holes keep
  // stale values and receptors' gradients reach into holes. Where two grids
  // both solve (a wide overlap), the one that resolves the point does.
  const OversetRows& overset = m_solver.overset();
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    if (!overset.is_best_field(c))
      continue;
    const double d = (g.cell_centre[c] - x).squaredNorm();
    if (d < best)
      best = d, cell = c;
  }
  struct {
    double distance;
    int rank;
  } mine{best, m_comm.rank()}, winner{};
  MPI_Allreduce(&mine, &winner, 1, MPI_DOUBLE_INT, MPI_MINLOC, m_comm.raw());
  double value[3] = {0, 0, 0};
  if (winner.rank == m_comm.rank() && cell >= 0) {
    for (int i = 0; i < 3; ++i) {
      value[i] = m_solver.state().velocity[i].cells[cell] +
                 m_gradients[i][cell].dot(x - g.cell_centre[cell]);
    }
  }
  MPI_Bcast(value, 3, MPI_DOUBLE, winner.rank, m_comm.raw());
  return {value[0], value[1], value[2]};
}

}  // namespace oversea
