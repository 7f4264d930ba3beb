#include "grids/GridImport.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>

#include "core/Error.hpp"
#include "grids/GmshFile.hpp"
#include "grids/GridTextReader.hpp"
#include "grids/MultiBlockGrid.hpp"
#include "grids/PatchSurface.hpp"
#include "grids/Plot3dFile.hpp"

namespace oversea {
namespace {

// Runs a reader, prefixing its errors (which name the grid file and its
// position) with the case key that named the file.
template <class Read>
auto read_at(const CaseSection& s, const std::string& key, Read&& read) {
  try {
    return read();
  } catch (const InputError& e) {
    throw InputError(s.where(key) + ": " + s.path() + "." + key + ": " + e.what());
  }
}

GeneratedGrid import_plot3d(const CaseSection& s, const std::filesystem::path& file,
                            const std::string& grid_name) {
  std::optional<Plot3dForm> form;
  if (s.has("plot3d_form")) {
    const std::string name = s.choice("plot3d_form", {"formatted", "unformatted", "binary"});
    form = name == "formatted"     ? Plot3dForm::formatted
           : name == "unformatted" ? Plot3dForm::unformatted
                                   : Plot3dForm::binary;
  }
  MultiBlockOptions o;
  o.source = file.string();
  o.default_patch = s.optional<std::string>("default_patch", o.default_patch);
  o.weld_tolerance =
      s.optional<double>("weld_tolerance", o.weld_tolerance, Range::between(1e-15, 1e-2));
  const std::string bytes = read_at(s, "file", [&] { return read_grid_file(file); });
  const Plot3dForm used = form.value_or(detect_plot3d_form(bytes));
  const auto blocks = read_at(s, "file", [&] { return parse_plot3d(bytes, file.string(), used); });

  std::map<std::pair<Index, BlockFace>, std::string> seen;
  const std::vector<std::string> faces = block_face_names();
  for (const CaseSection& p : s.optional_sections("patches")) {
    BlockFacePatch bp;
    const int block = p.required<int>("block", Range::at_least(1));
    if (static_cast<std::size_t>(block) > blocks.size()) {
      throw InputError(p.where("block") + ": " + p.path() + ".block: block " +
                       std::to_string(block) + " does not exist; " + file.string() + " has " +
                       std::to_string(blocks.size()) + " block(s), numbered from 1");
    }
    bp.block = block - 1;
    const std::string face = p.choice("face", faces);
    bp.face = static_cast<BlockFace>(std::find(faces.begin(), faces.end(), face) - faces.begin());
    bp.patch = p.required<std::string>("patch");
    if (bp.patch.empty())
      throw InputError(p.where("patch") + ": " + p.path() + ".patch: expected a patch name");
    p.finish();
    if (!seen.emplace(std::pair{bp.block, bp.face}, bp.patch).second) {
      throw InputError(p.where("face") + ": " + p.path() + ": block " + std::to_string(block) +
                       " " + face + " already goes to patch '" + seen[{bp.block, bp.face}] + "'");
    }
    o.patches.push_back(std::move(bp));
  }
  GeneratedGrid grid =
      read_at(s, "file", [&] { return make_multi_block_grid(blocks, o, grid_name); });
  grid.notes.insert(grid.notes.begin(), "imported from " + file.string() + " (Plot3D, " +
                                            to_string(used) + (form ? "" : ", told from the file") +
                                            ")");
  return grid;
}

}  // namespace

GeneratedGrid import_grid(const CaseSection& s, const std::string& grid_name,
                          const std::filesystem::path& case_directory) {
  const std::string format = s.choice("format", {"plot3d", "gmsh"});
  const std::string name = s.required<std::string>("file");
  const std::filesystem::path file = case_directory / name;
  const Real scale = s.optional<double>("scale", 1.0, Range::positive());
  GeneratedGrid grid;
  if (format == "plot3d") {
    grid = import_plot3d(s, file, grid_name);
  } else {
    for (const char* key : {"plot3d_form", "patches", "weld_tolerance"}) {
      if (s.has(key)) {
        throw InputError(s.where(key) + ": " + s.path() + "." + key +
                         ": only for format plot3d; a Gmsh file names its patches by its "
                         "physical surfaces");
      }
    }
    const std::string default_patch = s.optional<std::string>("default_patch", "boundary");
    grid = read_at(s, "file", [&] { return read_gmsh(file, default_patch, grid_name); });
    grid.notes.insert(grid.notes.begin(), "imported from " + file.string() + " (Gmsh)");
  }
  s.finish();

  if (scale != 1.0) {
    for (Vec3& x : grid.topology.points)
      x *= scale;
    std::ostringstream note;
    note << "coordinates scaled by " << scale;
    grid.notes.push_back(note.str());
  }
  if (auto wall = patch_surface(grid.topology, "wall", grid_name)) {
    if (wall->is_closed_and_oriented() && wall->enclosed_volume() > 0) {
      grid.notes.push_back("body surface: patch wall, " + std::to_string(wall->triangles.size()) +
                           " triangles, closed");
      grid.body_surface = std::move(*wall);
    } else {
      grid.notes.push_back(
          "no body surface: patch wall does not enclose a body (open, or facing the wrong way), "
          "so this grid cuts no holes in other grids");
    }
  } else {
    grid.notes.push_back("no body surface: no patch named wall, so this grid cuts no holes");
  }
  return grid;
}

}  // namespace oversea
