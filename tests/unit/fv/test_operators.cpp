// FV kernels against fields whose discrete answers are known exactly:
// gradients of linear fields, the Laplacian of quadratics on uniform grids,
// conservation of convection, and the time terms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fv/Operators.hpp"
#include "mesh/MeshBuilder.hpp"
#include "mesh/Partition.hpp"
#include "support/HexBox.hpp"
#include "support/OneRankMesh.hpp"

namespace oversea {
namespace {

// nx×ny×nz box of hexahedra on [0,1]³ with optional random interior-point
// perturbation (a skewed grid with warped faces); `shear` maps the whole box
// affinely (planar faces, non-orthogonal cells).
LocalMesh box(int nx, int ny, int nz, Real jitter = 0.0, const Mat3& shear = Mat3::Identity()) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(-jitter, jitter);
  auto move = [&](const Vec3& x, int i, int j, int k) {
    Vec3 y = x;
    const bool interior = i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
    if (interior)
      y += Vec3(u(rng) / nx, u(rng) / ny, u(rng) / nz);
    return Vec3(shear * y);
  };
  const MeshTopology t = test::hex_box(test::linspace(0, 1, nx), test::linspace(0, 1, ny),
                                       test::linspace(0, 1, nz), move);
  const MeshGeometry g = compute_geometry(t);
  return extract_local_mesh(t, g, std::vector<int>(t.n_cells(), 0), 0);
}

// A small box bent sinusoidally (as cartesian-box `distortion`): curved
// grid lines that meet the walls at an angle.
LocalMesh bent_box() {
  auto bend = [](const Vec3& x, int, int, int) {
    const Real pi = 3.141592653589793;
    return Vec3(x.x() + 0.1 * std::sin(pi * x.x()) * std::sin(2 * pi * x.y()),
                x.y() + 0.1 * std::sin(pi * x.y()) * std::sin(2 * pi * x.x()), x.z());
  };
  return test::one_rank_mesh(test::hex_box(test::linspace(0, 1, 6), test::linspace(0, 1, 5),
                                           test::linspace(0, 1, 4), bend));
}

ScalarField field_of(const FvGeometry& g, const std::function<Real(const Vec3&)>& f, BcKind kind) {
  ScalarField phi = ScalarField::uniform(g, 0.0);
  for (Index c = 0; c < g.n_cells; ++c)
    phi.cells[c] = f(g.cell_centre[c]);
  for (std::size_t p = 0; p < g.patches.size(); ++p) {
    phi.bcs[p].kind = kind;
    for (Index k = 0; k < g.patches[p].n_faces; ++k) {
      phi.bcs[p].value[k] =
          kind == BcKind::fixed_value ? f(g.face_centre[g.patches[p].first_face + k]) : 0.0;
    }
  }
  update_boundary_values(g, phi);
  return phi;
}

TEST(Gradient, LeastSquaresIsExactForLinearFieldsOnSkewedGrids) {
  const LocalMesh mesh = box(6, 5, 4, 0.3);
  const FvGeometry g = make_fv_geometry(mesh);
  const Vec3 slope(0.7, -1.3, 2.1);
  const ScalarField phi = field_of(
      g, [&](const Vec3& x) { return 3.0 + slope.dot(x); }, BcKind::fixed_value);
  const auto ls = make_least_squares_weights(g);
  const auto grad = gradient(g, phi, GradientScheme::least_squares, ls);
  for (Index c = 0; c < g.n_owned_cells; ++c)
    EXPECT_LT((grad[c] - slope).norm(), 1e-10) << c;
}

TEST(Gradient, GreenGaussIsExactForLinearFieldsOnUniformGrids) {
  const LocalMesh mesh = box(6, 5, 4);
  const FvGeometry g = make_fv_geometry(mesh);
  const Vec3 slope(0.7, -1.3, 2.1);
  const ScalarField phi = field_of(
      g, [&](const Vec3& x) { return slope.dot(x); }, BcKind::fixed_value);
  const auto grad = gradient(g, phi, GradientScheme::green_gauss, make_least_squares_weights(g));
  for (Index c = 0; c < g.n_owned_cells; ++c)
    EXPECT_LT((grad[c] - slope).norm(), 1e-10) << c;
}

TEST(Gradient, LimiterKeepsFaceReconstructionWithinNeighbourBounds) {
  const LocalMesh mesh = box(8, 8, 1, 0.2);
  const FvGeometry g = make_fv_geometry(mesh);
  // A step: unlimited gradients overshoot at the jump.
  const ScalarField phi = field_of(
      g, [](const Vec3& x) { return x.x() < 0.5 ? 0.0 : 1.0; }, BcKind::fixed_gradient);
  auto grad = gradient(g, phi, GradientScheme::least_squares, make_least_squares_weights(g));
  limit_gradient(g, phi, grad);
  for (Index f = 0; f < g.n_internal_faces; ++f) {
    for (Index c : {g.owner[f], g.neighbour[f]}) {
      const Real value = phi.cells[c] + grad[c].dot(g.face_centre[f] - g.cell_centre[c]);
      EXPECT_GE(value, -1e-12);
      EXPECT_LE(value, 1.0 + 1e-12);
    }
  }
}

TEST(Operators, DiffusionOfQuadraticIsExactOnUniformGrid) {
  // −∇²(x² + 2y²) = −6: the residual b − A φ of the exact field is V·(−6)… with
  // the sign convention A φ = −∇·∇φ·V, so A φ_exact = −6 V on every cell.
  const LocalMesh mesh = box(5, 6, 4);
  const FvGeometry g = make_fv_geometry(mesh);
  auto f = [](const Vec3& x) { return x.x() * x.x() + 2 * x.y() * x.y(); };
  const ScalarField phi = field_of(g, f, BcKind::fixed_value);
  FaceMatrix m(g.n_owned_cells, g.n_internal_faces);
  add_diffusion(g, std::vector<Real>(g.n_faces, 1.0), phi, {}, m);
  const auto r = residual(g, m, phi.cells);  // b − A φ = −A φ (b holds boundary terms)
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    // Boundary cells see the half-cell distance to the wall: exact there too for quadratics? No —
    // one-sided differences are first order; check interior cells only.
    bool boundary_cell = false;
    for (Index f = g.n_internal_faces; f < g.n_faces; ++f)
      boundary_cell |= g.owner[f] == c;
    if (boundary_cell)
      continue;
    EXPECT_NEAR(-r[c] / g.volume[c], -6.0, 1e-9) << c;
  }
}

TEST(Operators, CorrectedDiffusionOfLinearFieldIsZeroOnShearedGridsIncludingWalls) {
  // A linear field has no Laplacian. On a sheared box the boundary cells'
  // centroid-to-face line is not normal to the wall, so without the boundary
  // non-orthogonal correction their rows carry an O(1) gradient error.
  // (An affine shear would not show it: its errors cancel between faces.)
  const FvGeometry g = make_fv_geometry(bent_box());
  const Vec3 slope(0.7, -1.3, 2.1);
  auto f = [&](const Vec3& x) { return 3.0 + slope.dot(x); };
  const ScalarField phi = field_of(g, f, BcKind::fixed_value);
  const auto grad = gradient(g, phi, GradientScheme::least_squares, make_least_squares_weights(g));
  FaceMatrix corrected(g.n_owned_cells, g.n_internal_faces);
  add_diffusion(g, std::vector<Real>(g.n_faces, 1.0), phi, grad, corrected);
  FaceMatrix uncorrected(g.n_owned_cells, g.n_internal_faces);
  add_diffusion(g, std::vector<Real>(g.n_faces, 1.0), phi, {}, uncorrected);
  const auto r = residual(g, corrected, phi.cells);
  const auto r0 = residual(g, uncorrected, phi.cells);
  Real worst_uncorrected = 0;
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    EXPECT_NEAR(r[c] / g.volume[c], 0.0, 1e-9) << c;
    worst_uncorrected = std::max(worst_uncorrected, std::abs(r0[c] / g.volume[c]));
  }
  EXPECT_GT(worst_uncorrected, 0.1);  // the correction is what makes it exact
}

TEST(Operators, FixedValueTakesItsChangeAlongTheFaceFromTheBoundaryData) {
  // With PatchBc::tangential_derivative the wall's non-orthogonal part is
  // that datum, not k·∇φ of the owner: the gradient passed no longer enters
  // the boundary rows, and a linear field's Laplacian is still zero.
  const FvGeometry g = make_fv_geometry(bent_box());
  const Vec3 slope(0.7, -1.3, 2.1);
  ScalarField phi = field_of(
      g, [&](const Vec3& x) { return 3.0 + slope.dot(x); }, BcKind::fixed_value);
  for (std::size_t p = 0; p < g.patches.size(); ++p) {
    for (Index k = 0; k < g.patches[p].n_faces; ++k)
      phi.bcs[p].tangential_derivative.push_back(
          slope.dot(g.non_orthogonal[g.patches[p].first_face + k]));
  }
  std::vector<Vec3> grad =
      gradient(g, phi, GradientScheme::least_squares, make_least_squares_weights(g));
  const std::vector<Real> gamma(g.n_faces, 1.0);
  FaceMatrix m(g.n_owned_cells, g.n_internal_faces);
  add_diffusion(g, gamma, phi, grad, m);
  const auto r = residual(g, m, phi.cells);
  for (Index c = 0; c < g.n_owned_cells; ++c)
    EXPECT_NEAR(r[c] / g.volume[c], 0.0, 1e-9) << c;

  // One face's datum moves its owner's source by exactly that change.
  // The most skewed wall face.
  Index f = g.n_internal_faces;
  for (Index b = g.n_internal_faces; b < g.n_faces; ++b)
    f = g.non_orthogonal[b].norm() > g.non_orthogonal[f].norm() ? b : f;
  const Index owner = g.owner[f];
  ASSERT_GT(g.non_orthogonal[f].norm(), 1e-3);
  std::size_t patch = 0;
  while (f >= g.patches[patch].first_face + g.patches[patch].n_faces)
    ++patch;
  ScalarField moved_datum = phi;
  moved_datum.bcs[patch].tangential_derivative[f - g.patches[patch].first_face] += 0.25;
  FaceMatrix moved(g.n_owned_cells, g.n_internal_faces);
  add_diffusion(g, gamma, moved_datum, grad, moved);
  EXPECT_NEAR(moved.source[owner] - m.source[owner], 0.25, 1e-12);

  // A wrong owner gradient reaches its wall rows only without the data.
  grad[owner] += Vec3(1, 1, 1);
  ScalarField no_data = phi;
  Real expected = 0;
  for (std::size_t p = 0; p < g.patches.size(); ++p) {
    no_data.bcs[p].tangential_derivative.clear();
    for (Index b = g.patches[p].first_face; b < g.patches[p].first_face + g.patches[p].n_faces; ++b)
      expected += g.owner[b] == owner ? g.non_orthogonal[b].dot(Vec3(1, 1, 1)) : 0.0;
  }
  FaceMatrix with_data(g.n_owned_cells, g.n_internal_faces), from_cell = with_data;
  add_diffusion(g, gamma, phi, grad, with_data);
  add_diffusion(g, gamma, no_data, grad, from_cell);
  EXPECT_NEAR(from_cell.source[owner] - with_data.source[owner], expected, 1e-12);
  EXPECT_GT(std::abs(expected), 1e-3);
}

TEST(FvGeometry, WallSecondCellIsTheNextCellOffTheWall) {
  // Stretched in x, two cells in y, one in z (a 2-D grid: no second cell
  // across its thickness). Cells are numbered i fastest.
  const std::vector<Real> xs = {0.0, 0.1, 0.25, 0.5, 1.0};
  const FvGeometry g = make_fv_geometry(
      test::one_rank_mesh(test::hex_box(xs, test::linspace(0, 1, 2), test::linspace(0, 1, 1))));
  for (const Patch& patch : g.patches) {
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      const Index b = g.boundary_index(f), p = g.owner[f];
      const Index i = p % 4, j = p / 4;
      if (patch.name == "z_min" || patch.name == "z_max") {
        EXPECT_EQ(g.wall_second_cell(b), -1) << f;
        continue;
      }
      Index expected = p;
      if (patch.name == "x_min")
        expected = p + 1;
      else if (patch.name == "x_max")
        expected = p - 1;
      else
        expected = (1 - j) * 4 + i;
      ASSERT_EQ(g.wall_second_cell(b), expected) << patch.name << " " << f;
      const Vec3 foot = g.face_centre[f] - g.wall_second_position[b] * g.delta[f];
      EXPECT_NEAR((foot - g.cell_centre[expected]).norm(), 0.0, 1e-14) << f;
    }
  }
  // At x = 0: the owner's centroid is 0.05 off the wall, the next one 0.175.
  Index x_min = 0;
  while (g.patches[x_min].name != "x_min")
    ++x_min;
  const Index b = g.boundary_index(g.patches[x_min].first_face);
  EXPECT_NEAR(g.wall_second_position[b], 0.175 / 0.05, 1e-12);
}

TEST(Operators, WallDifferenceIsExactForQuadraticsAlongTheNormalOnStretchedGrids) {
  const std::vector<Real> xs = {0.0, 0.05, 0.12, 0.22, 0.36, 0.56, 0.8, 1.0};
  const FvGeometry g = make_fv_geometry(
      test::one_rank_mesh(test::hex_box(xs, test::linspace(0, 1, 3), test::linspace(0, 1, 3))));
  auto f = [](const Vec3& x) { return 1.0 + 2.0 * x.x() - 3.0 * x.x() * x.x(); };
  const ScalarField phi = field_of(g, f, BcKind::fixed_value);
  Real worst_two_point = 0;
  for (const Patch& patch : g.patches) {
    if (patch.name != "x_min" && patch.name != "x_max")
      continue;
    for (Index face = patch.first_face; face < patch.first_face + patch.n_faces; ++face) {
      const Real slope = 2.0 - 6.0 * g.face_centre[face].x();
      const Real exact = g.delta[face].x() * slope;
      EXPECT_NEAR(wall_difference(g, phi, face), exact, 1e-12) << face;
      const Real two_point = phi.boundary[g.boundary_index(face)] - phi.cells[g.owner[face]];
      worst_two_point = std::max(worst_two_point, std::abs(two_point - exact));
    }
  }
  EXPECT_GT(worst_two_point, 1e-3);  // half the second derivative: what it mends
}

TEST(FvGeometry, ShearedWallCellsHaveNoSecondCell) {
  // The bent box's grid lines meet most of its walls at an angle: those
  // faces keep the two-point difference.
  const FvGeometry g = make_fv_geometry(bent_box());
  Index sheared = 0;
  for (Index f = g.n_internal_faces; f < g.n_faces; ++f) {
    const Vec3 n = g.area[f] / g.area_magnitude[f];
    const Vec3& d = g.delta[f];
    const bool along_normal = (d - d.dot(n) * n).norm() <= 1e-3 * d.norm();
    const Index b = g.boundary_index(f);
    if (!along_normal) {
      ++sheared;
      EXPECT_EQ(g.wall_second_cell(b), -1) << f;
    } else if (g.wall_second_cell(b) >= 0) {
      const Vec3 foot = g.face_centre[f] - g.wall_second_position[b] * d;
      EXPECT_LE((foot - g.cell_centre[g.wall_second_cell(b)]).norm(), 1e-3 * d.norm()) << f;
    }
  }
  EXPECT_GT(sheared, 20);
}

TEST(Operators, SecondOrderWallFluxMakesTheLaplacianOfAQuadraticExactInWallCells) {
  // As DiffusionOfQuadraticIsExactOnUniformGrid, now including the cells at
  // the walls (and in the corners, with two or three walls each).
  const FvGeometry g = make_fv_geometry(box(5, 6, 4));
  auto f = [](const Vec3& x) { return x.x() * x.x() + 2 * x.y() * x.y(); };
  const ScalarField phi = field_of(g, f, BcKind::fixed_value);
  const std::vector<Real> gamma(g.n_faces, 1.0);
  FaceMatrix two_point(g.n_owned_cells, g.n_internal_faces);
  add_diffusion(g, gamma, phi, {}, two_point);
  FaceMatrix second_order = two_point;
  add_second_order_wall_flux(g, gamma, phi, second_order);
  const auto r = residual(g, second_order, phi.cells);
  const auto r0 = residual(g, two_point, phi.cells);
  Real worst_two_point = 0;
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    EXPECT_NEAR(-r[c] / g.volume[c], -6.0, 1e-9) << c;
    worst_two_point = std::max(worst_two_point, std::abs(-r0[c] / g.volume[c] + 6.0));
  }
  EXPECT_GT(worst_two_point, 1.0);  // O(1) in the wall cells without it
}

TEST(FvGeometry, NonOrthogonalPartLiesInTheFace) {
  const Vec3 s(0.0, 2.0, 0.0), d(0.3, 0.5, -0.1);
  const Vec3 k = non_orthogonal_part(s, d);
  EXPECT_NEAR(k.dot(s), 0.0, 1e-15);
  // S = Δ + k with Δ along d.
  const Vec3 delta = s - k;
  EXPECT_NEAR(delta.cross(d).norm(), 0.0, 1e-15);
}

TEST(Operators, ConvectionOfConstantWithDivergenceFreeFluxIsZero) {
  const LocalMesh mesh = box(4, 4, 4, 0.25);
  const FvGeometry g = make_fv_geometry(mesh);
  // Flux of a uniform velocity: exactly divergence free per cell (closed cells).
  const Vec3 u(1.0, -0.5, 0.25);
  std::vector<Real> flux(g.n_faces);
  for (Index f = 0; f < g.n_faces; ++f)
    flux[f] = u.dot(g.area[f]);
  const ScalarField phi = field_of(
      g, [](const Vec3&) { return 2.5; }, BcKind::fixed_value);
  for (auto scheme : {ConvectionScheme::upwind, ConvectionScheme::linear_upwind}) {
    FaceMatrix m(g.n_owned_cells, g.n_internal_faces);
    add_convection(g, flux, scheme, phi, std::vector<Vec3>(g.n_cells, Vec3::Zero()), m);
    const auto r = residual(g, m, phi.cells);
    for (Index c = 0; c < g.n_owned_cells; ++c)
      EXPECT_NEAR(r[c], 0.0, 1e-12);
  }
}

TEST(Operators, PositiveTimeTermTakesEulerWhereBdf2WouldDriveBelowZero) {
  const LocalMesh mesh = box(2, 2, 2);
  const FvGeometry g = make_fv_geometry(mesh);
  // Four cells fell tenfold in the last step, four by half.
  std::vector<Real> old(g.n_cells), old_old(g.n_cells);
  for (Index c = 0; c < g.n_cells; ++c) {
    old[c] = 1.0;
    old_old[c] = c % 2 == 0 ? 10.0 : 2.0;
  }
  FaceMatrix positive(g.n_owned_cells, g.n_internal_faces), bdf2 = positive, euler = positive;
  EXPECT_EQ(add_positive_time_derivative(g, 0.1, TimeScheme::bdf2, old, old_old, positive), 4);
  add_time_derivative(g, 0.1, TimeScheme::bdf2, old, old_old, bdf2);
  add_time_derivative(g, 0.1, TimeScheme::euler, old, old_old, euler);
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    const FaceMatrix& expected = c % 2 == 0 ? euler : bdf2;
    EXPECT_EQ(positive.diagonal[c], expected.diagonal[c]) << c;
    EXPECT_EQ(positive.source[c], expected.source[c]) << c;
    EXPECT_GE(positive.source[c], 0.0) << c;
  }
  EXPECT_LT(bdf2.source[0], 0.0);  // what BDF2 itself would have put there
  FaceMatrix all_euler(g.n_owned_cells, g.n_internal_faces);
  EXPECT_EQ(add_positive_time_derivative(g, 0.1, TimeScheme::euler, old, old_old, all_euler), 0);
  for (Index c = 0; c < g.n_owned_cells; ++c)
    EXPECT_EQ(all_euler.source[c], euler.source[c]) << c;
}

TEST(Operators, BoundedConvectionIsAdvectiveWhateverTheFluxDivergence) {
  // Random face fluxes conserve nothing. Taking the net outflow off the
  // diagonal leaves u·∇φ: a constant is carried without residual, and each
  // row's diagonal is the sum of its inflows (zero-gradient boundaries).
  const LocalMesh mesh = box(4, 3, 3, 0.25);
  const FvGeometry g = make_fv_geometry(mesh);
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  std::vector<Real> flux(g.n_faces);
  for (Real& f : flux)
    f = u(rng);
  const ScalarField phi = field_of(
      g, [](const Vec3&) { return 2.5; }, BcKind::fixed_gradient);  // zero gradient
  FaceMatrix plain(g.n_owned_cells, g.n_internal_faces);
  add_convection(g, flux, ConvectionScheme::upwind, phi, {}, plain);
  FaceMatrix bounded = plain;
  subtract_net_outflow(g, flux, bounded);
  const auto r_plain = residual(g, plain, phi.cells);
  const auto r = residual(g, bounded, phi.cells);
  std::vector<Real> inflow(g.n_owned_cells, 0.0);
  for (Index f = 0; f < g.n_internal_faces; ++f) {
    inflow[g.owner[f]] -= bounded.upper[f];
    inflow[g.neighbour[f]] -= bounded.lower[f];
  }
  Real worst_plain = 0;
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    EXPECT_NEAR(r[c], 0.0, 1e-12) << c;
    EXPECT_NEAR(bounded.diagonal[c], inflow[c], 1e-12) << c;
    EXPECT_GE(bounded.diagonal[c], 0.0) << c;
    worst_plain = std::max(worst_plain, std::abs(r_plain[c]));
  }
  EXPECT_GT(worst_plain, 0.1);  // ∇·(Fφ) of a constant is 2.5 × the divergence

  // A divergence-free flux: nothing changes.
  const Vec3 uniform(0.4, -0.7, 0.2);
  for (Index f = 0; f < g.n_faces; ++f)
    flux[f] = uniform.dot(g.area[f]);
  FaceMatrix conserving(g.n_owned_cells, g.n_internal_faces);
  add_convection(g, flux, ConvectionScheme::upwind, phi, {}, conserving);
  FaceMatrix same = conserving;
  subtract_net_outflow(g, flux, same);
  for (Index c = 0; c < g.n_owned_cells; ++c)
    EXPECT_NEAR(same.diagonal[c], conserving.diagonal[c], 1e-14) << c;
}

TEST(Operators, LinearUpwindConvectionIsExactForLinearFields) {
  // With exact gradients, linear upwind reconstructs a linear field exactly at
  // face centroids, so Σ F φ_f equals ∫∇·(uφ) = V u·∇φ for uniform u, on any
  // grid with planar faces (a sheared one here; warped faces make the one-point
  // face quadrature first order in the warp, see the mesh tests).
  Mat3 shear;
  shear << 1.0, 0.4, 0.1, 0.0, 1.0, -0.3, 0.2, 0.0, 1.0;
  const LocalMesh mesh = box(5, 5, 5, 0.0, shear);
  const FvGeometry g = make_fv_geometry(mesh);
  const Vec3 u(0.3, 0.8, -0.4), slope(1.0, 2.0, -0.5);
  std::vector<Real> flux(g.n_faces);
  for (Index f = 0; f < g.n_faces; ++f)
    flux[f] = u.dot(g.area[f]);
  const ScalarField phi = field_of(
      g, [&](const Vec3& x) { return slope.dot(x); }, BcKind::fixed_value);
  FaceMatrix m(g.n_owned_cells, g.n_internal_faces);
  add_convection(g, flux, ConvectionScheme::linear_upwind, phi, std::vector<Vec3>(g.n_cells, slope),
                 m);
  const auto r = residual(g, m, phi.cells);
  for (Index c = 0; c < g.n_owned_cells; ++c)
    EXPECT_NEAR(-r[c], g.volume[c] * u.dot(slope), 1e-12) << c;
}

TEST(Operators, TimeTermsMatchEulerAndBdf2) {
  const LocalMesh mesh = box(2, 2, 2);
  const FvGeometry g = make_fv_geometry(mesh);
  const std::vector<Real> old(g.n_cells, 2.0), old_old(g.n_cells, 1.0);
  FaceMatrix euler(g.n_owned_cells, g.n_internal_faces), bdf2 = euler;
  add_time_derivative(g, 0.1, TimeScheme::euler, old, old_old, euler);
  add_time_derivative(g, 0.1, TimeScheme::bdf2, old, old_old, bdf2);
  // φ grows linearly (1, 2, 3): both give ∂φ/∂t = 10 exactly at φ = 3.
  const std::vector<Real> now(g.n_cells, 3.0);
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    EXPECT_NEAR((euler.diagonal[c] * now[c] - euler.source[c]) / g.volume[c], 10.0, 1e-12);
    EXPECT_NEAR((bdf2.diagonal[c] * now[c] - bdf2.source[c]) / g.volume[c], 10.0, 1e-12);
  }
}

}  // namespace
}  // namespace oversea
