#include "sim/GhiaComparison.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/Error.hpp"
#include "core/Json.hpp"
#include "fv/Gradient.hpp"

namespace oversea {
namespace {

// Value of component `i` of the velocity at x: the nearest owned cell's
// linear reconstruction, taken from whichever rank holds the nearest cell.
double sample(const PimpleSolver& solver, const std::vector<std::vector<Vec3>>& grads, int i,
              const Vec3& x, const Communicator& comm) {
  const FvGeometry& g = solver.geometry();
  double best = std::numeric_limits<double>::max();
  Index cell = -1;
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    const double d = (g.cell_centre[c] - x).squaredNorm();
    if (d < best)
      best = d, cell = c;
  }
  struct {
    double distance;
    int rank;
  } mine{best, comm.rank()}, winner{};
  MPI_Allreduce(&mine, &winner, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm.raw());
  double value = 0;
  if (winner.rank == comm.rank() && cell >= 0) {
    value = solver.state().velocity[i].cells[cell] + grads[i][cell].dot(x - g.cell_centre[cell]);
  }
  MPI_Bcast(&value, 1, MPI_DOUBLE, winner.rank, comm.raw());
  return value;
}

}  // namespace

GhiaComparison compare_with_ghia(const PimpleSolver& solver, const LocalMesh&,
                                 const std::filesystem::path& data_file, int reynolds,
                                 const Communicator& comm) {
  std::ifstream in(data_file);
  if (!in)
    throw InputError("cannot read Ghia reference data '" + data_file.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  const Json data = Json::parse(text.str(), data_file.string());
  const std::string key = "Re" + std::to_string(reynolds);

  const FvGeometry& g = solver.geometry();
  const LeastSquaresWeights ls = make_least_squares_weights(g);
  std::vector<std::vector<Vec3>> grads;
  double z_lo = std::numeric_limits<double>::max(), z_hi = -z_lo;
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    z_lo = std::min(z_lo, g.cell_centre[c].z());
    z_hi = std::max(z_hi, g.cell_centre[c].z());
  }
  const double z = 0.5 * (comm.min(z_lo) + comm.max(z_hi));
  for (int i = 0; i < 3; ++i) {
    grads.push_back(gradient(g, solver.state().velocity[i], GradientScheme::least_squares, ls));
  }

  GhiaComparison result;
  const Json& u_line = data.at("u_vertical_centreline");
  const auto& ys = u_line.at("y").array_items();
  const auto& us = u_line.at(key).array_items();
  for (std::size_t k = 0; k < ys.size(); ++k) {
    const double y = ys[k].number();
    if (y <= 0.0 || y >= 1.0)
      continue;
    const double u = sample(solver, grads, 0, Vec3(0.5, y, z), comm);
    result.max_abs_error_u = std::max(result.max_abs_error_u, std::abs(u - us[k].number()));
    ++result.n_points;
  }
  const Json& v_line = data.at("v_horizontal_centreline");
  const auto& xs = v_line.at("x").array_items();
  const auto& vs = v_line.at(key).array_items();
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const double x = xs[k].number();
    if (x <= 0.0 || x >= 1.0)
      continue;
    const double v = sample(solver, grads, 1, Vec3(x, 0.5, z), comm);
    result.max_abs_error_v = std::max(result.max_abs_error_v, std::abs(v - vs[k].number()));
    ++result.n_points;
  }
  return result;
}

}  // namespace oversea
