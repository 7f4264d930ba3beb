#include "sim/VtkWriter.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

// ---- cell fields ----------------------------------------------------------

std::string size_mismatch(const std::string& what, std::size_t got, std::size_t expected) {
  return what + " has " + std::to_string(got) + " values, expected " + std::to_string(expected);
}

// ---- XML text (.pvtu, .pvd) -------------------------------------------------

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Shortest text that reads back as the same double, independent of locale.
std::string format_double(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

const char* byte_order() {
  return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
}

// ---- VTK ------------------------------------------------------------------

int vtk_cell_type(CellShape shape) {
  switch (shape) {
    case CellShape::tetrahedron:
      return VTK_TETRA;
    case CellShape::pyramid:
      return VTK_PYRAMID;
    case CellShape::prism:
      return VTK_WEDGE;
    case CellShape::hexahedron:
      return VTK_HEXAHEDRON;
    case CellShape::polyhedron:
      return VTK_POLYHEDRON;
  }
  throw std::logic_error("vtk_cell_type: unknown cell shape");
}

// Settings shared by every XML writer: raw (not base64) appended data,
// zlib-compressed, 64-bit headers and ids so pieces over 4 GB stay readable.
template <class Writer>
void configure_xml_writer(Writer& writer) {
  writer.SetDataModeToAppended();
  writer.EncodeAppendedDataOff();
  writer.SetCompressorTypeToZLib();
  writer.SetHeaderTypeToUInt64();
  writer.SetIdTypeToInt64();
}

template <class Writer>
void write_with_vtk(Writer& writer, const std::filesystem::path& path) {
  replace_file_atomically(path, [&](const std::filesystem::path& temporary) {
    writer.SetFileName(temporary.c_str());
    // VTK reports failure through its return value and error code, not
    // exceptions; the temporary is removed when we throw here.
    if (writer.Write() != 1 || writer.GetErrorCode() != vtkErrorCode::NoError) {
      const unsigned long code = writer.GetErrorCode();
      throw InputError("cannot write '" + path.string() + "': VTK writer failed: " +
                       (code != vtkErrorCode::NoError
                            ? std::string(vtkErrorCode::GetStringFromErrorCode(code))
                            : std::string("unknown error (see VTK's message above)")));
    }
  });
}

template <class Array>
void add_cell_array(vtkCellData& data, const std::string& name, int n_components,
                    vtkIdType n_tuples, const auto& fill) {
  vtkNew<Array> array;
  array->SetName(name.c_str());
  array->SetNumberOfComponents(n_components);
  array->SetNumberOfTuples(n_tuples);
  fill(*array);
  data.AddArray(array);
}

}  // namespace

// ---- CellFields -----------------------------------------------------------

CellFields::CellFields(Index n_cells) : m_n_cells(n_cells) {
  if (n_cells < 0)
    throw std::invalid_argument("CellFields: negative cell count");
}

void CellFields::check_new(const std::string& name, std::size_t n_values) const {
  if (name.empty())
    throw std::invalid_argument("CellFields: a field needs a name");
  if (name == global_id_field) {
    throw std::invalid_argument("CellFields: '" + name +
                                "' is reserved (every grid file carries its cells' global ids)");
  }
  auto same = [&](const auto& field) { return field.name == name; };
  if (std::any_of(m_scalars.begin(), m_scalars.end(), same) ||
      std::any_of(m_vectors.begin(), m_vectors.end(), same) ||
      std::any_of(m_integers.begin(), m_integers.end(), same)) {
    throw std::invalid_argument("CellFields: field '" + name + "' added twice");
  }
  if (n_values != static_cast<std::size_t>(m_n_cells)) {
    throw std::invalid_argument("CellFields: " +
                                size_mismatch("field '" + name + "'", n_values, m_n_cells));
  }
}

void CellFields::add_scalar(const std::string& name, std::vector<double> values) {
  check_new(name, values.size());
  m_scalars.push_back({name, std::move(values)});
}

void CellFields::add_vector(const std::string& name, std::vector<Vec3> values) {
  check_new(name, values.size());
  m_vectors.push_back({name, std::move(values)});
}

void CellFields::add_integer(const std::string& name, std::vector<int> values) {
  check_new(name, values.size());
  m_integers.push_back({name, std::move(values)});
}

// ---- .vtu -----------------------------------------------------------------

void write_grid_vtu(const std::filesystem::path& path, const MeshTopology& mesh,
                    const std::vector<Vec3>& points, const CellFields& fields) {
  const Index n_cells = mesh.n_owned_cells;
  const std::string where = "write_grid_vtu('" + path.string() + "'): ";
  if (points.size() != static_cast<std::size_t>(mesh.n_points())) {
    throw std::invalid_argument(where + size_mismatch("points", points.size(), mesh.n_points()));
  }
  if (fields.n_cells() != n_cells) {
    throw std::invalid_argument(where + "fields cover " + std::to_string(fields.n_cells()) +
                                " cells, the mesh owns " + std::to_string(n_cells));
  }
  if (mesh.cell_global_ids.size() < static_cast<std::size_t>(n_cells)) {
    throw std::invalid_argument(
        where + size_mismatch("cell_global_ids", mesh.cell_global_ids.size(), n_cells));
  }

  // Keep only points of owned cells: ghost-only points would show as stray
  // vertices in ParaView and be written by two ranks.
  std::vector<vtkIdType> new_id(points.size(), -1);
  for (Index c = 0; c < n_cells; ++c) {
    for (Index k = mesh.cell_vertex_offsets[c]; k < mesh.cell_vertex_offsets[c + 1]; ++k) {
      new_id[mesh.cell_vertices[k]] = 0;
    }
  }
  vtkNew<vtkPoints> vtk_points;
  vtk_points->SetDataTypeToDouble();
  vtkIdType n_used = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (new_id[p] < 0)
      continue;
    new_id[p] = n_used++;
  }
  vtk_points->SetNumberOfPoints(n_used);
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (new_id[p] >= 0)
      vtk_points->SetPoint(new_id[p], points[p].data());
  }

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(vtk_points);
  grid->Allocate(n_cells);
  std::vector<vtkIdType> ids;
  std::vector<vtkIdType> face_stream;
  for (Index c = 0; c < n_cells; ++c) {
    ids.clear();
    for (Index k = mesh.cell_vertex_offsets[c]; k < mesh.cell_vertex_offsets[c + 1]; ++k) {
      ids.push_back(new_id[mesh.cell_vertices[k]]);
    }
    const CellShape shape = mesh.cell_shapes[c];
    if (shape != CellShape::polyhedron) {
      grid->InsertNextCell(vtk_cell_type(shape), static_cast<vtkIdType>(ids.size()), ids.data());
      continue;
    }
    // Face stream [n, v0, v1, ..., n, ...]; mesh faces point from owner to
    // neighbour, so faces this cell does not own are reversed to point out.
    face_stream.clear();
    const Index first = mesh.cell_face_offsets[c];
    const Index n_faces = mesh.cell_face_offsets[c + 1] - first;
    for (Index i = 0; i < n_faces; ++i) {
      const Index f = mesh.cell_faces[first + i];
      const Index begin = mesh.face_vertex_offsets[f];
      const Index end = mesh.face_vertex_offsets[f + 1];
      face_stream.push_back(end - begin);
      const std::size_t start = face_stream.size();
      for (Index k = begin; k < end; ++k)
        face_stream.push_back(new_id[mesh.face_vertices[k]]);
      if (mesh.owner[f] != c)
        std::reverse(face_stream.begin() + start, face_stream.end());
    }
    grid->InsertNextCell(VTK_POLYHEDRON, static_cast<vtkIdType>(ids.size()), ids.data(), n_faces,
                         face_stream.data());
  }

  vtkCellData& data = *grid->GetCellData();
  for (const auto& field : fields.scalars()) {
    add_cell_array<vtkDoubleArray>(data, field.name, 1, n_cells, [&](vtkDoubleArray& a) {
      for (Index c = 0; c < n_cells; ++c)
        a.SetValue(c, field.values[c]);
    });
  }
  for (const auto& field : fields.vectors()) {
    add_cell_array<vtkDoubleArray>(data, field.name, 3, n_cells, [&](vtkDoubleArray& a) {
      for (Index c = 0; c < n_cells; ++c)
        a.SetTypedTuple(c, field.values[c].data());
    });
  }
  for (const auto& field : fields.integers()) {
    add_cell_array<vtkIntArray>(data, field.name, 1, n_cells, [&](vtkIntArray& a) {
      for (Index c = 0; c < n_cells; ++c)
        a.SetValue(c, field.values[c]);
    });
  }
  add_cell_array<vtkTypeInt64Array>(data, global_id_field, 1, n_cells, [&](vtkTypeInt64Array& a) {
    for (Index c = 0; c < n_cells; ++c)
      a.SetValue(c, mesh.cell_global_ids[c]);
  });

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  configure_xml_writer(*writer);
  writer->SetInputData(grid);
  write_with_vtk(*writer, path);
}

// ---- .vtp -----------------------------------------------------------------

void write_surface_vtp(const std::filesystem::path& path, const SurfaceMesh& surface,
                       const std::vector<Vec3>& points) {
  const std::string where = "write_surface_vtp('" + path.string() + "'): ";
  if (points.size() != surface.points.size()) {
    throw std::invalid_argument(where +
                                size_mismatch("points", points.size(), surface.points.size()));
  }
  vtkNew<vtkPoints> vtk_points;
  vtk_points->SetDataTypeToDouble();
  vtk_points->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t p = 0; p < points.size(); ++p) {
    vtk_points->SetPoint(static_cast<vtkIdType>(p), points[p].data());
  }
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(static_cast<vtkIdType>(surface.triangles.size()),
                           3 * static_cast<vtkIdType>(surface.triangles.size()));
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k) {
      const Index v = surface.triangles[t][k];
      if (v < 0 || static_cast<std::size_t>(v) >= points.size()) {
        throw std::invalid_argument(where + "surface '" + surface.name + "' triangle " +
                                    std::to_string(t) + " refers to point " + std::to_string(v) +
                                    " of " + std::to_string(points.size()));
      }
      ids[k] = v;
    }
    triangles->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> polydata;
  polydata->SetPoints(vtk_points);
  polydata->SetPolys(triangles);

  vtkNew<vtkXMLPolyDataWriter> writer;
  configure_xml_writer(*writer);
  writer->SetInputData(polydata);
  write_with_vtk(*writer, path);
}

void write_points_vtp(const std::filesystem::path& path, const std::vector<Vec3>& points,
                      const std::vector<std::pair<std::string, std::vector<int>>>& fields) {
  const std::string where = "write_points_vtp('" + path.string() + "'): ";
  vtkNew<vtkPoints> vtk_points;
  vtk_points->SetDataTypeToDouble();
  vtk_points->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  vtkNew<vtkCellArray> vertices;
  for (std::size_t p = 0; p < points.size(); ++p) {
    vtk_points->SetPoint(static_cast<vtkIdType>(p), points[p].data());
    const vtkIdType id = static_cast<vtkIdType>(p);
    vertices->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> polydata;
  polydata->SetPoints(vtk_points);
  polydata->SetVerts(vertices);
  for (const auto& [name, values] : fields) {
    if (values.size() != points.size())
      throw std::invalid_argument(where + size_mismatch(name, values.size(), points.size()));
    vtkNew<vtkIntArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    for (std::size_t k = 0; k < values.size(); ++k)
      array->SetValue(static_cast<vtkIdType>(k), values[k]);
    polydata->GetPointData()->AddArray(array);
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  configure_xml_writer(*writer);
  writer->SetInputData(polydata);
  write_with_vtk(*writer, path);
}

// ---- .pvtu ----------------------------------------------------------------

void write_pvtu(const std::filesystem::path& path, const std::vector<std::string>& piece_files,
                const CellFields& field_layout) {
  if (piece_files.empty()) {
    throw std::invalid_argument("write_pvtu('" + path.string() + "'): no pieces");
  }
  // Declarations must match what write_grid_vtu writes: same names, types,
  // component counts and order: VTK 9.1's reader does not check them and
  // overruns its arrays on a type mismatch (seen as a crash in ParaView).
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"";
  xml += byte_order();
  xml += "\" header_type=\"UInt64\">\n";
  xml += "  <PUnstructuredGrid GhostLevel=\"0\">\n";
  xml += "    <PPoints>\n";
  xml += "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n";
  xml += "    </PPoints>\n";
  xml += "    <PCellData>\n";
  auto declare = [&](const std::string& name, const char* type, int n_components) {
    xml += "      <PDataArray type=\"";
    xml += type;
    xml += "\" Name=\"" + xml_escape(name) + "\"";
    if (n_components != 1)
      xml += " NumberOfComponents=\"" + std::to_string(n_components) + "\"";
    xml += "/>\n";
  };
  for (const auto& field : field_layout.scalars())
    declare(field.name, "Float64", 1);
  for (const auto& field : field_layout.vectors())
    declare(field.name, "Float64", 3);
  for (const auto& field : field_layout.integers())
    declare(field.name, "Int32", 1);
  declare(global_id_field, "Int64", 1);
  xml += "    </PCellData>\n";
  for (const auto& piece : piece_files) {
    if (piece.empty()) {
      throw std::invalid_argument("write_pvtu('" + path.string() + "'): empty piece file name");
    }
    xml += "    <Piece Source=\"" + xml_escape(piece) + "\"/>\n";
  }
  xml += "  </PUnstructuredGrid>\n";
  xml += "</VTKFile>\n";
  write_file_atomically(path, xml);
}

// ---- .pvd -----------------------------------------------------------------

void PvdCollection::add(double time, const std::string& relative_file, int part) {
  if (!std::isfinite(time)) {
    throw std::invalid_argument("PvdCollection::add: time of '" + relative_file +
                                "' is not finite");
  }
  if (relative_file.empty())
    throw std::invalid_argument("PvdCollection::add: empty file name");
  m_entries.push_back({time, relative_file, part});
}

void PvdCollection::write(const std::filesystem::path& path) const {
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
  xml += byte_order();
  xml += "\">\n  <Collection>\n";
  for (const Entry& e : m_entries) {
    xml += "    <DataSet timestep=\"" + format_double(e.time) + "\" group=\"\" part=\"" +
           std::to_string(e.part) + "\" file=\"" + xml_escape(e.file) + "\"/>\n";
  }
  xml += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path, xml);
}

PvdCollection PvdCollection::read(const std::filesystem::path& path) {
  const std::string where = "'" + path.string() + "': ";
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(where + "no such collection file");
  }
  // vtkXMLUtilities returns a new reference (or null on a parse error).
  auto root = std::unique_ptr<vtkXMLDataElement, void (*)(vtkXMLDataElement*)>(
      vtkXMLUtilities::ReadElementFromFile(path.c_str()),
      [](vtkXMLDataElement* e) { e->Delete(); });
  if (!root)
    throw InputError(where + "not a well-formed XML file");
  const char* type = root->GetAttribute("type");
  if (std::string_view(root->GetName() ? root->GetName() : "") != "VTKFile" || !type ||
      std::string_view(type) != "Collection") {
    throw InputError(where + "not a ParaView collection (expected <VTKFile type=\"Collection\">)");
  }
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection)
    throw InputError(where + "has no <Collection> element");

  PvdCollection result;
  int n_datasets = 0;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* dataset = collection->GetNestedElement(i);
    if (std::string_view(dataset->GetName()) != "DataSet")
      continue;
    ++n_datasets;
    const std::string which = where + "DataSet " + std::to_string(n_datasets) + ": ";
    const char* file = dataset->GetAttribute("file");
    if (!file || !*file)
      throw InputError(which + "missing attribute 'file'");
    Entry entry;
    entry.file = file;
    if (const char* time = dataset->GetAttribute("timestep")) {
      const std::string_view text(time);
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), entry.time);
      if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(entry.time)) {
        throw InputError(which + "timestep '" + std::string(text) + "' is not a finite number");
      }
    }
    if (const char* part = dataset->GetAttribute("part")) {
      const std::string_view text(part);
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), entry.part);
      if (ec != std::errc() || end != text.data() + text.size()) {
        throw InputError(which + "part '" + std::string(text) + "' is not an integer");
      }
    }
    result.m_entries.push_back(std::move(entry));
  }
  return result;
}

}  // namespace oversea
