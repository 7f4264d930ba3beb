#include "sim/GhiaComparison.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/Error.hpp"
#include "core/Json.hpp"
#include "sim/FieldSampling.hpp"

namespace oversea {

GhiaComparison compare_with_ghia(const PimpleSolver& solver, const std::filesystem::path& data_file,
                                 int reynolds, const Communicator& comm) {
  std::ifstream in(data_file);
  if (!in)
    throw InputError("cannot read Ghia reference data '" + data_file.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  const Json data = Json::parse(text.str(), data_file.string());
  const std::string key = "Re" + std::to_string(reynolds);

  const FvGeometry& g = solver.geometry();
  double z_lo = std::numeric_limits<double>::max(), z_hi = -z_lo;
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    z_lo = std::min(z_lo, g.cell_centre[c].z());
    z_hi = std::max(z_hi, g.cell_centre[c].z());
  }
  const double z = 0.5 * (comm.min(z_lo) + comm.max(z_hi));
  const VelocitySampler sample(solver, comm);

  GhiaComparison result;
  const Json& u_line = data.at("u_vertical_centreline");
  const auto& ys = u_line.at("y").array_items();
  const auto& us = u_line.at(key).array_items();
  for (std::size_t k = 0; k < ys.size(); ++k) {
    const double y = ys[k].number();
    if (y <= 0.0 || y >= 1.0)
      continue;
    const double u = sample(Vec3(0.5, y, z)).x();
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
    const double v = sample(Vec3(x, 0.5, z)).y();
    result.max_abs_error_v = std::max(result.max_abs_error_v, std::abs(v - vs[k].number()));
    ++result.n_points;
  }
  return result;
}

}  // namespace oversea
