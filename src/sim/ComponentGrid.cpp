#include "sim/ComponentGrid.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <numbers>
#include <set>

#include "core/ClosestMatch.hpp"
#include "core/Error.hpp"
#include "grids/GridGenerators.hpp"
#include "grids/GridImport.hpp"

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
  if (patch == "symmetry" || patch == "waterplane" || patch == "centreplane")
    return "symmetry";
  return "far-field";
}

// A letter, then letters, digits, '_' or '-': safe in file names everywhere.
bool is_valid_grid_name(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0])))
    return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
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
  GridFamily family;
  if (root.has("grid_family")) {
    const std::string level = root.choice("grid_family", {"coarse", "medium", "fine"});
    family = GridFamily(level == "coarse"   ? GridLevel::coarse
                        : level == "medium" ? GridLevel::medium
                                            : GridLevel::fine);
  }
  for (const CaseSection& g : root.sections("grids")) {
    ComponentGrid grid;
    grid.name = g.required<std::string>("name");
    if (!is_valid_grid_name(grid.name)) {
      throw InputError(g.where("name") + ": " + g.path() + ".name: '" + grid.name +
                       "' is not a valid grid name; expected a letter followed by letters, digits, "
                       "'_' or '-' (it names output files)");
    }
    if (!names.insert(grid.name).second) {
      throw InputError(g.where("name") + ": " + g.path() + ".name: grid name '" + grid.name +
                       "' is used twice");
    }
    // A grid is generated or imported from a file, never both.
    const bool generated = g.has("generator"), imported = g.has("import");
    if (generated == imported) {
      throw InputError(g.where(imported ? "import" : "") + ": " + g.path() +
                       (imported ? ": give either 'generator' or 'import', not both"
                                 : ": expected 'generator' (a grid generator) or 'import' (a "
                                   "Plot3D or Gmsh grid file)"));
    }
    GeneratedGrid made;
    if (generated) {
      const CaseSection gen = g.section("generator");
      made = generate_grid(gen, grid.name, family);
      if (family.level() != GridLevel::medium)
        made.notes.insert(made.notes.begin(), family.describe());
      grid.generator = gen.required<std::string>("type");
    } else {
      // Grid files are found next to the case file, as its includes are.
      const CaseSection import = g.section("import");
      if (family.level() != GridLevel::medium) {
        throw InputError(root.where("grid_family") + ": grid_family: " + to_string(family.level()) +
                         " refines generated grids, but grid '" + grid.name +
                         "' is imported from a file; give its levels as separate files, or "
                         "leave grid_family out");
      }
      made = import_grid(import, grid.name, std::filesystem::path(g.file()).parent_path());
      grid.generator = import.required<std::string>("format") + " import";
    }
    grid.topology = std::move(made.topology);
    grid.body_surface = std::move(made.body_surface);
    grid.notes = std::move(made.notes);
    if (auto t = g.optional_section("transform"))
      grid.transform = read_transform(*t);
    if (g.has("priority"))
      grid.priority = g.required<int>("priority");
    if (g.has("body")) {
      grid.body = g.required<std::string>("body");
      if (!grid.body_surface) {
        throw InputError(g.where("body") + ": " + g.path() + ".body: grid '" + grid.name +
                         "' wraps no body (its generator makes no body surface)");
      }
    }
    if (auto m = g.optional_section("motion"))
      grid.motion = read_grid_motion(*m, grid.transform.translation);

    grid.patches.resize(grid.topology.patches.size());
    for (std::size_t p = 0; p < grid.topology.patches.size(); ++p) {
      grid.patches[p].type = default_boundary_type(grid.topology.patches[p].name);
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
        PatchSpec& spec = grid.patches[index];
        spec.type = bc.choice("type", boundary_types());
        // Only the types that use a value accept it, so a stray key is caught.
        if (spec.type == "wall" || spec.type == "inlet") {
          if (bc.has("velocity"))
            spec.velocity = bc.required<Vec3>("velocity");
        }
        if (spec.type == "inlet") {
          if (auto profile = bc.optional_section("profile")) {
            profile->choice("type", {"parabolic"});
            const Vec3 from = profile->required<Vec3>("from");
            const Vec3 to = profile->required<Vec3>("to");
            if (!((to - from).norm() > 0)) {
              throw InputError(profile->where("to") + ": " + profile->path() +
                               ".to: must differ from 'from' (the profile's span)");
            }
            if (!spec.velocity) {
              throw InputError(profile->where() + ": " + profile->path() +
                               ": a profile needs the inlet's peak 'velocity'");
            }
            profile->finish();
            spec.parabolic_span = std::array<Vec3, 2>{from, to};
          }
        }
        if (spec.type == "outlet" || spec.type == "opening" || spec.type == "far-field") {
          if (bc.has("pressure"))
            spec.pressure = bc.required<double>("pressure");
        }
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
