#include "fv/FringeBalance.hpp"

#include <cmath>

namespace oversea {

Real ZoneMassBalance::relative_imbalance() const {
  return fringe_total > 0 ? std::abs(fringe_net) / fringe_total : 0.0;
}

std::vector<ZoneMassBalance> fringe_mass_balance(const Communicator& comm, const FvGeometry& g,
                                                 const OversetRows& rows,
                                                 const std::vector<Real>& flux) {
  if (rows.role.empty())
    return {};
  const auto n_zones = static_cast<std::size_t>(rows.n_zones);
  std::vector<double> sums(2 * n_zones, 0.0);
  for (Index f = 0; f < g.n_internal_faces; ++f) {
    const Index o = g.owner[f], nb = g.neighbour[f];
    const bool field_o = rows.is_field(o), field_nb = rows.is_field(nb);
    if (field_o == field_nb)
      continue;
    // Each face is counted once, by the rank that owns its field cell.
    const Index cell = field_o ? o : nb;
    if (cell >= g.n_owned_cells)
      continue;
    const std::size_t z = rows.zone.empty() ? 0 : static_cast<std::size_t>(rows.zone[cell]);
    sums[2 * z] += field_o ? flux[f] : -flux[f];
    sums[2 * z + 1] += std::abs(flux[f]);
  }
  std::vector<ZoneMassBalance> balance(n_zones);
  for (std::size_t z = 0; z < n_zones; ++z) {
    balance[z].fringe_net = comm.sum(sums[2 * z]);
    balance[z].fringe_total = comm.sum(sums[2 * z + 1]);
  }
  return balance;
}

}  // namespace oversea
