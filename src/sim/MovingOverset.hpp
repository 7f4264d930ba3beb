#pragma once
// Overset grids that move (issue 5): within the composite mesh of an
// overset case, the cells of each grid with a prescribed motion move
// rigidly every step, the grids are assembled again where they now are
// (hole cutting, fringes, donors, with the last connectivity as search
// hints), and the rows of the flow systems follow. Cells a moving body
// uncovers (holes that become field or receptor cells) are given values
// from donors before they enter the systems (PimpleSolver::reconnect).
//
// In parallel the partition stays as it was at t = 0, so a moving grid's
// cells come to lie over other ranks' cells: every cell that can donate to a
// rank's cells at some time of the run is made a ghost of that rank at the
// start (overlap_ghosts), found from the motions over the whole run.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "assembly/AssemblyOptions.hpp"
#include "assembly/OversetConnectivity.hpp"
#include "assembly/OversetGrid.hpp"
#include "core/BinaryStream.hpp"
#include "fv/FvGeometry.hpp"
#include "fv/OversetRows.hpp"
#include "mesh/Partition.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/GridMotion.hpp"
#include "sim/OversetSystem.hpp"

namespace oversea {

class PimpleSolver;

/// What one re-assembly gives the flow.
struct OversetUpdate {
  OversetRows rows;       ///< the new coupling of the local cells
  OversetRows uncovered;  ///< stencils of former holes that are now field cells
  Index orphans = 0;      ///< over all grids (every rank has the same)
  Index receptors = 0;    ///< over all grids
  double seconds = 0;     ///< wall time of the assembly on this rank
};

/// The cells each rank must hold as ghosts so that, wherever the motions
/// take the grids between t = 0 and `end_time` (sampled every `dt`), every
/// donor of its receptors and of its newly uncovered cells is at hand: the
/// cells of every other grid whose centres come within the box swept by the
/// rank's cells of a grid, with `layers` face layers around them (the
/// interpolation stencil). `motions[g]` is grid g's motion or null;
/// `cell_rank` as partition_composite makes it. A grid whose motion is a
/// free body's (type "free": not known in advance) may go anywhere: every
/// cell of the grids it can overlap is a ghost of the ranks holding its
/// cells, and the other way round. Collective-free.
std::vector<std::vector<Index>> overlap_ghosts(const CompositeGrid& composite,
                                               const std::vector<int>& cell_rank, int n_ranks,
                                               const std::vector<const GridMotion*>& motions,
                                               Real end_time, Real dt, int layers);

/// The moving grids of an overset case on one rank's part of the composite
/// mesh. Keeps the assembly descriptors (which point into the case's
/// component grids: those must outlive this).
class MovingOverset {
 public:
  /// `descriptors` as the case assembled them at t = 0 (placements at
  /// t = 0), `initial` that assembly, `motions[g]` grid g's motion or null,
  /// `local` this rank's part with `zone` (OversetRows::zone) of its cells.
  MovingOverset(std::vector<OversetGrid> descriptors, const OversetConnectivity& initial,
                std::vector<Index> cell_offset, std::vector<const GridMotion*> motions,
                const AssemblyOptions& options, const LocalMesh& local,
                const std::vector<std::int32_t>& zone);

  /// Moves the local cells of every moving grid from where its motion has
  /// them at `from` to where it has them at `to` (mesh-motion fluxes from
  /// the faces' swept volumes: PimpleSolver::move_rigidly).
  void move(PimpleSolver& solver, Real from, Real to) const;
  /// The same between two sets of displacements from t = 0 (one per grid;
  /// a free body's corrector moves its grids within a step).
  void move_between(PimpleSolver& solver, const std::vector<RigidTransform>& from,
                    const std::vector<RigidTransform>& to) const;
  /// Each grid's displacement from t = 0 at `time` (identity if it stays).
  std::vector<RigidTransform> displacements(Real time) const;
  /// Assembles the grids where the motions have them at `time`. `geometry`
  /// is the solver's (cells where they are now) and `previous` the coupling
  /// in force. Throws InputError when orphans exceed the limit (naming the
  /// grids and where), std::logic_error if a donor is not on this rank.
  OversetUpdate reassemble(Real time, const FvGeometry& geometry, const OversetRows& previous);
  /// The local mesh's points where the grids are at `time`.
  std::vector<Vec3> points_at(Real time) const;
  /// The same for given displacements.
  std::vector<Vec3> points_at(const std::vector<RigidTransform>& displacement) const;

  /// Writes what the next re-assembly reads of the last one (its donor
  /// search hints), for a checkpoint: with them a restart assembles exactly
  /// as the run that went on.
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote; InputError if it was written
  /// for other grids.
  void read_checkpoint(BinaryReader& in);

 private:
  std::vector<OversetGrid> m_descriptors;
  std::vector<RigidTransform> m_placement;  // t = 0
  OversetConnectivity m_connectivity;       // the last assembly
  std::vector<Index> m_cell_offset;
  std::vector<const GridMotion*> m_motions;
  AssemblyOptions m_options;
  const LocalMesh& m_local;
  std::vector<std::int32_t> m_point_zone;  // grid of each local point
  std::unordered_map<GlobalIndex, Index> m_local_of;
};

}  // namespace oversea
