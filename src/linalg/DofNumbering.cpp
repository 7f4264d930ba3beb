#include "linalg/DofNumbering.hpp"

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/Error.hpp"
#include "mesh/HaloExchange.hpp"

namespace oversea {

DofNumbering::DofNumbering(const Communicator& comm, const std::vector<const LocalMesh*>& grids) {
  m_stacked_offset.assign(1, 0);
  m_row_offset.assign(1, 0);
  std::int64_t owned = 0;
  for (const LocalMesh* grid : grids) {
    const MeshTopology& t = grid->topology;
    m_stacked_offset.push_back(m_stacked_offset.back() + t.n_cells());
    owned += t.n_owned_cells;
    m_row_offset.push_back(static_cast<PetscInt>(owned));
  }
  // 64-bit counts, so an overflow of a 32-bit PetscInt is caught, not wrapped.
  std::int64_t first = 0;
  MPI_Exscan(&owned, &first, 1, MPI_INT64_T, MPI_SUM, comm.raw());
  if (comm.rank() == 0)
    first = 0;  // MPI_Exscan leaves rank 0's result undefined
  const std::int64_t total = comm.sum(owned);
  if (total > std::numeric_limits<PetscInt>::max()) {
    throw InputError("the grids have " + std::to_string(total) +
                     " cells in total, more than this PETSc build's index type allows (" +
                     std::to_string(std::numeric_limits<PetscInt>::max()) +
                     "); a PETSc with 64-bit indices is needed");
  }
  m_first = static_cast<PetscInt>(first);
  m_n_global = static_cast<PetscInt>(total);

  m_global.assign(static_cast<std::size_t>(m_stacked_offset.back()), -1);
  // Ghost indices travel as doubles through the ordinary halo exchange: exact
  // for any index below 2^53, far beyond a 32- or 64-bit PETSc's cell counts here.
  std::vector<Real> field;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const MeshTopology& t = grids[g]->topology;
    field.assign(static_cast<std::size_t>(t.n_cells()), -1.0);
    const PetscInt start = m_first + m_row_offset[g];
    for (Index c = 0; c < t.n_owned_cells; ++c)
      field[c] = static_cast<Real>(start + c);
    exchange_halo(comm, grids[g]->halo, field);
    for (Index c = 0; c < t.n_cells(); ++c) {
      // A ghost the halo plan does not deliver would silently couple to row -1.
      if (field[c] < 0)
        throw std::logic_error("DofNumbering: ghost cell " + std::to_string(c) + " of grid " +
                               std::to_string(g) + " is not received by the halo plan");
      m_global[m_stacked_offset[g] + c] = static_cast<PetscInt>(field[c]);
    }
  }
}

std::span<const PetscInt> DofNumbering::globals(int grid) const {
  return std::span<const PetscInt>(m_global).subspan(
      static_cast<std::size_t>(m_stacked_offset[grid]), static_cast<std::size_t>(n_cells(grid)));
}

}  // namespace oversea
