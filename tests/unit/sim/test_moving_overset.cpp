// Moving overset grids on ranks that keep their t = 0 cells: the ghosts
// found from the motions hold every donor the assembly picks at any time of
// the run, and without them some donor is missing (so the check can fail).
#include "sim/MovingOverset.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "assembly/Assemble.hpp"
#include "core/CaseFile.hpp"
#include "sim/CaseAssembly.hpp"

namespace oversea {
namespace {

// A background and a patch that travels 3 m to the right and back, turning.
constexpr const char* k_case = R"(grids:
  - name: background
    generator: {type: cartesian-box, min: [-5, -3, -0.05], max: [5, 3, 0.05], cells: [40, 24, 1],
                two_d: true}
    patches:
      x_min: {type: far-field}
      x_max: {type: far-field}
      y_min: {type: far-field}
      y_max: {type: far-field}
  - name: patch
    generator: {type: cartesian-box, min: [-1, -1, -0.05], max: [1, 1, 0.05], cells: [12, 12, 1],
                two_d: true}
    transform: {translation: [-1, 0, 0]}
    patches:
      x_min: {type: overset}
      x_max: {type: overset}
      y_min: {type: overset}
      y_max: {type: overset}
    motion: {type: harmonic, amplitude: [2.5, 0.5, 0], frequency: 0.25, rotation_axis: [0, 0, 1],
             rotation_amplitude_deg: 40}
)";

struct Fixture {
  std::vector<ComponentGrid> grids;
  std::unique_ptr<CaseAssembly> assembly;
  CompositeGrid composite;
  std::vector<const GridMotion*> motions;
  Fixture() {
    const CaseDocument doc = CaseDocument::parse(k_case, "case.yaml");
    grids = read_component_grids(doc.root());
    std::ostringstream sink;
    Log log(sink);
    assembly = assemble_case(grids, {}, log);
    composite = combine_grids(grids);
    for (const ComponentGrid& g : grids)
      motions.push_back(g.motion ? &*g.motion : nullptr);
  }
  // The assembly with the grids where their motions have them at t.
  OversetConnectivity at(Real t) const {
    std::vector<OversetGrid> d = assembly->descriptors;
    for (std::size_t g = 0; g < d.size(); ++g) {
      if (motions[g])
        d[g].transform = motions[g]->displacement(t) * d[g].transform;
    }
    return assemble(d, {});
  }
};

TEST(MovingOverset, OverlapGhostsHoldEveryDonorOfTheRun) {
  const Fixture f;
  const int n_ranks = 3;
  const Real end = 4.0, dt = 0.1;
  const auto cell_rank = composite_cell_ranks(f.composite, n_ranks);
  const auto ghosts = overlap_ghosts(f.composite, cell_rank, n_ranks, f.motions, end, dt, 2);
  bool some_missing_without = false;
  for (int rank = 0; rank < n_ranks; ++rank) {
    EXPECT_FALSE(ghosts[rank].empty());
    const LocalMesh with =
        partition_composite(f.composite, f.assembly->connectivity, n_ranks, rank, ghosts);
    const LocalMesh without =
        partition_composite(f.composite, f.assembly->connectivity, n_ranks, rank);
    for (Real t = 0; t <= end + 1e-9; t += 0.35) {  // between the samples too
      const OversetConnectivity c = f.at(t);
      EXPECT_NO_THROW(overset_rows(c, f.composite.cell_offset, with))
          << "rank " << rank << " t " << t;
      try {
        overset_rows(c, f.composite.cell_offset, without);
      } catch (const std::logic_error&) {
        some_missing_without = true;
      }
    }
  }
  EXPECT_TRUE(some_missing_without);
}

TEST(MovingOverset, FixedGridsNeedNoMoreGhosts) {
  const Fixture f;
  const std::vector<const GridMotion*> none(f.motions.size(), nullptr);
  const auto cell_rank = composite_cell_ranks(f.composite, 2);
  for (const auto& list : overlap_ghosts(f.composite, cell_rank, 2, none, 4.0, 0.1, 2))
    EXPECT_TRUE(list.empty());
  EXPECT_THROW(overlap_ghosts(f.composite, cell_rank, 2, {nullptr}, 4.0, 0.1, 2), std::logic_error);
}

TEST(MovingOverset, ReassemblyFollowsTheMotionAndFindsUncoveredCells) {
  const Fixture f;
  const LocalMesh local = partition_composite(f.composite, f.assembly->connectivity, 1, 0);
  const OversetRows start = overset_rows(f.assembly->connectivity, f.composite.cell_offset, local);
  MovingOverset mover(f.assembly->descriptors, f.assembly->connectivity, f.composite.cell_offset,
                      f.motions, {}, local, start.zone);
  // The patch's points where the motion has them: 3 sin(π/2) = 3 m along x at t = 1 s.
  const std::vector<Vec3> at0 = mover.points_at(0.0), at1 = mover.points_at(1.0);
  Vec3 shift_patch = Vec3::Zero(), shift_background = Vec3::Zero();
  for (Index p = 0; p < local.topology.n_points(); ++p) {
    const Vec3 d = at1[p] - at0[p];
    (d.norm() > 0 ? shift_patch : shift_background) += d;
  }
  EXPECT_EQ(shift_background.norm(), 0.0);
  EXPECT_GT(shift_patch.x(), 0.0);
  // Re-assembled where the patch is at t = 0.25 s, 1.15 m on (geometry as
  // the solver would have it there): the same counts as a fresh assembly;
  // holes the patch left that are field cells now and still under it (more
  // than the fringe's depth behind its holes) each have a stencil.
  const Real t = 0.25;
  FvGeometry g = make_fv_geometry(local);
  move_zone_rigidly(g, start.zone, 1, f.motions[1]->displacement(t));
  const OversetUpdate u = mover.reassemble(t, g, start);
  const OversetConnectivity fresh = f.at(t);
  EXPECT_EQ(u.receptors, fresh.n_receptors());
  EXPECT_EQ(u.orphans, 0);
  Index uncovered_field = 0;
  for (Index c = 0; c < local.topology.n_owned_cells; ++c)
    uncovered_field += start.role[c] == OversetRole::hole && u.rows.role[c] == OversetRole::field;
  EXPECT_GT(u.uncovered.receptors.size(), 0u);
  EXPECT_LE(static_cast<Index>(u.uncovered.receptors.size()), uncovered_field);
  for (std::size_t i = 0; i < u.uncovered.receptors.size(); ++i) {
    Real sum = 0;
    Vec3 x = Vec3::Zero();
    for (Index k = u.uncovered.donor_offsets[i]; k < u.uncovered.donor_offsets[i + 1]; ++k) {
      sum += u.uncovered.weights[k];
      x += u.uncovered.weights[k] * g.cell_centre[u.uncovered.donors[k]];
      EXPECT_EQ(u.rows.zone[u.uncovered.donors[k]], 1);  // the patch's cells
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    // Linear weights reproduce the position of the cell they fill.
    EXPECT_NEAR((x - g.cell_centre[u.uncovered.receptors[i]]).norm(), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace oversea
