// SstModel on moving grids: cells a moving body uncovers (holes that become
// receptors or field cells) take k, ω and ν_t from their donors at every
// time level before any system sees them, and stay positive when the
// interpolation extrapolates, while the cells that were not holes keep
// their values; cells that turn take their gradient weights with them; and
// the wall law sees the velocity relative to a moving wall.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/BinaryStream.hpp"
#include "core/Communicator.hpp"
#include "fv/FvGeometry.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/RigidTransform.hpp"
#include "support/HexBox.hpp"
#include "support/OneRankMesh.hpp"
#include "turbulence/SstModel.hpp"

namespace oversea {
namespace {

LocalMesh row_of_cells() {
  const MeshTopology t =
      test::hex_box(test::linspace(0, 4, 4), test::linspace(0, 1, 1), test::linspace(0, 1, 1));
  return test::one_rank_mesh(t);
}

// The nine levels SstModel::write_checkpoint writes, by name.
struct Levels {
  std::array<std::vector<Real>, 9> v;  // k, k⁰, k⁻¹, ω, ω⁰, ω⁻¹, ν_t, F1, face ν_t
};

Levels levels_of(const SstModel& model) {
  BinaryWriter out;
  model.write_checkpoint(out);
  BinaryReader in(out.bytes(), "test");
  in.expect_tag("sst-v1");
  in.value<Real>();
  Levels l;
  for (std::vector<Real>& v : l.v)
    v = in.vector<Real>();
  return l;
}

void set_levels(SstModel& model, const Levels& l) {
  BinaryWriter out;
  out.tag("sst-v1");
  out.value(Real{0});
  for (const std::vector<Real>& v : l.v)
    out.vector(v);
  BinaryReader in(out.bytes(), "test");
  model.read_checkpoint(in);
}

// One receptor row: cell r from donors d with weights w.
OversetRows receptor(std::vector<OversetRole> role, Index r, std::vector<Index> d,
                     std::vector<Real> w) {
  OversetRows rows;
  rows.role = std::move(role);
  rows.receptors = {r};
  rows.donors = std::move(d);
  rows.weights = std::move(w);
  rows.donor_offsets = {0, static_cast<Index>(rows.donors.size())};
  return rows;
}

TEST(SstReconnect, RevivedCellsTakeTheirDonorsValuesAtEveryLevel) {
  const LocalMesh mesh = row_of_cells();
  const FvGeometry g = make_fv_geometry(mesh);
  const Communicator comm;
  SstOptions o;
  o.nu = 1e-5;
  o.inflow_k = 1e-2;
  o.inflow_omega = 10;
  SstModel model(
      comm, mesh, g, o,
      std::vector<TurbulenceBoundary>(g.patches.size(), TurbulenceBoundary::zero_gradient),
      std::vector<Real>(g.n_cells, 1e3),
      [](const FaceMatrix&, std::vector<Real>&, bool) { return 0; });
  ASSERT_EQ(g.n_cells, 4);
  // Each level its own values, cell by cell; cell 1 a hole (stale values).
  Levels l = levels_of(model);
  for (std::size_t level = 0; level < 8; ++level)
    for (Index c = 0; c < 4; ++c)
      l.v[level][c] = (1.0 + static_cast<Real>(level)) * (1.0 + static_cast<Real>(c)) * 1e-3;
  set_levels(model, l);
  using R = OversetRole;
  const std::vector<R> before = {R::field, R::hole, R::field, R::field};

  // Cell 1 becomes a receptor of cells 0 and 2; cell 3 stays as it was.
  const OversetRows rows =
      receptor({R::field, R::receptor, R::field, R::field}, 1, {0, 2}, {0.25, 0.75});
  EXPECT_EQ(model.reconnect(g, before, rows, OversetRows{}), 1);
  const Levels after = levels_of(model);
  for (std::size_t level = 0; level < 8; ++level) {
    const std::vector<Real>& x = l.v[level];
    EXPECT_DOUBLE_EQ(after.v[level][1], 0.25 * x[0] + 0.75 * x[2]) << "level " << level;
    EXPECT_EQ(after.v[level][0], x[0]);
    EXPECT_EQ(after.v[level][3], x[3]);
  }
  EXPECT_DOUBLE_EQ(model.k().cells[1], 0.25 * l.v[0][0] + 0.75 * l.v[0][2]);

  // Uncovered straight into the field, from an extrapolating stencil whose
  // values would be negative: floored, never zero or below.
  set_levels(model, l);
  OversetRows field;
  field.role = {R::field, R::field, R::field, R::field};
  const OversetRows uncovered = receptor({}, 1, {0, 2}, {2.0, -1.0});
  EXPECT_EQ(model.reconnect(g, before, field, uncovered), 1);
  const Levels floored = levels_of(model);
  for (std::size_t level = 0; level < 6; ++level) {
    // 2 x0 − x2 < 0: the floor, 1e-10 of the free stream's k or ω.
    const Real floor = 1e-10 * (level < 3 ? o.inflow_k : o.inflow_omega);
    EXPECT_DOUBLE_EQ(floored.v[level][1], floor) << "level " << level;
  }
  EXPECT_GT(model.k().cells[1], 0.0);
  EXPECT_GT(model.omega().cells[1], 0.0);
}

// F1 after one solve from k and ω that grow along (1, 1, 0), steeply
// enough that the cross-diffusion limit (its ∇k·∇ω) sets F1, on a box of
// flat, sheared cells turned by 30 degrees about z: by a model that saw the box
// turn (`move`), or one built on the turned box.
std::vector<Real> blending_after_turn(bool moved, bool turned) {
  // Sheared cells: their least-squares matrices are not isotropic, so
  // turning the cells changes them.
  const MeshTopology t = test::hex_box(
      test::linspace(0, 1, 6), test::linspace(0, 0.3, 6), test::linspace(0, 0.1, 1),
      [](const Vec3& x, int, int, int) { return Vec3(x.x() + 2 * x.y(), x.y(), x.z()); });
  const RigidTransform turn = RigidTransform::from_euler(std::numbers::pi / 6, 0, 0, Vec3::Zero());
  const MeshGeometry reference = compute_geometry(t);
  const std::vector<int> ranks(t.n_cells(), 0);
  const LocalMesh mesh =
      extract_local_mesh(t, moved ? reference : transform_geometry(reference, turn), ranks, 0);
  FvGeometry g = make_fv_geometry(mesh);
  const Communicator comm;
  SstOptions o;
  o.nu = 1e-5;
  o.inflow_k = 1;
  o.inflow_omega = 1;
  const std::vector<Real> d(g.n_cells, 1.0);
  SstModel model(
      comm, mesh, g, o,
      std::vector<TurbulenceBoundary>(g.patches.size(), TurbulenceBoundary::zero_gradient), d,
      [](const FaceMatrix&, std::vector<Real>&, bool) { return 0; });
  if (moved) {
    move_zone_rigidly(g, std::vector<std::int32_t>(g.n_cells, 0), 0, turn);
    model.move(g, d, turned);
  }
  Levels l = levels_of(model);
  for (Index c = 0; c < g.n_cells; ++c) {
    const Real s = (g.cell_centre[c].x() + g.cell_centre[c].y()) / std::sqrt(2.0);
    for (std::size_t level = 0; level < 3; ++level) {
      l.v[level][c] = 0.5 + 5 * s;
      l.v[level + 3][c] = 2 + 10 * s;
    }
  }
  set_levels(model, l);
  std::array<ScalarField, 3> velocity;
  for (ScalarField& u : velocity)
    u = ScalarField::uniform(g, 0.0);
  model.solve(g, velocity, std::vector<Real>(g.n_faces, 0.0), OversetRows{}, 1.0, 0.1,
              TimeScheme::euler, true, true);
  return model.blending();
}

TEST(SstMove, TurnedCellsTakeTheirGradientWeightsWithThem) {
  const std::vector<Real> built = blending_after_turn(false, false);
  const std::vector<Real> moved = blending_after_turn(true, true);
  const std::vector<Real> stale = blending_after_turn(true, false);
  Real worst = 0, stale_worst = 0;
  for (std::size_t c = 0; c < built.size(); ++c) {
    EXPECT_NEAR(moved[c], built[c], 1e-9) << "cell " << c;
    worst = std::max(worst, std::abs(moved[c] - built[c]));
    stale_worst = std::max(stale_worst, std::abs(stale[c] - built[c]));
  }
  for (std::size_t c = 0; c < 6; ++c)
    // The weights of the unturned cells give other gradients (the test can tell).
    EXPECT_GT(stale_worst, 1e3 * std::max(worst, 1e-12));
}

// Friction velocity of the y_min wall faces of a box of cells under the
// automatic wall treatment, with every cell at `fluid` and the wall at `wall`.
std::vector<Real> friction_velocity(const Vec3& fluid, const Vec3& wall) {
  const MeshTopology t =
      test::hex_box(test::linspace(0, 1, 4), test::linspace(0, 0.2, 2), test::linspace(0, 0.1, 1));
  const LocalMesh mesh = test::one_rank_mesh(t);
  const FvGeometry g = make_fv_geometry(mesh);
  const Index y_min = mesh.topology.find_patch("y_min");
  std::vector<TurbulenceBoundary> kinds(g.patches.size(), TurbulenceBoundary::zero_gradient);
  kinds[y_min] = TurbulenceBoundary::wall;
  SstOptions o;
  o.nu = 1e-5;
  o.inflow_k = 1e-4;
  o.inflow_omega = 1;
  o.automatic_wall_treatment = true;
  const Communicator comm;
  SstModel model(comm, mesh, g, o, kinds, std::vector<Real>(g.n_cells, 0.05),
                 [](const FaceMatrix&, std::vector<Real>&, bool) { return 0; });
  std::array<ScalarField, 3> velocity;
  for (int i = 0; i < 3; ++i) {
    velocity[i] = ScalarField::uniform(g, fluid[i]);
    const Patch& p = g.patches[y_min];
    for (Index f = p.first_face; f < p.first_face + p.n_faces; ++f)
      velocity[i].boundary[g.boundary_index(f)] = wall[i];
  }
  model.solve(g, velocity, std::vector<Real>(g.n_faces, 0.0), OversetRows{}, 1.0, 0.1,
              TimeScheme::euler, true, true);
  const Patch& p = g.patches[y_min];
  return {model.friction_velocity().begin() + p.first_face,
          model.friction_velocity().begin() + p.first_face + p.n_faces};
}

TEST(SstMovingWall, TheWallLawSeesTheVelocityRelativeToTheWall) {
  // The fluid moving with the wall: no shear. The wall moving through
  // fluid at rest: the shear of the fluid streaming past a fixed wall.
  const std::vector<Real> along = friction_velocity(Vec3(2, 0, 0), Vec3(2, 0, 0));
  const std::vector<Real> through = friction_velocity(Vec3::Zero(), Vec3(-2, 0, 0));
  const std::vector<Real> fixed = friction_velocity(Vec3(2, 0, 0), Vec3::Zero());
  ASSERT_EQ(along.size(), 4u);
  for (std::size_t f = 0; f < along.size(); ++f) {
    EXPECT_EQ(along[f], 0.0);
    EXPECT_GT(fixed[f], 0.01);
    EXPECT_DOUBLE_EQ(through[f], fixed[f]);
  }
}

}  // namespace
}  // namespace oversea
