// Geometry of single cells of every shape: closedness, volumes, and the
// divergence theorem for affine fields (exact for planar faces, second order in
// the warp amplitude for warped faces).
#include <gtest/gtest.h>

#include <random>

#include "core/Error.hpp"
#include "mesh/MeshBuilder.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/MeshQuality.hpp"

namespace oversea {
namespace {

// One cell whose every face is a boundary face.
MeshTopology single_cell(CellShape shape, const std::vector<Vec3>& points) {
  MeshBuilder b;
  std::vector<Index> v;
  for (const Vec3& p : points)
    v.push_back(b.add_point(p));
  b.add_cell(shape, v);
  for (const auto& lf : local_faces(shape)) {
    std::vector<Index> loop;
    for (int i : lf)
      loop.push_back(v[i]);
    b.add_boundary_face(loop, "all");
  }
  return b.build("single");
}

MeshTopology single_polyhedron(const std::vector<Vec3>& points,
                               const std::vector<std::vector<Index>>& faces) {
  MeshBuilder b;
  for (const Vec3& p : points)
    b.add_point(p);
  b.add_polyhedron(faces);
  for (const auto& f : faces)
    b.add_boundary_face(f, "all");
  return b.build("poly");
}

const std::vector<Vec3> k_unit_hex = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                      {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

// Random affine map x → A x + b with det A > 0 keeps faces planar.
std::vector<Vec3> affine(const std::vector<Vec3>& pts, std::mt19937& rng) {
  std::uniform_real_distribution<Real> u(-0.3, 0.3);
  Mat3 a = Mat3::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      a(i, j) += u(rng);
  if (a.determinant() < 0)
    a.col(0) *= -1;
  const Vec3 shift(u(rng), u(rng), u(rng));
  std::vector<Vec3> out;
  for (const Vec3& p : pts)
    out.push_back(a * p + shift);
  return out;
}

// Σ_f F(x_f)·S_f − V div F for F(x) = c + G x, divided by the volume.
Real divergence_defect(const MeshTopology& t, const MeshGeometry& g, const Vec3& c,
                       const Mat3& grad) {
  Real flux = 0;
  for (Index f = 0; f < t.n_faces(); ++f)
    flux += (c + grad * g.face_centre[f]).dot(g.face_area[f]);
  return std::abs(flux - g.cell_volume[0] * grad.trace()) / g.cell_volume[0];
}

struct ShapeCase {
  CellShape shape;
  std::vector<Vec3> points;
  Real volume;
};

std::vector<ShapeCase> standard_shapes() {
  return {
      {CellShape::tetrahedron, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 1.0 / 6.0},
      {CellShape::pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}}, 1.0 / 3.0},
      {CellShape::prism, {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}}, 0.5},
      {CellShape::hexahedron, k_unit_hex, 1.0},
  };
}

TEST(MeshGeometry, ReferenceCellsHaveExactVolumeAndAreClosed) {
  for (const auto& sc : standard_shapes()) {
    const MeshTopology t = single_cell(sc.shape, sc.points);
    const MeshGeometry g = compute_geometry(t);
    EXPECT_NEAR(g.cell_volume[0], sc.volume, 1e-14) << to_string(sc.shape);
    const CellQuality q = cell_quality(t, g);
    EXPECT_LT(q.closedness[0], 1e-15) << to_string(sc.shape);
  }
}

TEST(MeshGeometry, DivergenceTheoremExactForAffineFieldsOnPlanarFacedCells) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 c(u(rng), u(rng), u(rng));
    Mat3 grad;
    for (int i = 0; i < 9; ++i)
      grad(i / 3, i % 3) = u(rng);
    for (const auto& sc : standard_shapes()) {
      const MeshTopology t = single_cell(sc.shape, affine(sc.points, rng));
      const MeshGeometry g = compute_geometry(t);
      ASSERT_GT(g.cell_volume[0], 0);
      EXPECT_LT(divergence_defect(t, g, c, grad), 1e-12) << to_string(sc.shape);
    }
    // A polyhedron: a cube with one face split in two triangles and another
    // face an 8-gon (midpoints added), i.e. hanging nodes as a cut cell has.
    std::vector<Vec3> pts = k_unit_hex;
    pts.push_back({0.5, 0, 1});
    pts.push_back({1, 0.5, 1});
    pts.push_back({0.5, 1, 1});
    pts.push_back({0, 0.5, 1});
    const std::vector<std::vector<Index>> faces = {
        {0, 3, 2},       {0, 2, 1},       {4, 8, 5, 9, 6, 10, 7, 11},
        {0, 1, 5, 8, 4}, {1, 2, 6, 9, 5}, {2, 3, 7, 10, 6},
        {3, 0, 4, 11, 7}};
    const MeshTopology t = single_polyhedron(affine(pts, rng), faces);
    const MeshGeometry g = compute_geometry(t);
    ASSERT_GT(g.cell_volume[0], 0);
    EXPECT_LT(divergence_defect(t, g, c, grad), 1e-12) << "polyhedron";
  }
}

TEST(MeshGeometry, WarpedFacesStayClosedAndDivergenceErrorIsFirstOrderInWarp) {
  // Lift two opposite corners of the top face by ±ε: the face is no longer
  // planar. The cell still closes exactly, but a one-point face quadrature
  // (F at the face centroid times S_f) misses Σ_t G(c_f − c_t)·S_t over the
  // face's triangles, whose in-plane area components grow like ε: the defect is
  // first order in the warp. This test pins that down so a change is noticed.
  const Vec3 c(0.3, -0.2, 0.1);
  Mat3 grad;
  grad << 0.7, -0.1, 0.4, 0.2, -0.5, 0.3, -0.6, 0.8, 0.9;
  std::vector<Real> defects;
  for (Real eps : {0.04, 0.02, 0.01}) {
    std::vector<Vec3> pts = k_unit_hex;
    pts[4].z() += eps;
    pts[6].z() += eps;
    pts[5].z() -= eps;
    pts[7].z() -= eps;
    const MeshTopology t = single_cell(CellShape::hexahedron, pts);
    const MeshGeometry g = compute_geometry(t);
    EXPECT_LT(cell_quality(t, g).closedness[0], 1e-15);
    defects.push_back(divergence_defect(t, g, c, grad));
  }
  const Real p = std::log(defects[1] / defects[2]) / std::log(2.0);
  EXPECT_GT(defects[2], 0.0);
  EXPECT_NEAR(p, 1.0, 0.05) << "defects " << defects[0] << " " << defects[1] << " " << defects[2];
}

TEST(MeshGeometry, InvertedCellIsReportedWithGridAndCell) {
  std::vector<Vec3> pts = k_unit_hex;
  std::swap(pts[0], pts[4]);  // turn the cell inside out along z
  std::swap(pts[1], pts[5]);
  std::swap(pts[2], pts[6]);
  std::swap(pts[3], pts[7]);
  const MeshTopology t = single_cell(CellShape::hexahedron, pts);
  const MeshGeometry g = compute_geometry(t);
  try {
    check_mesh("hull", t, g, cell_quality(t, g));
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("grid 'hull'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cell 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("non-positive volume"), std::string::npos) << msg;
  }
}

TEST(MeshGeometry, QualityOfSkewedBlock) {
  // Two hexes sharing a face; the second one sheared so the centroid line is
  // not normal to the shared face.
  MeshBuilder b;
  std::vector<Index> v;
  const Real shear = 0.5;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i)
        v.push_back(b.add_point({i + (i == 2 ? shear * j : 0.0), Real(j), Real(k)}));
  auto id = [&](int i, int j, int k) { return v[(k * 2 + j) * 3 + i]; };
  for (int i = 0; i < 2; ++i) {
    const std::vector<Index> cell = {id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0),
                                     id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)};
    b.add_cell(CellShape::hexahedron, cell);
    for (const auto& lf : local_faces(CellShape::hexahedron)) {
      std::vector<Index> loop;
      for (int q : lf)
        loop.push_back(cell[q]);
      const bool shared =
          i == 0 ? lf == std::vector<int>{1, 2, 6, 5} : lf == std::vector<int>{3, 0, 4, 7};
      if (!shared)
        b.add_boundary_face(loop, "walls");
    }
  }
  const MeshTopology t = b.build("block");
  ASSERT_EQ(t.n_internal_faces(), 1);
  ASSERT_EQ(t.n_faces(), 11);
  const MeshGeometry g = compute_geometry(t);
  const CellQuality q = cell_quality(t, g);
  const MeshQualityStats s = quality_stats(t, g, q);
  // Unit cube plus a trapezoidal prism of cross-section (1 + 1.5)/2.
  EXPECT_NEAR(s.total_volume, 2.25, 1e-14);
  // Centroid line from (0.5,0.5,0.5) to the sheared cell's centroid: its angle
  // to the x axis is the non-orthogonality of the shared face.
  const Vec3 d = g.cell_centre[1] - g.cell_centre[0];
  const Real expected = std::atan2(std::abs(d.y()), d.x()) * 180.0 / M_PI;
  EXPECT_GT(expected, 1.0);
  EXPECT_NEAR(q.non_orthogonality_deg[0], expected, 1e-9);
  EXPECT_GT(s.max_skewness, 0.0);
  EXPECT_NEAR(q.aspect_ratio[0], 1.0, 1e-12);
}

TEST(MeshBuilder, RejectsUndeclaredBoundaryFace) {
  MeshBuilder b;
  std::vector<Index> v;
  for (const Vec3& p : k_unit_hex)
    v.push_back(b.add_point(p));
  b.add_cell(CellShape::hexahedron, v);
  try {
    b.build("box");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("neither shared"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("grid 'box'"), std::string::npos) << e.what();
  }
}

TEST(MeshBuilder, InternalFacesOrderedAndOrientedOwnerToNeighbour) {
  // A 3×1×1 row of unit cubes.
  MeshBuilder b;
  std::vector<Index> v;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i)
        v.push_back(b.add_point({Real(i), Real(j), Real(k)}));
  auto id = [&](int i, int j, int k) { return v[(k * 2 + j) * 4 + i]; };
  for (int i = 0; i < 3; ++i) {
    const std::vector<Index> cell = {id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0),
                                     id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)};
    b.add_cell(CellShape::hexahedron, cell);
    for (const auto& lf : local_faces(CellShape::hexahedron)) {
      std::vector<Index> loop;
      for (int q : lf)
        loop.push_back(cell[q]);
      const bool x_face = lf == std::vector<int>{1, 2, 6, 5} || lf == std::vector<int>{3, 0, 4, 7};
      const bool at_end = (i == 0 && lf == std::vector<int>{3, 0, 4, 7}) ||
                          (i == 2 && lf == std::vector<int>{1, 2, 6, 5});
      if (!x_face || at_end)
        b.add_boundary_face(loop, at_end ? "ends" : "sides");
    }
  }
  const MeshTopology t = b.build("row");
  ASSERT_EQ(t.n_internal_faces(), 2);
  EXPECT_EQ(t.owner[0], 0);
  EXPECT_EQ(t.neighbour[0], 1);
  EXPECT_EQ(t.owner[1], 1);
  EXPECT_EQ(t.neighbour[1], 2);
  ASSERT_EQ(t.patches.size(), 2u);
  EXPECT_EQ(t.patches[0].name, "sides");
  EXPECT_EQ(t.patches[0].n_faces, 12);
  EXPECT_EQ(t.patches[1].n_faces, 2);
  const MeshGeometry g = compute_geometry(t);
  EXPECT_NEAR(g.face_area[0].x(), 1.0, 1e-15);
  // Boundary area vectors point out of the domain: Σ over all boundary faces is zero.
  Vec3 sum = Vec3::Zero();
  for (Index f = t.n_internal_faces(); f < t.n_faces(); ++f)
    sum += g.face_area[f];
  EXPECT_LT(sum.norm(), 1e-14);
  EXPECT_EQ(t.patch_of_face(t.n_internal_faces()), 0);
  EXPECT_EQ(t.find_patch("ends"), 1);
}

}  // namespace
}  // namespace oversea
