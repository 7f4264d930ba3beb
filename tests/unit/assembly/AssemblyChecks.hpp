#pragma once
// Checks every assembly test applies: weights, exactness, donors, fringes.

#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "assembly/OversetConnectivity.hpp"
#include "assembly/OversetGrid.hpp"

namespace oversea::test {

/// Inertial centre of a cell.
inline Vec3 centre_of(const std::vector<OversetGrid>& grids, const CellRef& c) {
  const OversetGrid& g = grids[c.grid];
  return g.transform.apply_to_point(g.geometry->cell_centre[c.cell]);
}

/// Every receptor's weights sum to 1; linear ones reproduce `f` at the
/// receptor centre to `tolerance`, inverse-distance ones reproduce a constant;
/// every donor is a field cell of another grid (unless `field_donors` is false).
inline void expect_valid_stencils(const std::vector<OversetGrid>& grids,
                                  const OversetConnectivity& conn,
                                  const std::function<Real(const Vec3&)>& f, Real tolerance,
                                  bool field_donors = true) {
  ASSERT_EQ(conn.donor_offsets.size(), conn.receptors.size() + 1);
  ASSERT_EQ(conn.weights.size(), conn.donors.size());
  for (Index r = 0; r < conn.n_receptors(); ++r) {
    const CellRef rc = conn.receptors[r];
    ASSERT_EQ(conn.status[rc.grid][rc.cell], CellStatus::receptor);
    EXPECT_EQ(conn.receptor_index[rc.grid][rc.cell], r);
    Real sum = 0, value = 0;
    for (Index k = conn.donor_offsets[r]; k < conn.donor_offsets[r + 1]; ++k) {
      const CellRef d = conn.donors[k];
      EXPECT_NE(d.grid, rc.grid);
      if (field_donors || k == conn.donor_offsets[r]) {
        EXPECT_EQ(conn.status[d.grid][d.cell],
                  field_donors ? CellStatus::field : conn.status[d.grid][d.cell]);
      }
      EXPECT_TRUE(conn.status[d.grid][d.cell] == CellStatus::field ||
                  (!field_donors && conn.status[d.grid][d.cell] == CellStatus::receptor))
          << "receptor " << rc.grid << ":" << rc.cell << " donor " << d.grid << ":" << d.cell;
      sum += conn.weights[k];
      value += conn.weights[k] * f(centre_of(grids, d));
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    if (conn.methods[r] == InterpolationMethod::linear) {
      EXPECT_NEAR(value, f(centre_of(grids, rc)), tolerance) << "receptor " << rc.cell;
    }
  }
}

/// No field cell has a hole or orphan within `layers` face layers (the fringe
/// is deep enough for the stencil).
inline void expect_fringe_depth(const OversetGrid& grid, const std::vector<CellStatus>& status,
                                int layers) {
  const MeshTopology& t = *grid.topology;
  const Index n = t.n_cells();
  std::vector<int> depth(n, -1);
  std::vector<Index> front;
  for (Index c = 0; c < n; ++c)
    if (status[c] == CellStatus::field) {
      depth[c] = 0;
      front.push_back(c);
    }
  for (int l = 1; l <= layers; ++l) {
    std::vector<Index> next;
    for (Index c : front)
      for (Index nb : grid.locator->neighbours(c))
        if (depth[nb] < 0) {
          depth[nb] = l;
          next.push_back(nb);
        }
    front.swap(next);
  }
  Index bad = 0;
  for (Index c = 0; c < n; ++c)
    if (depth[c] > 0 && status[c] != CellStatus::receptor && status[c] != CellStatus::field)
      ++bad;
  EXPECT_EQ(bad, 0) << "grid '" << grid.name << "': holes within " << layers
                    << " layers of field cells (body holes excepted only if adjacent cells are "
                       "receptors)";
}

}  // namespace oversea::test
