#include "sim/ComponentGrid.hpp"

#include <algorithm>
#include <numbers>
#include <regex>
#include <set>

#include "core/ClosestMatch.hpp"
#include "core/Error.hpp"
#include "grids/GridGenerators.hpp"

namespace oversea {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Default boundary type of a patch when the case does not set one: what the
// generators' patch names mean. Printed in the log, so never silent.
std::string default_boundary_type(const std::string& patch) {
  if (patch == "wall")
    return "wall";
  if (patch == "front" || patch == "back")
    return "empty";
  return "far-field";
}

RigidTransform read_transform(const CaseSection& s) {
  const Real deg = std::numbers::pi / 180.0;
  const Vec3 translation = s.optional<Vec3>("translation", Vec3::Zero());
  // Angles in degrees in files, radians inside (DESIGN.md).
  const Real yaw = s.optional<double>("yaw_deg", 0.0, Range::between(-360, 360)) * deg;
  const Real pitch = s.optional<double>("pitch_deg", 0.0, Range::between(-90, 90)) * deg;
  const Real roll = s.optional<double>("roll_deg", 0.0, Range::between(-360, 360)) * deg;
  s.finish();
  return RigidTransform::from_euler(yaw, pitch, roll, translation);
}

}  // namespace

const std::vector<std::string>& boundary_types() {
  static const std::vector<std::string> types = {
      "wall", "slip", "symmetry", "inlet", "outlet", "opening", "far-field", "empty", "overset"};
  return types;
}

std::vector<ComponentGrid> read_component_grids(const CaseSection& root) {
  std::vector<ComponentGrid> grids;
  std::set<std::string> names;
  static const std::regex name_pattern("[A-Za-z][A-Za-z0-9_-]*");
  for (const CaseSection& g : root.sections("grids")) {
    ComponentGrid grid;
    grid.name = g.required<std::string>("name");
    if (!std::regex_match(grid.name, name_pattern)) {
      throw InputError(g.where("name") + ": " + g.path() + ".name: '" + grid.name +
                       "' is not a valid grid name; expected a letter followed by letters, digits, "
                       "'_' or '-' (it names output files)");
    }
    if (!names.insert(grid.name).second) {
      throw InputError(g.where("name") + ": " + g.path() + ".name: grid name '" + grid.name +
                       "' is used twice");
    }
    if (g.has("import")) {
      throw InputError(g.where("import") + ": " + g.path() +
                       ".import: importing grids (Plot3D, Gmsh) is not available in this version; "
                       "use a generator");
    }
    const CaseSection gen = g.section("generator");
    GeneratedGrid made = generate_grid(gen, grid.name);
    grid.generator = gen.required<std::string>("type");
    grid.topology = std::move(made.topology);
    grid.body_surface = std::move(made.body_surface);
    grid.notes = std::move(made.notes);
    if (auto t = g.optional_section("transform"))
      grid.transform = read_transform(*t);

    grid.patch_types.resize(grid.topology.patches.size());
    for (std::size_t p = 0; p < grid.topology.patches.size(); ++p) {
      grid.patch_types[p] = default_boundary_type(grid.topology.patches[p].name);
    }
    if (auto patches = g.optional_section("patches")) {
      std::vector<std::string> available;
      for (const auto& p : grid.topology.patches)
        available.push_back(p.name);
      for (const std::string& key : patches->keys()) {
        const int index = grid.topology.find_patch(key);
        if (index < 0) {
          const auto near = closest_match(key, available);
          throw InputError(patches->where(key) + ": " + patches->path() + ": grid '" + grid.name +
                           "' has no patch '" + key + "'" +
                           (near ? "; did you mean '" + *near + "'?" : "") +
                           " (patches: " + join(available) + ")");
        }
        const CaseSection bc = patches->section(key);
        grid.patch_types[index] = bc.choice("type", boundary_types());
        bc.finish();
      }
      patches->finish();
    }
    g.finish();
    grid.geometry = compute_geometry(grid.topology);
    grids.push_back(std::move(grid));
  }
  return grids;
}

}  // namespace oversea
