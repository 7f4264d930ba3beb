#include "grids/GmshFile.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "grids/CellOrientation.hpp"
#include "grids/FaceKey.hpp"
#include "grids/GridTextReader.hpp"
#include "mesh/MeshBuilder.hpp"

namespace oversea {
namespace {

// What the reader knows of a Gmsh element type.
struct ElementType {
  int type;
  int dim;
  int n_nodes;
  const char* name;
  std::optional<CellShape> cell;  // the volume cell it becomes
};

// First-order types the reader takes, and the higher-order ones it names in
// its refusal (Gmsh's numbering).
const std::vector<ElementType>& element_types() {
  static const std::vector<ElementType> types = {
      {15, 0, 1, "point", std::nullopt},
      {1, 1, 2, "line", std::nullopt},
      {2, 2, 3, "triangle", std::nullopt},
      {3, 2, 4, "quadrangle", std::nullopt},
      {4, 3, 4, "tetrahedron", CellShape::tetrahedron},
      {5, 3, 8, "hexahedron", CellShape::hexahedron},
      {6, 3, 6, "prism", CellShape::prism},
      {7, 3, 5, "pyramid", CellShape::pyramid},
      {8, 1, 3, "second-order line", std::nullopt},
      {9, 2, 6, "second-order triangle", std::nullopt},
      {10, 2, 9, "second-order quadrangle", std::nullopt},
      {11, 3, 10, "second-order tetrahedron", std::nullopt},
      {12, 3, 27, "second-order hexahedron", std::nullopt},
      {13, 3, 18, "second-order prism", std::nullopt},
      {14, 3, 14, "second-order pyramid", std::nullopt},
      {16, 2, 8, "second-order serendipity quadrangle", std::nullopt},
      {17, 3, 20, "second-order serendipity hexahedron", std::nullopt},
      {18, 3, 15, "second-order serendipity prism", std::nullopt},
      {19, 3, 13, "second-order serendipity pyramid", std::nullopt},
  };
  return types;
}

const ElementType* find_element_type(std::int64_t type) {
  for (const ElementType& t : element_types()) {
    if (t.type == type)
      return &t;
  }
  return nullptr;
}

// Gmsh ↔ VTK vertex order of a prism (its own inverse); the other
// first-order shapes agree.
void swap_prism_triangles(std::span<Index> v) {
  std::swap(v[1], v[2]);
  std::swap(v[4], v[5]);
}

int gmsh_type(CellShape shape) {
  switch (shape) {
    case CellShape::tetrahedron:
      return 4;
    case CellShape::hexahedron:
      return 5;
    case CellShape::prism:
      return 6;
    case CellShape::pyramid:
      return 7;
    case CellShape::polyhedron:
      break;
  }
  return 0;
}

// A surface element kept until every cell is known.
struct SurfaceElement {
  std::vector<Index> loop;  // node indices
  int entity = 0;
  std::int64_t tag = 0;
  int line = 0;
  const char* name = "";
};

class GmshReader {
 public:
  GmshReader(const std::string& text, const std::string& file, const std::string& default_patch)
      : m_r(text, file), m_file(file), m_default_patch(default_patch) {}

  GeneratedGrid read(const std::string& grid_name);

 private:
  GridTextReader m_r;
  std::string m_file;
  std::string m_default_patch;

  std::map<std::pair<int, int>, std::string> m_physical_names;      // (dim, tag) → name
  std::optional<std::map<int, std::vector<int>>> m_surface_groups;  // surface → physical tags
  std::unordered_map<std::int64_t, Index> m_node_index;             // tag → index
  std::vector<Vec3> m_nodes;
  bool m_have_nodes = false, m_have_elements = false;
  std::vector<CellShape> m_cell_shapes;
  std::vector<Index> m_cell_vertices;  // VTK order, vertex_count(shape) each
  std::vector<SurfaceElement> m_surface;
  std::map<std::string, Index> m_cells_by_type;
  Index m_reoriented = 0;
  std::vector<std::string> m_notes;

  // Messages: `expected` and `what` are text or callables that make it
  // (message_text), built only on failure, once per node or element.
  [[noreturn]] void fail(const std::string& what) const { m_r.fail(what); }
  template <class What>
  void next_line(const What& expected) {
    if (!m_r.next_line())
      fail("end of file; expected " + message_text(expected));
  }
  // The current line must hold exactly `n` values.
  template <class What>
  void expect_values(std::size_t n, const What& expected) const {
    if (m_r.tokens().size() != n) {
      fail("expected " + message_text(expected) + " (" + std::to_string(n) + " values), got " +
           std::to_string(m_r.tokens().size()));
    }
  }
  template <class What>
  std::int64_t integer(std::size_t i, const What& what, std::int64_t low = INT64_MIN,
                       std::int64_t high = INT64_MAX) const {
    return m_r.integer(m_r.tokens()[i], what, low, high);
  }
  void expect_end(const std::string& name) {
    next_line("$End" + name);
    if (m_r.tokens()[0] != "$End" + name) {
      fail("expected $End" + name + " after the section's data, got '" +
           std::string(m_r.tokens()[0]) + "' (a count in the section is wrong?)");
    }
  }
  // The section's announced count of items needing at least `bytes_each`
  // bytes must fit in the rest of the file.
  void check_count(std::int64_t count, std::size_t bytes_each, const std::string& what) const {
    if (static_cast<std::uint64_t>(count) > m_r.remaining_bytes() / bytes_each + 1) {
      fail("announces " + std::to_string(count) + " " + what + ", but only " +
           std::to_string(m_r.remaining_bytes()) + " bytes follow (truncated file or wrong count)");
    }
  }

  // The first line of $Nodes and $Elements: numbers of entity blocks and of
  // items (`item`s: nodes or elements), minimum and maximum tag. An item
  // takes at least `bytes_each` bytes, which bounds the announced count.
  std::pair<std::int64_t, std::int64_t> read_block_counts(const std::string& item,
                                                          std::size_t bytes_each) {
    next_line("the " + item + " counts (entity blocks, " + item + "s, minimum and maximum tag)");
    expect_values(
        4, "numbers of entity blocks and " + item + "s, minimum and maximum " + item + " tag");
    const std::int64_t n_blocks = integer(0, "number of entity blocks", 0);
    const std::int64_t n_items = integer(1, "number of " + item + "s", 0, INT32_MAX);
    check_count(n_items, bytes_each, item + "s");
    return {n_blocks, n_items};
  }
  // The blocks' `item`s read so far against the section's count: never
  // more, and at the end (`complete`) exactly as many.
  void check_total(std::int64_t read, std::int64_t announced, const std::string& item,
                   bool complete) const {
    if (read > announced || (complete && read != announced)) {
      fail("the " + item + " blocks hold " + (complete ? "" : "more than ") +
           std::to_string(complete ? read : announced) + " " + item + "s; the section announces " +
           std::to_string(announced));
    }
  }

  void read_format();
  void read_physical_names();
  void read_entities();
  void read_nodes();
  void read_elements();
  void skip_section(const std::string& name);
  std::string patch_of(const SurfaceElement& s);
};

void GmshReader::read_format() {
  next_line("the version line (4.1 0 8)");
  expect_values(3, "version, file type and data size, e.g. '4.1 0 8'");
  const std::string version(m_r.tokens()[0]);
  if (version != "4.1") {
    fail("MSH version " + version +
         " is not supported; expected 4.1 (in Gmsh: File > Export as 'Version 4 ASCII', or "
         "gmsh -format msh41)");
  }
  if (integer(1, "file type") != 0) {
    fail(
        "binary MSH is not supported; expected an ASCII file (file type 0; in Gmsh: "
        "Mesh.Binary = 0)");
  }
  expect_end("MeshFormat");
}

void GmshReader::read_physical_names() {
  next_line("the number of physical names");
  expect_values(1, "the number of physical names");
  const std::int64_t n = integer(0, "number of physical names", 0);
  check_count(n, 8, "physical names");
  for (std::int64_t i = 0; i < n; ++i) {
    next_line("physical name " + std::to_string(i + 1) + " of " + std::to_string(n));
    if (m_r.tokens().size() < 3)
      fail("expected dimension, tag and \"name\" of a physical group");
    const int dim = static_cast<int>(integer(0, "physical group dimension", 0, 3));
    const int tag = static_cast<int>(integer(1, "physical group tag", 1, INT32_MAX));
    const std::string_view line = m_r.line_text();
    const auto open = line.find('"'), close = line.rfind('"');
    if (open == std::string_view::npos || close == open)
      fail("expected the physical group's name in double quotes");
    const std::string name(line.substr(open + 1, close - open - 1));
    if (name.empty())
      fail("physical group " + std::to_string(tag) + " has an empty name");
    if (!m_physical_names.emplace(std::pair{dim, tag}, name).second) {
      fail("physical group " + std::to_string(tag) + " of dimension " + std::to_string(dim) +
           " is named twice");
    }
  }
  expect_end("PhysicalNames");
}

void GmshReader::read_entities() {
  next_line("the entity counts (points, curves, surfaces, volumes)");
  expect_values(4, "numbers of points, curves, surfaces and volumes");
  std::array<std::int64_t, 4> counts;
  for (int d = 0; d < 4; ++d)
    counts[d] = integer(d, "entity count", 0);
  m_surface_groups.emplace();
  for (int dim = 0; dim < 4; ++dim) {
    for (std::int64_t e = 0; e < counts[dim]; ++e) {
      static constexpr const char* names[4] = {"point", "curve", "surface", "volume"};
      next_line(std::string(names[dim]) + " entity " + std::to_string(e + 1) + " of " +
                std::to_string(counts[dim]));
      const auto& t = m_r.tokens();
      // Points: tag x y z; others: tag and a bounding box; then physical
      // tags, and (not points) bounding entities, each list after its count.
      const std::size_t n_fixed = dim == 0 ? 4 : 7;
      if (t.size() < n_fixed + 1)
        fail("expected a " + std::string(names[dim]) + " entity line (tag, coordinates, counts)");
      const int tag = static_cast<int>(integer(0, std::string(names[dim]) + " tag"));
      const std::string entity = std::string(names[dim]) + " " + std::to_string(tag);
      // Reads the count at position i, which must leave room for its list.
      auto count_at = [&](std::size_t i, const char* what) {
        if (i >= t.size())
          fail(entity + ": the line ends before its " + what);
        const auto n = integer(i, what, 0);
        if (static_cast<std::uint64_t>(n) > t.size() - i - 1) {
          fail(entity + ": " + what + " is " + std::to_string(n) + ", but only " +
               std::to_string(t.size() - i - 1) + " values follow on the line");
        }
        return static_cast<std::size_t>(n);
      };
      std::size_t i = n_fixed;
      const std::size_t n_physical = count_at(i++, "number of physical tags");
      std::vector<int> physical;
      for (std::size_t p = 0; p < n_physical; ++p)
        physical.push_back(static_cast<int>(integer(i++, "physical tag")));
      if (dim > 0)
        i += 1 + count_at(i, "number of bounding entities");
      if (i != t.size()) {
        fail(entity + ": the line has " + std::to_string(t.size()) +
             " values; its counts announce " + std::to_string(i));
      }
      if (dim == 2)
        (*m_surface_groups)[tag] = std::move(physical);
    }
  }
  expect_end("Entities");
}

void GmshReader::read_nodes() {
  if (m_have_nodes)
    fail("a second $Nodes section; expected one");
  m_have_nodes = true;
  // A node takes at least "1\n0 0 0\n".
  const auto [n_blocks, n_nodes] = read_block_counts("node", 8);
  m_nodes.reserve(static_cast<std::size_t>(n_nodes));
  m_node_index.reserve(static_cast<std::size_t>(n_nodes));
  std::vector<std::int64_t> tags;
  for (std::int64_t b = 0; b < n_blocks; ++b) {
    next_line("node block " + std::to_string(b + 1) + " of " + std::to_string(n_blocks));
    expect_values(4, "entity dimension, entity tag, parametric flag and node count of a block");
    const int dim = static_cast<int>(integer(0, "entity dimension", 0, 3));
    const bool parametric = integer(2, "parametric flag", 0, 1) == 1;
    const std::int64_t n = integer(3, "number of nodes in the block", 0);
    check_total(static_cast<std::int64_t>(m_nodes.size()) + n, n_nodes, "node", false);
    tags.clear();
    for (std::int64_t i = 0; i < n; ++i) {
      next_line([&] {
        return "node tag " + std::to_string(i + 1) + " of " + std::to_string(n) + " of the block";
      });
      expect_values(1, "one node tag per line");
      const std::int64_t tag = integer(0, "node tag", 1);
      if (!m_node_index.emplace(tag, static_cast<Index>(m_nodes.size() + i)).second)
        fail("node tag " + std::to_string(tag) + " listed twice");
      tags.push_back(tag);
    }
    const std::size_t n_values = 3 + (parametric ? std::min(dim, 3) : 0);
    for (std::int64_t i = 0; i < n; ++i) {
      auto node = [&] { return "node " + std::to_string(tags[i]); };
      next_line([&] { return "the coordinates of " + node(); });
      expect_values(n_values, [&] {
        return (n_values > 3 ? "x y z and parametric coordinates of " : "x y z of ") + node();
      });
      Vec3 x;
      for (int k = 0; k < 3; ++k)
        x[k] = m_r.real(m_r.tokens()[k], [&] { return "coordinate of " + node(); });
      m_nodes.push_back(x);
    }
  }
  check_total(static_cast<std::int64_t>(m_nodes.size()), n_nodes, "node", true);
  expect_end("Nodes");
}

void GmshReader::read_elements() {
  if (!m_have_nodes)
    fail("$Elements before $Nodes; expected the nodes first");
  if (m_have_elements)
    fail("a second $Elements section; expected one");
  m_have_elements = true;
  // An element takes at least "1 2\n".
  const auto [n_blocks, n_elements] = read_block_counts("element", 4);
  std::unordered_set<std::int64_t> element_tags;
  element_tags.reserve(static_cast<std::size_t>(n_elements));
  std::int64_t n_read = 0;
  std::vector<Index> v;
  for (std::int64_t b = 0; b < n_blocks; ++b) {
    next_line("element block " + std::to_string(b + 1) + " of " + std::to_string(n_blocks));
    expect_values(4, "entity dimension, entity tag, element type and element count of a block");
    const int dim = static_cast<int>(integer(0, "entity dimension", 0, 3));
    const int entity = static_cast<int>(integer(1, "entity tag"));
    const std::int64_t type_number = integer(2, "element type");
    const std::int64_t n = integer(3, "number of elements in the block", 0);
    n_read += n;
    check_total(n_read, n_elements, "element", false);
    const ElementType* type = find_element_type(type_number);
    if (dim <= 1) {
      // Points and lines carry nothing for a volume grid.
      for (std::int64_t i = 0; i < n; ++i) {
        next_line([&] {
          return "element " + std::to_string(i + 1) + " of " + std::to_string(n) + " of the block";
        });
      }
      continue;
    }
    const char* expected = dim == 3 ? "4 (tetrahedron), 5 (hexahedron), 6 (prism) or 7 (pyramid)"
                                    : "2 (triangle) or 3 (quadrangle)";
    if (!type) {
      fail("unknown element type " + std::to_string(type_number) + " in a " + std::to_string(dim) +
           "-D block; expected " + expected);
    }
    if (type->dim != dim) {
      fail("element type " + std::to_string(type_number) + " (" + type->name + ") in a " +
           std::to_string(dim) + "-D block; expected " + expected);
    }
    if (std::string_view(type->name).starts_with("second-order")) {
      fail("element type " + std::to_string(type_number) + " (" + type->name +
           ") is not supported; expected first-order elements (in Gmsh: Mesh > Set order 1, or "
           "gmsh -order 1)");
    }
    for (std::int64_t i = 0; i < n; ++i) {
      next_line([&] {
        return std::string(type->name) + " " + std::to_string(i + 1) + " of " + std::to_string(n) +
               " of the block";
      });
      expect_values(1 + type->n_nodes, [&] {
        return "the element tag and " + std::to_string(type->n_nodes) + " node tags of a " +
               type->name;
      });
      const std::int64_t tag = integer(0, "element tag", 1);
      if (!element_tags.insert(tag).second)
        fail("element tag " + std::to_string(tag) + " listed twice");
      v.clear();
      for (int k = 0; k < type->n_nodes; ++k) {
        const std::int64_t node = integer(1 + k, "node tag");
        const auto it = m_node_index.find(node);
        if (it == m_node_index.end()) {
          fail(std::string(type->name) + " " + std::to_string(tag) + ": node " +
               std::to_string(node) + " is not in $Nodes");
        }
        v.push_back(it->second);
      }
      if (has_repeated_vertex(v)) {
        fail(std::string(type->name) + " " + std::to_string(tag) +
             " lists a node twice; expected distinct nodes");
      }
      if (!type->cell) {
        m_surface.push_back({v, entity, tag, m_r.line(), type->name});
        continue;
      }
      const CellShape shape = *type->cell;
      if (shape == CellShape::prism)
        swap_prism_triangles(v);
      std::array<Vec3, 8> x;
      for (std::size_t k = 0; k < v.size(); ++k)
        x[k] = m_nodes[v[k]];
      const Real volume = signed_cell_volume(shape, std::span(x.data(), v.size()));
      Vec3 lo = x[0], hi = x[0];
      for (std::size_t k = 1; k < v.size(); ++k) {
        lo = lo.cwiseMin(x[k]);
        hi = hi.cwiseMax(x[k]);
      }
      // Flat to round-off: no orientation to trust.
      if (!(std::abs(volume) > 1e-12 * std::pow((hi - lo).maxCoeff(), 3))) {
        fail(std::string(type->name) + " " + std::to_string(tag) +
             " has zero volume; expected a valid cell");
      }
      if (volume < 0) {
        mirror_cell(shape, v);
        ++m_reoriented;
      }
      m_cell_shapes.push_back(shape);
      m_cell_vertices.insert(m_cell_vertices.end(), v.begin(), v.end());
      ++m_cells_by_type[type->name];
    }
  }
  check_total(n_read, n_elements, "element", true);
  expect_end("Elements");
}

void GmshReader::skip_section(const std::string& name) {
  if (name == "PartitionedEntities" || name == "GhostElements") {
    fail(
        "a partitioned mesh is not supported; expected a whole mesh (in Gmsh: save without "
        "partitions, Mesh.PartitionSplitMeshFiles = 0 and no partitioning)");
  }
  const int start = m_r.line();
  while (true) {
    if (!m_r.next_line())
      fail("end of file; expected $End" + name + " closing the section opened at line " +
           std::to_string(start));
    if (m_r.tokens()[0] == "$End" + name)
      break;
  }
  m_notes.push_back("skipped section $" + name + " (line " + std::to_string(start) + ")" +
                    (name == "Periodic" ? ": periodic surfaces are read as ordinary patches" : ""));
}

std::string GmshReader::patch_of(const SurfaceElement& s) {
  if (!m_surface_groups)
    return m_default_patch;
  const auto it = m_surface_groups->find(s.entity);
  if (it == m_surface_groups->end()) {
    throw InputError(m_file + ":" + std::to_string(s.line) + ": $Elements: " + s.name + " " +
                     std::to_string(s.tag) + " is on surface " + std::to_string(s.entity) +
                     ", which is not in $Entities");
  }
  if (it->second.empty())
    return m_default_patch;
  const int group = it->second.front();
  const auto name = m_physical_names.find({2, group});
  return name != m_physical_names.end() ? name->second : "physical_" + std::to_string(group);
}

GeneratedGrid GmshReader::read(const std::string& grid_name) {
  bool first = true;
  while (m_r.next_line()) {
    const std::string header(m_r.tokens()[0]);
    m_r.set_context("");
    if (header.size() < 2 || header[0] != '$' || m_r.tokens().size() != 1)
      fail("expected a section header such as $Nodes, got '" + std::string(m_r.line_text()) + "'");
    m_r.set_context(header);
    const std::string name = header.substr(1);
    if (first && name != "MeshFormat")
      fail("expected $MeshFormat first (a Gmsh .msh file starts with it)");
    first = false;
    if (name == "MeshFormat")
      read_format();
    else if (name == "PhysicalNames")
      read_physical_names();
    else if (name == "Entities")
      read_entities();
    else if (name == "Nodes")
      read_nodes();
    else if (name == "Elements")
      read_elements();
    else if (name.starts_with("End"))
      fail("'" + header + "' closes no open section");
    else
      skip_section(name);
  }
  if (first)
    throw InputError(m_file + ": empty file; expected a Gmsh MSH 4.1 mesh");
  for (const auto& [section, present] :
       {std::pair{"$Nodes", m_have_nodes}, std::pair{"$Elements", m_have_elements}}) {
    if (!present) {
      throw InputError(m_file + ": no " + section + " section; expected $MeshFormat, $Entities, " +
                       "$Nodes and $Elements (MSH 4.1)");
    }
  }
  if (m_cell_shapes.empty()) {
    throw InputError(m_file + ": no volume elements; expected tetrahedra, hexahedra, prisms or " +
                     "pyramids (a 3-D mesh)");
  }
  if (!m_surface_groups)
    m_notes.push_back("no $Entities section: every boundary face goes to patch '" +
                      m_default_patch + "'");

  // Keep only the nodes that cells use, in file order.
  std::vector<Index> point_of(m_nodes.size(), -1);
  for (Index v : m_cell_vertices)
    point_of[v] = 0;
  MeshBuilder builder;
  for (std::size_t n = 0; n < m_nodes.size(); ++n) {
    if (point_of[n] == 0)
      point_of[n] = builder.add_point(m_nodes[n]);
  }
  for (Index& v : m_cell_vertices)
    v = point_of[v];
  // Calls visit(face) for every face of every cell, as a vertex loop.
  auto for_each_cell_face = [&](auto&& visit) {
    std::size_t offset = 0;
    for (CellShape shape : m_cell_shapes) {
      const std::span<const Index> cell(m_cell_vertices.data() + offset, vertex_count(shape));
      for (const auto& face : local_faces(shape)) {
        std::array<Index, 4> loop;
        for (std::size_t k = 0; k < face.size(); ++k)
          loop[k] = cell[face[k]];
        visit(std::span<const Index>(loop.data(), face.size()));
      }
      offset += cell.size();
    }
  };
  for (std::size_t c = 0, offset = 0; c < m_cell_shapes.size(); ++c) {
    const Index n = vertex_count(m_cell_shapes[c]);
    builder.add_cell(m_cell_shapes[c], std::span(m_cell_vertices.data() + offset, n));
    offset += n;
  }
  // How many cells have each face: 1 on the boundary, 2 inside; a boundary
  // face a surface element has named is marked k_named.
  constexpr int k_named = -1;
  std::unordered_map<FaceKey, int, FaceKeyHash> uses;
  uses.reserve(4 * m_cell_shapes.size());
  for_each_cell_face([&](std::span<const Index> face) { ++uses[face_key(face)]; });

  // Surface elements on the volume's boundary name their faces' patches.
  std::map<std::string, Index> interior, repeated;
  for (SurfaceElement& s : m_surface) {
    for (Index& v : s.loop) {
      v = point_of[v];
      if (v < 0) {
        throw InputError(m_file + ":" + std::to_string(s.line) + ": $Elements: " + s.name + " " +
                         std::to_string(s.tag) +
                         " is not a face of any volume element (a node of it is in no cell)");
      }
    }
    const auto it = uses.find(face_key(s.loop));
    if (it == uses.end()) {
      throw InputError(m_file + ":" + std::to_string(s.line) + ": $Elements: " + s.name + " " +
                       std::to_string(s.tag) + " (surface " + std::to_string(s.entity) +
                       ") is not a face of any volume element");
    }
    const std::string patch = patch_of(s);
    if (it->second == 2) {
      ++interior[patch];
    } else if (it->second == k_named) {
      ++repeated[patch];
    } else {
      builder.add_boundary_face(s.loop, patch);
      it->second = k_named;
    }
  }
  Index n_default = 0;
  for_each_cell_face([&](std::span<const Index> face) {
    if (uses.at(face_key(face)) == 1) {
      builder.add_boundary_face(face, m_default_patch);
      ++n_default;
    }
  });

  GeneratedGrid grid;
  try {
    grid.topology = builder.build(grid_name);
  } catch (const InputError& e) {
    throw InputError(m_file + ": " + e.what());
  }
  std::ostringstream summary;
  summary << "Gmsh MSH 4.1: " << grid.topology.n_points() << " nodes, " << m_cell_shapes.size()
          << " volume elements (";
  bool comma = false;
  for (const auto& [name, count] : m_cells_by_type) {
    summary << (comma ? ", " : "") << name << ": " << count;
    comma = true;
  }
  summary << "), " << m_surface.size() << " surface elements";
  grid.notes.push_back(summary.str());
  if (n_default > 0) {
    grid.notes.push_back(std::to_string(n_default) +
                         " boundary faces in no physical surface: patch '" + m_default_patch + "'");
  }
  if (m_reoriented > 0) {
    grid.notes.push_back(std::to_string(m_reoriented) +
                         " cells stored inverted, reordered to positive volume");
  }
  for (const auto& [patch, count] : interior) {
    grid.notes.push_back(std::to_string(count) + " faces of physical surface '" + patch +
                         "' lie inside the volume: ignored");
  }
  for (const auto& [patch, count] : repeated) {
    grid.notes.push_back(std::to_string(count) + " faces of physical surface '" + patch +
                         "' were already in another surface: kept in the first");
  }
  for (auto& note : m_notes)
    grid.notes.push_back(std::move(note));
  return grid;
}

// Shortest text that reads back to the same double.
void put_real(std::string& out, Real x) {
  char buffer[32];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

void put_box(std::string& out, const Vec3& lo, const Vec3& hi) {
  for (const Vec3* corner : {&lo, &hi}) {
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      put_real(out, (*corner)[k]);
    }
  }
}

}  // namespace

GeneratedGrid parse_gmsh(const std::string& text, const std::string& file,
                         const std::string& default_patch, const std::string& grid_name) {
  return GmshReader(text, file, default_patch).read(grid_name);
}

GeneratedGrid read_gmsh(const std::filesystem::path& file, const std::string& default_patch,
                        const std::string& grid_name) {
  return parse_gmsh(read_grid_file(file), file.string(), default_patch, grid_name);
}

void write_gmsh(const std::filesystem::path& file, const MeshTopology& t) {
  const std::string where = "write_gmsh '" + file.string() + "': ";
  const std::size_t n_patches = t.patches.size();
  for (const Patch& p : t.patches) {
    if (p.name.find('"') != std::string::npos)
      throw InputError(where + "patch name '" + p.name + "' has a double quote");
  }
  // Element blocks: one per patch and face size, one per cell shape.
  struct Block {
    int dim, entity, type;
    std::vector<Index> items;  // faces or cells
  };
  std::vector<Block> blocks;
  for (std::size_t p = 0; p < n_patches; ++p) {
    for (const Index size : {3, 4}) {
      Block b{2, static_cast<int>(p + 1), size == 3 ? 2 : 3, {}};
      const Patch& patch = t.patches[p];
      for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
        if (t.face_size(f) != 3 && t.face_size(f) != 4) {
          throw InputError(where + "patch '" + patch.name + "' has a face of " +
                           std::to_string(t.face_size(f)) + " vertices; MSH takes 3 or 4");
        }
        if (t.face_size(f) == size)
          b.items.push_back(f);
      }
      if (!b.items.empty())
        blocks.push_back(std::move(b));
    }
  }
  for (const CellShape shape :
       {CellShape::tetrahedron, CellShape::hexahedron, CellShape::prism, CellShape::pyramid}) {
    Block b{3, 1, gmsh_type(shape), {}};
    for (Index c = 0; c < t.n_cells(); ++c) {
      if (t.cell_shapes[c] == shape)
        b.items.push_back(c);
    }
    if (!b.items.empty())
      blocks.push_back(std::move(b));
  }
  if (std::any_of(t.cell_shapes.begin(), t.cell_shapes.end(),
                  [](CellShape s) { return s == CellShape::polyhedron; })) {
    throw InputError(where + "the grid has polyhedral cells, which MSH cannot store");
  }

  std::string out = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n";
  out += std::to_string(n_patches + 1) + "\n";
  for (std::size_t p = 0; p < n_patches; ++p)
    out += "2 " + std::to_string(p + 1) + " \"" + t.patches[p].name + "\"\n";
  out += "3 " + std::to_string(n_patches + 1) + " \"volume\"\n$EndPhysicalNames\n";

  // Entities: one surface per patch (its physical group has the same tag),
  // one volume bounded by them; bounding boxes as Gmsh writes them.
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (!t.points.empty()) {
    lo = hi = t.points[0];
    for (const Vec3& x : t.points) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  out += "$Entities\n0 0 " + std::to_string(n_patches) + " 1\n";
  for (std::size_t p = 0; p < n_patches; ++p) {
    const Patch& patch = t.patches[p];
    Vec3 plo = lo, phi = hi;
    if (patch.n_faces > 0) {
      plo = phi = t.points[t.face_vertices[t.face_vertex_offsets[patch.first_face]]];
      for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
        for (Index k = t.face_vertex_offsets[f]; k < t.face_vertex_offsets[f + 1]; ++k) {
          plo = plo.cwiseMin(t.points[t.face_vertices[k]]);
          phi = phi.cwiseMax(t.points[t.face_vertices[k]]);
        }
      }
    }
    out += std::to_string(p + 1);
    put_box(out, plo, phi);
    out += " 1 " + std::to_string(p + 1) + " 0\n";
  }
  out += "1";
  put_box(out, lo, hi);
  out += " 1 " + std::to_string(n_patches + 1) + " " + std::to_string(n_patches);
  for (std::size_t p = 0; p < n_patches; ++p)
    out += " " + std::to_string(p + 1);
  out += "\n$EndEntities\n";

  // Nodes, all in the volume entity.
  const std::string n_points = std::to_string(t.n_points());
  out += "$Nodes\n1 " + n_points + " 1 " + n_points + "\n3 1 0 " + n_points + "\n";
  for (Index p = 0; p < t.n_points(); ++p)
    out += std::to_string(p + 1) + "\n";
  for (const Vec3& x : t.points) {
    for (int k = 0; k < 3; ++k) {
      put_real(out, x[k]);
      out += k < 2 ? ' ' : '\n';
    }
  }
  out += "$EndNodes\n";

  std::size_t n_elements = 0;
  for (const Block& b : blocks)
    n_elements += b.items.size();
  out += "$Elements\n" + std::to_string(blocks.size()) + " " + std::to_string(n_elements) + " 1 " +
         std::to_string(n_elements) + "\n";
  std::size_t tag = 0;
  std::vector<Index> v;
  for (const Block& b : blocks) {
    out += std::to_string(b.dim) + " " + std::to_string(b.entity) + " " + std::to_string(b.type) +
           " " + std::to_string(b.items.size()) + "\n";
    for (Index item : b.items) {
      if (b.dim == 2) {
        v.assign(t.face_vertices.begin() + t.face_vertex_offsets[item],
                 t.face_vertices.begin() + t.face_vertex_offsets[item + 1]);
      } else {
        v.assign(t.cell_vertices.begin() + t.cell_vertex_offsets[item],
                 t.cell_vertices.begin() + t.cell_vertex_offsets[item + 1]);
        if (t.cell_shapes[item] == CellShape::prism)
          swap_prism_triangles(v);
      }
      out += std::to_string(++tag);
      for (Index x : v)
        out += " " + std::to_string(x + 1);
      out += "\n";
    }
  }
  out += "$EndElements\n";
  write_file_atomically(file, out);
}

}  // namespace oversea
