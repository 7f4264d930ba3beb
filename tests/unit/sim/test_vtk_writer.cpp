// VTK output read back with VTK's own readers: what ParaView will see.
//
// These tests use VTK headers directly, so unit_sim links VTK
// (tests/CMakeLists.txt: `oversea_unit_tests(sim ${VTK_LIBRARIES})`).
#include <gtest/gtest.h>

#include <stdlib.h>
#include <vtkAOSDataArrayTemplate.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "mesh/MeshBuilder.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/RigidTransform.hpp"
#include "sim/VtkWriter.hpp"

namespace fs = std::filesystem;
using namespace oversea;

namespace {

// Builds a mesh and declares every face not shared by two cells as a
// boundary face of patch "outer", so tests only list cells.
class TestMesh {
 public:
  Index point(double x, double y, double z) { return m_builder.add_point(Vec3(x, y, z)); }
  Index cell(CellShape shape, std::vector<Index> vertices) {
    std::vector<std::vector<Index>> faces;
    for (const auto& local : local_faces(shape)) {
      std::vector<Index> loop;
      for (int i : local)
        loop.push_back(vertices[i]);
      faces.push_back(loop);
    }
    record(faces);
    return m_builder.add_cell(shape, vertices);
  }
  Index polyhedron(const std::vector<std::vector<Index>>& faces) {
    record(faces);
    return m_builder.add_polyhedron(faces);
  }
  MeshTopology build() {
    for (const auto& [key, loops] : m_faces) {
      if (loops.size() == 1)
        m_builder.add_boundary_face(loops.front(), "outer");
    }
    return m_builder.build("test");
  }

 private:
  void record(const std::vector<std::vector<Index>>& faces) {
    for (const auto& loop : faces) {
      std::vector<Index> key = loop;
      std::sort(key.begin(), key.end());
      m_faces[key].push_back(loop);
    }
  }
  MeshBuilder m_builder;
  std::map<std::vector<Index>, std::vector<std::vector<Index>>> m_faces;
};

// 2 × 2 × 1 unit hexahedra over [0, 2] × [0, 2] × [0, 1].
MeshTopology hex_block() {
  TestMesh m;
  Index id[3][3][2];
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i)
        id[i][j][k] = m.point(i, j, k);
    }
  }
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      m.cell(CellShape::hexahedron,
             {id[i][j][0], id[i + 1][j][0], id[i + 1][j + 1][0], id[i][j + 1][0], id[i][j][1],
              id[i + 1][j][1], id[i + 1][j + 1][1], id[i][j + 1][1]});
    }
  }
  return m.build();
}

// One cell of each shape, sharing faces: the unit cube (hex, cell 0) with a
// pyramid on top (1), a prism at x > 1 (2), a tetrahedron on the prism's y = 0
// triangle (3) and at x < 0 a cube with one face split in two triangles, which
// makes it a polyhedron (4). Volumes 1, 1/3, 1/2, 1/6, 1.
MeshTopology mixed_mesh() {
  TestMesh m;
  const Index p0 = m.point(0, 0, 0), p1 = m.point(1, 0, 0), p2 = m.point(1, 1, 0),
              p3 = m.point(0, 1, 0), p4 = m.point(0, 0, 1), p5 = m.point(1, 0, 1),
              p6 = m.point(1, 1, 1), p7 = m.point(0, 1, 1);
  const Index apex = m.point(0.5, 0.5, 2);
  const Index w1 = m.point(2, 0, 0), w4 = m.point(2, 1, 0);
  const Index t3 = m.point(1.3, -1, 0.3);
  const Index q0 = m.point(-1, 0, 0), q1 = m.point(-1, 1, 0), q2 = m.point(-1, 1, 1),
              q3 = m.point(-1, 0, 1);
  m.cell(CellShape::hexahedron, {p0, p1, p2, p3, p4, p5, p6, p7});
  m.cell(CellShape::pyramid, {p4, p5, p6, p7, apex});
  m.cell(CellShape::prism, {p1, w1, p5, p2, w4, p6});
  m.cell(CellShape::tetrahedron, {p1, w1, p5, t3});
  m.polyhedron({{p0, p3, p7, p4},
                {q0, q1, q2},
                {q0, q2, q3},
                {p0, p4, q3, q0},
                {p3, q1, q2, p7},
                {p0, q0, q1, p3},
                {p4, p7, q2, q3}});
  return m.build();
}

// Fresh directory per test, removed afterwards; VTK's messages captured so
// that a test can require that reading produced no warning.
class VtkWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "oversea-vtk-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    m_dir = pattern;
    m_previous_window = vtkOutputWindow::GetInstance();
    vtkOutputWindow::SetInstance(m_messages);
  }
  void TearDown() override {
    vtkOutputWindow::SetInstance(m_previous_window);
    std::error_code ignored;
    fs::remove_all(m_dir, ignored);
  }
  std::string vtk_messages() const { return m_messages->GetOutput(); }

  fs::path m_dir;
  vtkNew<vtkStringOutputWindow> m_messages;
  vtkSmartPointer<vtkOutputWindow> m_previous_window;
};

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const fs::path& path) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

Vec3 point_of(vtkPoints* points, vtkIdType id) {
  Vec3 p;
  points->GetPoint(id, p.data());
  return p;
}

// Every VTK face of `cell` must have its right-hand normal pointing away from
// the cell's vertex average: checks that the vertex order we call "VTK order"
// is VTK's, and that polyhedron faces are written outward.
void expect_faces_outward(vtkCell* cell, const std::string& what) {
  Vec3 centre = Vec3::Zero();
  for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k) {
    centre += point_of(cell->GetPoints(), k);
  }
  centre /= static_cast<double>(cell->GetNumberOfPoints());
  ASSERT_GT(cell->GetNumberOfFaces(), 0) << what;
  for (int f = 0; f < cell->GetNumberOfFaces(); ++f) {
    vtkCell* face = cell->GetFace(f);
    std::vector<Vec3> loop;
    for (vtkIdType k = 0; k < face->GetNumberOfPoints(); ++k) {
      loop.push_back(point_of(face->GetPoints(), k));
    }
    Vec3 area, face_centre;
    polygon_area_centre(loop, area, face_centre);
    EXPECT_GT(area.dot(face_centre - centre), 0.0) << what << ", face " << f;
  }
}

// The readers create Int64 arrays as vtkLongArray or vtkLongLongArray, both
// contiguous arrays of vtkTypeInt64; null if the array is missing or narrower.
vtkAOSDataArrayTemplate<vtkTypeInt64>* int64_array(vtkCellData* data, const char* name) {
  return vtkArrayDownCast<vtkAOSDataArrayTemplate<vtkTypeInt64>>(data->GetAbstractArray(name));
}

CellFields fields_for(const MeshTopology& mesh, const MeshGeometry& geometry) {
  const Index n = mesh.n_owned_cells;
  CellFields fields(n);
  fields.add_scalar("volume", {geometry.cell_volume.begin(), geometry.cell_volume.begin() + n});
  fields.add_vector("centre", {geometry.cell_centre.begin(), geometry.cell_centre.begin() + n});
  std::vector<int> iblank(n);
  for (Index c = 0; c < n; ++c)
    iblank[c] = 1 - c % 3;  // 1, 0, -1, 1, ...
  fields.add_integer("iblank", iblank);
  return fields;
}

}  // namespace

TEST(CellFields, ChecksSizesAndNames) {
  CellFields fields(3);
  fields.add_scalar("p", {1, 2, 3});
  EXPECT_THROW(fields.add_scalar("k", {1, 2}), std::invalid_argument);
  EXPECT_THROW(fields.add_vector("p", std::vector<Vec3>(3, Vec3::Zero())), std::invalid_argument);
  EXPECT_THROW(fields.add_integer("", {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(fields.add_integer(global_id_field, {1, 2, 3}), std::invalid_argument);
  fields.add_integer("iblank", {1, 0, -1});
  EXPECT_EQ(fields.scalars().size(), 1u);
  EXPECT_EQ(fields.vectors().size(), 0u);
  EXPECT_EQ(fields.integers().size(), 1u);
}

TEST_F(VtkWriterTest, HexBlockRoundTrip) {
  const MeshTopology mesh = hex_block();
  const MeshGeometry geometry = compute_geometry(mesh);
  const fs::path path = m_dir / "block.vtu";
  write_grid_vtu(path, mesh, mesh.points, fields_for(mesh, geometry));

  auto grid = read_vtu(path);
  EXPECT_EQ(vtk_messages(), "");
  ASSERT_EQ(grid->GetNumberOfCells(), 4);
  EXPECT_EQ(grid->GetNumberOfPoints(), 18);
  for (vtkIdType c = 0; c < 4; ++c) {
    EXPECT_EQ(grid->GetCellType(c), VTK_HEXAHEDRON);
    expect_faces_outward(grid->GetCell(c), "hexahedron " + std::to_string(c));
  }
  vtkDataArray* volume = grid->GetCellData()->GetArray("volume");
  ASSERT_NE(volume, nullptr);
  for (vtkIdType c = 0; c < 4; ++c)
    EXPECT_NEAR(volume->GetTuple1(c), 1.0, 1e-14);
  // Only the temporary's rename produced the file: nothing else is left.
  EXPECT_EQ(std::distance(fs::directory_iterator(m_dir), fs::directory_iterator()), 1);
}

TEST_F(VtkWriterTest, MixedShapesRoundTripWithFieldsAndTransform) {
  MeshTopology mesh = mixed_mesh();
  ASSERT_EQ(mesh.n_cells(), 5);
  // Global ids beyond 32 bits must survive.
  for (Index c = 0; c < 5; ++c)
    mesh.cell_global_ids[c] = 5'000'000'000 + 7 * c;
  const MeshGeometry geometry = compute_geometry(mesh);
  const double expected_volume[5] = {1.0, 1.0 / 3.0, 0.5, 1.0 / 6.0, 1.0};
  for (Index c = 0; c < 5; ++c)
    ASSERT_NEAR(geometry.cell_volume[c], expected_volume[c], 1e-12);

  const RigidTransform transform =
      RigidTransform::from_euler(0.3, 0.1, -0.2, Vec3(10.0, -20.0, 30.0));
  const std::vector<Vec3> inertial = transform_points(mesh.points, transform);
  const CellFields fields = fields_for(mesh, geometry);
  const fs::path path = m_dir / "mixed.vtu";
  write_grid_vtu(path, mesh, inertial, fields);

  auto grid = read_vtu(path);
  EXPECT_EQ(vtk_messages(), "");
  ASSERT_EQ(grid->GetNumberOfCells(), 5);
  EXPECT_EQ(grid->GetNumberOfPoints(), mesh.n_points());
  const int expected_type[5] = {VTK_HEXAHEDRON, VTK_PYRAMID, VTK_WEDGE, VTK_TETRA, VTK_POLYHEDRON};
  for (vtkIdType c = 0; c < 5; ++c) {
    EXPECT_EQ(grid->GetCellType(c), expected_type[c]) << "cell " << c;
    expect_faces_outward(grid->GetCell(c), "cell " + std::to_string(c));
    // Cell points in the mesh's vertex order, at their inertial positions.
    vtkNew<vtkIdList> ids;
    grid->GetCellPoints(c, ids);
    const Index first = mesh.cell_vertex_offsets[c];
    ASSERT_EQ(ids->GetNumberOfIds(), mesh.cell_vertex_offsets[c + 1] - first);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      const Vec3 expected = inertial[mesh.cell_vertices[first + k]];
      EXPECT_LT((point_of(grid->GetPoints(), ids->GetId(k)) - expected).norm(), 1e-12)
          << "cell " << c << " vertex " << k;
    }
  }
  EXPECT_EQ(grid->GetCell(4)->GetNumberOfFaces(), 7);

  vtkCellData* data = grid->GetCellData();
  EXPECT_EQ(data->GetNumberOfArrays(), 4);
  vtkDataArray* volume = data->GetArray("volume");
  vtkDataArray* centre = data->GetArray("centre");
  vtkDataArray* iblank = data->GetArray("iblank");
  auto* global_id = int64_array(data, global_id_field);
  ASSERT_NE(volume, nullptr);
  ASSERT_NE(centre, nullptr);
  ASSERT_NE(iblank, nullptr);
  ASSERT_NE(global_id, nullptr) << "global_id must be a 64-bit integer array";
  EXPECT_EQ(volume->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(centre->GetNumberOfComponents(), 3);
  EXPECT_EQ(iblank->GetDataType(), VTK_INT);
  for (vtkIdType c = 0; c < 5; ++c) {
    EXPECT_EQ(volume->GetTuple1(c), geometry.cell_volume[c]);
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(centre->GetComponent(c, d), geometry.cell_centre[c][d]);
    EXPECT_EQ(iblank->GetTuple1(c), fields.integers()[0].values[c]);
    EXPECT_EQ(global_id->GetValue(c), mesh.cell_global_ids[c]);
  }
}

TEST_F(VtkWriterTest, GhostCellsAndTheirPointsAreNotWritten) {
  MeshTopology mesh = mixed_mesh();
  // Pretend the tetrahedron and the polyhedron are ghosts owned by another
  // rank: the piece holds hex, pyramid and prism, and their 11 points only.
  mesh.n_owned_cells = 3;
  const MeshGeometry geometry = compute_geometry(mesh);
  const fs::path path = m_dir / "owned.vtu";
  write_grid_vtu(path, mesh, mesh.points, fields_for(mesh, geometry));
  auto grid = read_vtu(path);
  EXPECT_EQ(grid->GetNumberOfCells(), 3);
  EXPECT_EQ(grid->GetNumberOfPoints(), 11);
  EXPECT_EQ(grid->GetCellType(2), VTK_WEDGE);
  EXPECT_EQ(grid->GetCellData()->GetArray("volume")->GetNumberOfTuples(), 3);
}

TEST_F(VtkWriterTest, SizeMismatchesAreRejected) {
  const MeshTopology mesh = hex_block();
  EXPECT_THROW(write_grid_vtu(m_dir / "a.vtu", mesh, mesh.points, CellFields(3)),
               std::invalid_argument);
  EXPECT_THROW(write_grid_vtu(m_dir / "a.vtu", mesh, {mesh.points.begin(), mesh.points.end() - 1},
                              CellFields(4)),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(m_dir / "a.vtu"));
}

TEST_F(VtkWriterTest, MissingDirectoryIsAnInputErrorNamingThePath) {
  const MeshTopology mesh = hex_block();
  const fs::path path = m_dir / "missing" / "block.vtu";
  try {
    write_grid_vtu(path, mesh, mesh.points, CellFields(4));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(VtkWriterTest, SurfaceRoundTrip) {
  // A tetrahedron's closed surface, moved to the inertial frame.
  SurfaceMesh surface;
  surface.name = "hull";
  surface.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  surface.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  ASSERT_TRUE(surface.is_closed_and_oriented());
  const RigidTransform transform = RigidTransform::from_euler(1.0, 0.0, 0.5, Vec3(1, 2, 3));
  const std::vector<Vec3> inertial = transform_points(surface.points, transform);
  const fs::path path = m_dir / "hull.vtp";
  write_surface_vtp(path, surface, inertial);

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* polydata = reader->GetOutput();
  EXPECT_EQ(vtk_messages(), "");
  ASSERT_EQ(polydata->GetNumberOfPoints(), 4);
  ASSERT_EQ(polydata->GetNumberOfPolys(), 4);
  for (vtkIdType p = 0; p < 4; ++p) {
    EXPECT_LT((point_of(polydata->GetPoints(), p) - inertial[p]).norm(), 1e-14);
  }
  for (vtkIdType t = 0; t < 4; ++t) {
    EXPECT_EQ(polydata->GetCellType(t), VTK_TRIANGLE);
    vtkNew<vtkIdList> ids;
    polydata->GetCellPoints(t, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(ids->GetId(k), surface.triangles[t][k]);
  }

  surface.triangles.push_back({0, 1, 4});
  EXPECT_THROW(write_surface_vtp(path, surface, inertial), std::invalid_argument);
}

TEST_F(VtkWriterTest, PointsAreVerticesWithTheirIntegerFields) {
  const std::vector<Vec3> points = {Vec3(1, 2, 3), Vec3(-4, 0.5, 6)};
  const fs::path path = m_dir / "orphans.vtp";
  write_points_vtp(path, points, {{"grid", {1, 0}}, {"cell", {17, 4}}});

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* polydata = reader->GetOutput();
  EXPECT_EQ(vtk_messages(), "");
  ASSERT_EQ(polydata->GetNumberOfPoints(), 2);
  ASSERT_EQ(polydata->GetNumberOfVerts(), 2);
  for (vtkIdType p = 0; p < 2; ++p) {
    EXPECT_LT((point_of(polydata->GetPoints(), p) - points[p]).norm(), 1e-14);
    EXPECT_EQ(polydata->GetCellType(p), VTK_VERTEX);
  }
  vtkDataArray* cell = polydata->GetPointData()->GetArray("cell");
  ASSERT_NE(cell, nullptr);
  EXPECT_EQ(cell->GetTuple1(0), 17);
  EXPECT_EQ(cell->GetTuple1(1), 4);
  ASSERT_NE(polydata->GetPointData()->GetArray("grid"), nullptr);
  EXPECT_EQ(polydata->GetPointData()->GetArray("grid")->GetTuple1(0), 1);

  EXPECT_THROW(write_points_vtp(path, points, {{"grid", {1}}}), std::invalid_argument);
}

TEST_F(VtkWriterTest, PvtuOfTwoPiecesReadsAsOneGrid) {
  const MeshTopology block = hex_block();
  const MeshTopology mixed = mixed_mesh();
  const MeshGeometry block_geometry = compute_geometry(block);
  const MeshGeometry mixed_geometry = compute_geometry(mixed);
  const CellFields block_fields = fields_for(block, block_geometry);
  fs::create_directory(m_dir / "grid");
  write_grid_vtu(m_dir / "grid" / "grid_0.vtu", block, block.points, block_fields);
  write_grid_vtu(m_dir / "grid" / "grid_1.vtu", mixed, mixed.points,
                 fields_for(mixed, mixed_geometry));
  write_pvtu(m_dir / "grid.pvtu", {"grid/grid_0.vtu", "grid/grid_1.vtu"}, block_fields);

  vtkNew<vtkXMLPUnstructuredGridReader> reader;
  reader->SetFileName((m_dir / "grid.pvtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  EXPECT_EQ(vtk_messages(), "");
  EXPECT_EQ(reader->GetNumberOfPieces(), 2);
  ASSERT_EQ(grid->GetNumberOfCells(), 4 + 5);
  EXPECT_EQ(grid->GetNumberOfPoints(), 18 + 16);
  EXPECT_EQ(grid->GetCellType(8), VTK_POLYHEDRON);

  vtkCellData* data = grid->GetCellData();
  ASSERT_EQ(data->GetNumberOfArrays(), 4);
  vtkDataArray* volume = data->GetArray("volume");
  vtkDataArray* centre = data->GetArray("centre");
  vtkDataArray* iblank = data->GetArray("iblank");
  auto* global_id = int64_array(data, global_id_field);
  ASSERT_NE(volume, nullptr);
  ASSERT_NE(centre, nullptr);
  ASSERT_NE(iblank, nullptr);
  ASSERT_NE(global_id, nullptr);
  EXPECT_EQ(centre->GetNumberOfComponents(), 3);
  for (vtkIdType c = 0; c < 9; ++c) {
    const bool first_piece = c < 4;
    const Index local = static_cast<Index>(first_piece ? c : c - 4);
    const MeshGeometry& g = first_piece ? block_geometry : mixed_geometry;
    EXPECT_EQ(volume->GetTuple1(c), g.cell_volume[local]) << "cell " << c;
    EXPECT_EQ(centre->GetComponent(c, 2), g.cell_centre[local].z()) << "cell " << c;
    EXPECT_EQ(iblank->GetTuple1(c), 1 - local % 3) << "cell " << c;
    EXPECT_EQ(global_id->GetValue(c), local) << "cell " << c;
  }
}

TEST_F(VtkWriterTest, PvdListsEntriesInOrderWithTheirTimes) {
  PvdCollection series;
  series.add(0.0, "vtk/background_0000.pvtu");
  series.add(0.0, "vtk/hull_0000.vtu", 1);
  series.add(0.1, "vtk/background_0001.pvtu");
  series.add(0.1, "vtk/hull_0001.vtu", 1);
  series.add(1.0 / 3.0, "vtk/a&b <\"quoted\">.vtu");  // must be escaped
  const fs::path path = m_dir / "fields.pvd";
  series.write(path);

  // Read with VTK's XML parser, independently of PvdCollection::read.
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromFile(path.c_str()));
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  ASSERT_EQ(collection->GetNumberOfNestedElements(), 5);
  for (int i = 0; i < 5; ++i) {
    vtkXMLDataElement* dataset = collection->GetNestedElement(i);
    const auto& entry = series.entries()[i];
    EXPECT_STREQ(dataset->GetName(), "DataSet");
    EXPECT_EQ(std::stod(dataset->GetAttribute("timestep")), entry.time) << i;
    EXPECT_EQ(std::string(dataset->GetAttribute("file")), entry.file) << i;
    EXPECT_EQ(std::stoi(dataset->GetAttribute("part")), entry.part) << i;
  }

  // Rewriting after each step keeps one complete collection, and read()
  // gives back exactly what was written.
  series.add(0.2, "vtk/background_0002.pvtu");
  series.write(path);
  const PvdCollection back = PvdCollection::read(path);
  ASSERT_EQ(back.entries().size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(back.entries()[i].time, series.entries()[i].time) << i;
    EXPECT_EQ(back.entries()[i].file, series.entries()[i].file) << i;
    EXPECT_EQ(back.entries()[i].part, series.entries()[i].part) << i;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(m_dir), fs::directory_iterator()), 1);
  EXPECT_THROW(series.add(std::nan(""), "x.vtu"), std::invalid_argument);
}

TEST_F(VtkWriterTest, PvdReadRejectsWhatIsNotACollection) {
  const fs::path path = m_dir / "bad.pvd";
  EXPECT_THROW(PvdCollection::read(path), InputError);  // missing
  std::ofstream(path) << "<VTKFile type=\"UnstructuredGrid\"><Collection/></VTKFile>\n";
  EXPECT_THROW(PvdCollection::read(path), InputError);
  std::ofstream(path) << "<VTKFile type=\"Collection\"><Collection>"
                         "<DataSet timestep=\"soon\" file=\"a.vtu\"/></Collection></VTKFile>\n";
  try {
    PvdCollection::read(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("soon"), std::string::npos) << message;
  }
}
