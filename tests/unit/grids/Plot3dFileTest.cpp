// Plot3D files: our writer's files read back exactly in every form, the
// forms are told apart, files from other writers (single block, single
// precision, big-endian, Fortran exponents) are read, and every malformed
// file fails with its name and the position of the fault.
#include "grids/Plot3dFile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

#include "GridChecks.hpp"
#include "ScratchDirectory.hpp"
#include "grids/CartesianBox.hpp"
#include "grids/GridTextReader.hpp"
#include "grids/MultiBlockGrid.hpp"

namespace oversea {
namespace {

// A Cartesian box's points are numbered i fastest, as Plot3D stores them.
StructuredBlock block_of(const CartesianBoxOptions& o) {
  const GeneratedGrid box = make_cartesian_box(o, "box");
  StructuredBlock b;
  b.dims = {o.nx + 1, o.ny + 1, o.nz + 1};
  b.points = box.topology.points;
  return b;
}

// Two boxes side by side along x with the same j, k lattice on the shared
// face x = 1; the first one distorted so its cells are not boxes.
std::vector<CartesianBoxOptions> two_box_options() {
  CartesianBoxOptions a;
  a.x_min = 0, a.x_max = 1, a.y_min = 0, a.y_max = 0.5, a.z_min = 0, a.z_max = 0.25;
  a.nx = 4, a.ny = 3, a.nz = 2;
  a.y_spacing.kind = AxisSpacing::geometric;
  a.y_spacing.growth_ratio = 1.2;
  a.distortion = 0.05;
  CartesianBoxOptions b = a;
  b.x_min = 1, b.x_max = 2.5, b.nx = 3;
  b.distortion = 0;
  return {a, b};
}

std::vector<StructuredBlock> two_blocks() {
  std::vector<StructuredBlock> blocks;
  for (const auto& o : two_box_options())
    blocks.push_back(block_of(o));
  return blocks;
}

void expect_same_blocks(const std::vector<StructuredBlock>& a,
                        const std::vector<StructuredBlock>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].dims, b[k].dims);
    ASSERT_EQ(a[k].points.size(), b[k].points.size());
    for (std::size_t p = 0; p < a[k].points.size(); ++p)
      ASSERT_EQ(a[k].points[p], b[k].points[p]) << "block " << k << " point " << p;
  }
}

// Bytes of a file from another writer, built value by value.
class Bytes {
 public:
  explicit Bytes(bool big_endian = false) : m_big(big_endian) {}
  template <class T>
  Bytes& put(T v) {
    char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    if (m_big != (std::endian::native == std::endian::big))
      std::reverse(raw, raw + sizeof(T));
    m_text.append(raw, sizeof(T));
    return *this;
  }
  const std::string& text() const { return m_text; }

 private:
  bool m_big;
  std::string m_text;
};

// The unit cube's 8 corners, x then y then z of each, i fastest.
const float k_cube[3][8] = {
    {0, 1, 0, 1, 0, 1, 0, 1}, {0, 0, 1, 1, 0, 0, 1, 1}, {0, 0, 0, 0, 1, 1, 1, 1}};

void expect_unit_cube(const std::vector<StructuredBlock>& blocks) {
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].dims, (std::array<Index, 3>{2, 2, 2}));
  ASSERT_EQ(blocks[0].points.size(), 8u);
  for (int p = 0; p < 8; ++p) {
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_EQ(blocks[0].points[p][axis], k_cube[axis][p]);
  }
}

TEST(Plot3dFile, EveryFormRoundTripsTwoBlocksExactly) {
  test::ScratchDirectory dir;
  const auto blocks = two_blocks();
  for (Plot3dForm form : {Plot3dForm::formatted, Plot3dForm::unformatted, Plot3dForm::binary}) {
    SCOPED_TRACE(to_string(form));
    const auto file = dir.path() / ("two." + to_string(form));
    write_plot3d(file, blocks, form);
    EXPECT_EQ(detect_plot3d_form(read_grid_file(file)), form);
    expect_same_blocks(read_plot3d(file), blocks);
    expect_same_blocks(read_plot3d(file, form), blocks);
  }
}

TEST(Plot3dFile, TwoBlocksBecomeOneGridWithMappedPatches) {
  test::ScratchDirectory dir;
  const auto file = dir.path() / "two.p3d";
  write_plot3d(file, two_blocks(), Plot3dForm::formatted);
  MultiBlockOptions o;
  o.patches = {{0, BlockFace::imin, "inlet"},
               {1, BlockFace::imax, "outlet"},
               {0, BlockFace::kmin, "floor"},
               {1, BlockFace::kmin, "floor"}};
  o.default_patch = "sides";
  o.source = file.string();
  const GeneratedGrid grid = make_multi_block_grid(read_plot3d(file), o, "two");
  const MeshTopology& t = grid.topology;

  const auto opts = two_box_options();
  Index points = 0, cells = 0, internal = 0;
  Real volume = 0;
  for (const auto& box : opts) {
    const GeneratedGrid g = make_cartesian_box(box, "box");
    points += g.topology.n_points();
    cells += g.topology.n_cells();
    internal += g.topology.n_internal_faces();
    volume += test::total_volume(compute_geometry(g.topology));
  }
  const Index ny = opts[0].ny, nz = opts[0].nz, nx = opts[0].nx + opts[1].nx;
  EXPECT_EQ(t.n_points(), points - (ny + 1) * (nz + 1));  // the shared face's points welded
  EXPECT_EQ(t.n_cells(), cells);
  EXPECT_EQ(t.n_internal_faces(), internal + ny * nz);
  const MeshGeometry geometry = test::expect_valid_cells(t);
  EXPECT_NEAR(test::total_volume(geometry), volume, 1e-12 * volume);
  EXPECT_NEAR(volume, 2.5 * 0.5 * 0.25, 1e-12);

  ASSERT_EQ(t.patches.size(), 4u);
  EXPECT_EQ(t.patches[0].name, "inlet");
  EXPECT_EQ(t.patches[1].name, "outlet");
  EXPECT_EQ(t.patches[2].name, "floor");
  EXPECT_EQ(t.patches[3].name, "sides");
  EXPECT_EQ(t.patches[0].n_faces, ny * nz);
  EXPECT_EQ(t.patches[1].n_faces, ny * nz);
  EXPECT_EQ(t.patches[2].n_faces, nx * ny);
  EXPECT_EQ(t.patches[3].n_faces, nx * ny + 2 * nx * nz);
}

TEST(Plot3dFile, ReadsSingleBlockFilesWithoutBlockCount) {
  std::string formatted = "2 2 2\n";
  for (int axis = 0; axis < 3; ++axis)
    for (int p = 0; p < 8; ++p)
      formatted += std::to_string(static_cast<int>(k_cube[axis][p])) + (p == 7 ? "\n" : " ");
  expect_unit_cube(parse_plot3d(formatted, "cube.p3d"));

  // Fortran unformatted, single precision: [12: ni nj nk] [96: x y z].
  for (const bool big : {false, true}) {
    SCOPED_TRACE(big ? "big-endian" : "little-endian");
    Bytes b(big);
    b.put<std::int32_t>(12).put<std::int32_t>(2).put<std::int32_t>(2).put<std::int32_t>(2);
    b.put<std::int32_t>(12).put<std::int32_t>(96);
    for (int axis = 0; axis < 3; ++axis)
      for (int p = 0; p < 8; ++p)
        b.put<float>(k_cube[axis][p]);
    b.put<std::int32_t>(96);
    EXPECT_EQ(detect_plot3d_form(b.text()), Plot3dForm::unformatted);
    expect_unit_cube(parse_plot3d(b.text(), "cube.x"));
  }

  // Raw binary, double precision, told from the file size.
  Bytes raw;
  raw.put<std::int32_t>(2).put<std::int32_t>(2).put<std::int32_t>(2);
  for (int axis = 0; axis < 3; ++axis)
    for (int p = 0; p < 8; ++p)
      raw.put<double>(k_cube[axis][p]);
  EXPECT_EQ(detect_plot3d_form(raw.text()), Plot3dForm::binary);
  expect_unit_cube(parse_plot3d(raw.text(), "cube.xyz"));
}

TEST(Plot3dFile, ReadsFortranExponentsAndIgnoresUnformattedIblank) {
  std::string text = "1\n 2 2 2\n";
  for (int axis = 0; axis < 3; ++axis)
    for (int p = 0; p < 8; ++p)
      text += (k_cube[axis][p] == 1 ? " 0.1D+01" : " +0.0E+00") + std::string(p == 7 ? "\n" : "");
  expect_unit_cube(parse_plot3d(text, "cube.p3d", Plot3dForm::formatted));

  // Multi-block unformatted, double precision with an iblank array.
  Bytes b;
  b.put<std::int32_t>(4).put<std::int32_t>(1).put<std::int32_t>(4);
  b.put<std::int32_t>(12).put<std::int32_t>(2).put<std::int32_t>(2).put<std::int32_t>(2);
  b.put<std::int32_t>(12);
  b.put<std::int32_t>(8 * 28);
  for (int axis = 0; axis < 3; ++axis)
    for (int p = 0; p < 8; ++p)
      b.put<double>(k_cube[axis][p]);
  for (int p = 0; p < 8; ++p)
    b.put<std::int32_t>(1);
  b.put<std::int32_t>(8 * 28);
  expect_unit_cube(parse_plot3d(b.text(), "cube.x"));
}

TEST(Plot3dFile, MalformedFormattedFilesNameTheLine) {
  struct Case {
    const char* text;
    std::vector<const char*> needles;
  };
  const std::vector<Case> cases = {
      {"", {"bad.p3d: empty file"}},
      {"1\n2 2\n", {"bad.p3d:2:", "expected 3 block dimensions (ni nj nk)", "got 2"}},
      {"1 2\n", {"bad.p3d:1:", "block count", "got 2 values"}},
      {"2\n2 2 2\n", {"bad.p3d:2:", "end of file after the dimensions of 1 of 2 blocks"}},
      {"1\n2 2 0\n", {"bad.p3d:2:", "block 1 dimension nk is 0"}},
      {"1\n2 2 x\n", {"bad.p3d:2:", "block 1 dimension nk (an integer), got 'x'"}},
      {"0\n", {"bad.p3d:1:", "the block count is 0"}},
      // (Values long enough that the header's size check passes.)
      {"1\n2 2 2\n0.0 1.0 0.0 1.0 0.0 1.0 0.0 1.0\n0.0 0.0 1.0 1.0 0.0 0.0 1.0 1.0\n",
       {"bad.p3d:4:", "end of file in block 1 after 16 of its 24 coordinates"}},
      {"1\n2 2 2\n0.0 1.0 0.0 1.0 0.0 1.0 0.0 1.0\n0.0 0.0 1.0 abc\n",
       {"bad.p3d:4:", "block 1 y of point 4", "'abc'"}},
      {"1\n2 2 2\n0.0 1.0 0.0 1.0 0.0 1.0 0.0 nan\n0 0 1 1 0 0 1 1 0 0 0 0 1 1 1 1\n",
       {"bad.p3d:3:", "x of point 8", "finite"}},
      {"1\n2 2 2\n0 1\n", {"bad.p3d:2:", "block 1 has 2 x 2 x 2 points, more than the 4 bytes"}},
      {"1\n2 2 2\n0 1 0 1 0 1 0 1\n0 0 1 1 0 0 1 1\n0 0 0 0 1 1 1 1\n7\n",
       {"bad.p3d:6:", "unexpected value '7' after the last block"}},
      {"1\n100000 100000 100000\n0 1\n", {"bad.p3d:2:", "block 1 has 100000 x 100000 x 100000"}},
      {"3000000000\n", {"bad.p3d:1:", "block count is 3000000000"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    test::expect_input_error([&] { parse_plot3d(c.text, "bad.p3d", Plot3dForm::formatted); },
                             c.needles);
  }
}

TEST(Plot3dFile, MalformedBinaryFilesNameTheByte) {
  test::ScratchDirectory dir;
  const auto file = dir.path() / "two.x";
  write_plot3d(file, two_blocks(), Plot3dForm::unformatted);
  const std::string good = read_grid_file(file);
  auto expect_error = [&](const std::string& bytes, Plot3dForm form,
                          std::initializer_list<const char*> needles) {
    test::expect_input_error([&] { parse_plot3d(bytes, "bad.x", form); }, needles);
  };
  // Truncated in the last block's record.
  expect_error(good.substr(0, good.size() - 20), Plot3dForm::unformatted,
               {"bad.x: byte", "record 4 announces", "truncated"});
  // An end marker that differs from its start.
  std::string marker = good;
  marker[8] = 5;
  expect_error(marker, Plot3dForm::unformatted,
               {"bad.x: byte 8:", "record 1 ends with marker 5 but started with 4"});
  // A block record of the wrong length: one more block announced.
  Bytes b;
  b.put<std::int32_t>(4).put<std::int32_t>(1).put<std::int32_t>(4);
  b.put<std::int32_t>(12).put<std::int32_t>(3).put<std::int32_t>(2).put<std::int32_t>(2);
  b.put<std::int32_t>(12);
  b.put<std::int32_t>(24).put<double>(0).put<double>(0).put<double>(0).put<std::int32_t>(24);
  expect_error(b.text(), Plot3dForm::unformatted,
               {"bad.x: byte 32:", "record 3 (block 1) holds 24 bytes; expected 288"});
  expect_error(good + "xxxx", Plot3dForm::unformatted,
               {"bad.x: byte", "4 bytes after the last block"});
  expect_error(std::string("\x07\0\0\0abcdefg\x07\0\0\0", 15), Plot3dForm::unformatted,
               {"bad.x: byte 0:", "record 1 holds 7 bytes; expected 4 (the block count)"});
  // Raw binary whose size fits no reading of its header.
  Bytes raw;
  raw.put<std::int32_t>(1).put<std::int32_t>(2).put<std::int32_t>(2).put<std::int32_t>(2);
  raw.put<double>(1).put<double>(2);
  expect_error(raw.text(), Plot3dForm::binary, {"bad.x: byte 0:", "does not match the file size"});
  expect_error("abc", Plot3dForm::binary, {"bad.x: byte 3:", "end of file"});
}

TEST(Plot3dFile, MissingFileIsAnInputError) {
  test::expect_input_error([] { read_plot3d("/nonexistent/grid.p3d"); },
                           {"cannot read grid file '/nonexistent/grid.p3d'"});
}

}  // namespace
}  // namespace oversea
