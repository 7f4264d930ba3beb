#include "grids/GridGenerators.hpp"

#include <sstream>

#include "core/Error.hpp"
#include "grids/AppendageGrid.hpp"
#include "grids/BodyOfRevolution.hpp"
#include "grids/CartesianBox.hpp"
#include "grids/CircleOGrid.hpp"
#include "grids/RefinedBox.hpp"
#include "grids/ShipHullGrid.hpp"
#include "grids/SphereOGrid.hpp"
#include "grids/SubmarineMeridian.hpp"
#include "grids/SuboffMeridian.hpp"
#include "grids/WallSpacing.hpp"

namespace oversea {
namespace {

// Options that generators cannot check themselves with file positions are
// range-checked here; the generators still validate relations between options.

AxisStretching read_stretching(const CaseSection& s, const GridFamily& f) {
  AxisStretching a;
  const std::string kind = s.choice("kind", {"uniform", "geometric", "both-ends", "core"});
  if (kind == "geometric") {
    a.kind = AxisSpacing::geometric;
    a.growth_ratio = f.growth(s.required<double>("growth_ratio", Range::positive()));
  } else if (kind == "both-ends") {
    a.kind = AxisSpacing::both_ends;
    a.first_cell_height = f.spacing(s.required<double>("first_cell_height", Range::positive()));
  } else if (kind == "core") {
    // make_cartesian_box checks from/to against the box and core_cells
    // against the direction's cell count.
    a.kind = AxisSpacing::core;
    a.from = s.required<double>("from");
    a.to = s.required<double>("to");
    a.core_cells = f.count(s.required<int>("core_cells", Range::at_least(1)));
  }
  s.finish();
  return a;
}

GeneratedGrid cartesian_box(const CaseSection& s, const std::string& name, const GridFamily& f) {
  CartesianBoxOptions o;
  const Vec3 lo = s.required<Vec3>("min");
  const Vec3 hi = s.required<Vec3>("max");
  const std::vector<int> cells = s.required<std::vector<int>>("cells", Range::at_least(1));
  if (cells.size() != 3) {
    throw InputError(s.where("cells") + ": " + s.path() +
                     ".cells: expected 3 cell counts [nx, ny, nz], got " +
                     std::to_string(cells.size()));
  }
  for (int d = 0; d < 3; ++d) {
    if (!(hi[d] > lo[d])) {
      throw InputError(s.where("max") + ": " + s.path() +
                       ".max: must exceed min in every direction");
    }
  }
  o.x_min = lo.x(), o.y_min = lo.y(), o.z_min = lo.z();
  o.x_max = hi.x(), o.y_max = hi.y(), o.z_max = hi.z();
  o.nx = f.count(cells[0]), o.ny = f.count(cells[1]), o.nz = f.count(cells[2]);
  o.two_d = s.optional<bool>("two_d", false);
  o.distortion = s.optional<double>("distortion", 0.0);
  if (auto st = s.optional_section("stretching")) {
    if (auto x = st->optional_section("x"))
      o.x_spacing = read_stretching(*x, f);
    if (auto y = st->optional_section("y"))
      o.y_spacing = read_stretching(*y, f);
    if (auto z = st->optional_section("z"))
      o.z_spacing = read_stretching(*z, f);
    st->finish();
  }
  for (const CaseSection& split : s.optional_sections("split")) {
    BoxPatchSplit b;
    b.patch = split.required<std::string>("patch");
    const std::string axis = split.choice("axis", {"x", "y", "z"});
    b.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
    b.at = split.required<double>("at");
    b.below = split.required<std::string>("below");
    b.above = split.required<std::string>("above");
    split.finish();
    o.splits.push_back(b);
  }
  s.finish();
  return make_cartesian_box(o, name);
}

GeneratedGrid circle_o_grid(const CaseSection& s, const std::string& name, const GridFamily& f) {
  CircleOGridOptions o;
  o.radius = s.required<double>("radius", Range::positive());
  o.outer_radius = s.required<double>("outer_radius", Range::positive());
  o.n_around = f.count(s.required<int>("n_around", Range::at_least(4)));
  o.first_cell_height = f.spacing(s.required<double>("first_cell_height", Range::positive()));
  o.growth_ratio =
      f.growth(s.optional<double>("growth_ratio", o.growth_ratio, Range::at_least(1.0)));
  o.n_radial = f.count(s.optional<int>("n_radial", 0, Range::non_negative()));
  o.thickness = s.optional<double>("thickness", o.thickness, Range::positive());
  o.n_z = f.count(s.optional<int>("n_z", 1, Range::at_least(1)));
  s.finish();
  return make_circle_o_grid(o, name);
}

GeneratedGrid sphere_o_grid(const CaseSection& s, const std::string& name, const GridFamily& f) {
  SphereOGridOptions o;
  o.radius = s.required<double>("radius", Range::positive());
  o.outer_radius = s.required<double>("outer_radius", Range::positive());
  o.n_per_edge = f.count(s.required<int>("n_per_edge", Range::at_least(1)));
  o.first_cell_height = f.spacing(s.required<double>("first_cell_height", Range::positive()));
  o.growth_ratio =
      f.growth(s.optional<double>("growth_ratio", o.growth_ratio, Range::at_least(1.0)));
  o.n_radial = f.count(s.optional<int>("n_radial", 0, Range::non_negative()));
  s.finish();
  return make_sphere_o_grid(o, name);
}

// Runs a meridian or form builder, prefixing its errors (relations between options,
// which the key ranges cannot express) with the section's position.
template <class Build>
auto build_at(const CaseSection& s, Build&& build) {
  try {
    return build();
  } catch (const InputError& e) {
    throw InputError(s.where() + ": " + s.path() + ": " + e.what());
  }
}

// The wall-normal layer keys the body grids share: the first cell's height
// given, or chosen for a y+ (`wall_y_plus: {target, speed,
// kinematic_viscosity, length}`); returns the note saying how it was chosen.
template <class Options>
std::string read_wall_layers(const CaseSection& s, const GridFamily& f, Options& o) {
  o.outer_distance = s.required<double>("outer_distance", Range::positive());
  std::string note;
  if (s.has("wall_y_plus")) {
    if (s.has("first_cell_height")) {
      throw InputError(s.where("wall_y_plus") + ": " + s.path() +
                       ": give either first_cell_height or wall_y_plus, not both");
    }
    const CaseSection w = s.section("wall_y_plus");
    WallYPlusTarget t;
    t.y_plus = w.required<double>("target", Range::positive());
    t.speed = w.required<double>("speed", Range::positive());
    t.kinematic_viscosity = w.required<double>("kinematic_viscosity", Range::positive());
    t.length = w.required<double>("length", Range::positive());
    w.finish();
    const WallSpacing spacing =
        build_at(w, [&] { return wall_spacing_for_y_plus(t, "wall_y_plus: "); });
    o.first_cell_height = f.spacing(spacing.first_cell_height);
    note = "wall: " + spacing.describe(t);
    if (f.level() != GridLevel::medium)
      note += "; scaled by the grid family to " + std::to_string(o.first_cell_height) + " m";
  } else {
    o.first_cell_height = f.spacing(s.required<double>("first_cell_height", Range::positive()));
  }
  o.growth_ratio =
      f.growth(s.optional<double>("growth_ratio", o.growth_ratio, Range::at_least(1.0)));
  o.n_radial = f.count(s.optional<int>("n_radial", 0, Range::non_negative()));
  return note;
}

// Puts the wall spacing's note first among the grid's notes.
GeneratedGrid with_note(GeneratedGrid grid, const std::string& note) {
  if (!note.empty())
    grid.notes.insert(grid.notes.begin(), note);
  return grid;
}

// A meridian read from `profile`, with a note on where it comes from for the
// grid's log (the table's own description says only how it is sampled).
struct ProfileReading {
  RadiusProfile profile;
  std::string origin;
};

ProfileReading read_profile(const CaseSection& s) {
  const std::string type = s.choice("type", {"spheroid", "table", "suboff", "submarine"});
  if (type == "spheroid") {
    const Real a = s.required<double>("semi_axis_x", Range::positive());
    const Real b = s.required<double>("semi_axis_r", Range::positive());
    const Real x_centre = s.optional<double>("x_centre", 0.0);
    s.finish();
    return {RadiusProfile::spheroid(a, b, x_centre), ""};
  }
  if (type == "suboff") {
    const Real scale = s.optional<double>("scale", 1.0, Range::positive());
    const int samples =
        s.optional<int>("samples_per_segment", k_suboff_samples_per_segment, Range::at_least(4));
    s.finish();
    std::ostringstream origin;
    origin << "hull: DARPA SUBOFF bare hull (Groves, Huang & Chang 1989, DTRC/SHD-1298-01), "
           << "scale " << scale << " (1 = model, 24 = full scale), length " << suboff_length(scale)
           << " m";
    return {build_at(s, [&] { return suboff_meridian(scale, samples); }), origin.str()};
  }
  if (type == "submarine") {
    SubmarineMeridianOptions o;
    o.length = s.optional<double>("length", o.length, Range::positive());
    o.length_to_diameter =
        s.optional<double>("length_to_diameter", o.length_to_diameter, Range::positive());
    o.nose_fraction = s.optional<double>("nose_fraction", o.nose_fraction, Range::positive());
    o.tail_fraction = s.optional<double>("tail_fraction", o.tail_fraction, Range::positive());
    o.nose_exponent =
        s.optional<double>("nose_exponent", o.nose_exponent, Range::between(1.5, 6.0));
    o.tail_exponent =
        s.optional<double>("tail_exponent", o.tail_exponent, Range::between(1.5, 6.0));
    o.tail_cap_fraction =
        s.optional<double>("tail_cap_fraction", o.tail_cap_fraction, Range::positive());
    o.samples_per_segment =
        s.optional<int>("samples_per_segment", o.samples_per_segment, Range::at_least(4));
    s.finish();
    std::ostringstream origin;
    origin << "hull: parametric submarine, L = " << o.length << " m, L/D = " << o.length_to_diameter
           << ", nose " << o.nose_fraction << " L (exponent " << o.nose_exponent << "), tail "
           << o.tail_fraction << " L (exponent " << o.tail_exponent
           << ", cap from r = " << o.tail_cap_fraction << " R)";
    return {build_at(s, [&] { return submarine_meridian(o); }), origin.str()};
  }
  std::vector<double> x = s.required<std::vector<double>>("x");
  std::vector<double> r = s.required<std::vector<double>>("r", Range::non_negative());
  if (x.size() != r.size()) {
    throw InputError(s.where("r") + ": " + s.path() + ".r: has " + std::to_string(r.size()) +
                     " samples but x has " + std::to_string(x.size()) + "; expected one r per x");
  }
  s.finish();
  return {RadiusProfile::table(std::move(x), std::move(r)), ""};
}

GeneratedGrid body_of_revolution(const CaseSection& s, const std::string& name,
                                 const GridFamily& f) {
  BodyOfRevolutionOptions o;
  const ProfileReading profile = read_profile(s.section("profile"));
  o.n_axial = f.count(s.required<int>("n_axial", Range::at_least(2)));
  o.n_around = f.count(s.required<int>("n_around", Range::at_least(3)));
  const std::string wall_note = read_wall_layers(s, f, o);
  o.end_spacing = f.spacing(s.optional<double>("end_spacing", 0.0, Range::non_negative()));
  o.normal_smoothing =
      s.optional<double>("normal_smoothing", o.normal_smoothing, Range::non_negative());
  const std::vector<RevolutionSector> sectors = {
      RevolutionSector::full, RevolutionSector::y_positive, RevolutionSector::y_negative,
      RevolutionSector::z_positive, RevolutionSector::z_negative};
  std::vector<std::string> sector_names;
  for (RevolutionSector sector : sectors)
    sector_names.push_back(to_string(sector));
  if (s.has("sector")) {
    const std::string sector = s.choice("sector", sector_names);
    for (RevolutionSector candidate : sectors) {
      if (to_string(candidate) == sector)
        o.sector = candidate;
    }
  }
  s.finish();
  GeneratedGrid grid = with_note(make_body_of_revolution(profile.profile, o, name), wall_note);
  if (!profile.origin.empty())
    grid.notes.insert(grid.notes.begin(), profile.origin);
  return grid;
}

GeneratedGrid refined_box(const CaseSection& s, const std::string& name, const GridFamily& f) {
  RefinedBoxOptions o;
  o.min = s.required<Vec3>("min");
  o.max = s.required<Vec3>("max");
  const std::vector<int> cells = s.required<std::vector<int>>("cells", Range::at_least(1));
  if (cells.size() != 3) {
    throw InputError(s.where("cells") + ": " + s.path() +
                     ".cells: expected 3 cell counts [nx, ny, nz], got " +
                     std::to_string(cells.size()));
  }
  o.nx = f.count(cells[0]), o.ny = f.count(cells[1]), o.nz = f.count(cells[2]);
  for (const CaseSection& box : s.sections("boxes")) {
    o.boxes.push_back({box.required<Vec3>("min"), box.required<Vec3>("max"),
                       box.optional<int>("level", 0, Range::at_least(1))});
    box.finish();
  }
  s.finish();
  return build_at(s, [&] { return make_refined_box(o, name); });
}

// `sides: both | y-positive | y-negative` (default both).
HullSides read_sides(const CaseSection& s) {
  if (!s.has("sides"))
    return HullSides::both;
  const std::string sides = s.choice("sides", {"both", "y-positive", "y-negative"});
  return sides == "both"         ? HullSides::both
         : sides == "y-positive" ? HullSides::y_positive
                                 : HullSides::y_negative;
}

ShipHullForm read_ship_hull_form(const CaseSection& s) {
  ShipHullFormOptions o;
  o.length = s.optional<double>("length", o.length, Range::positive());
  o.beam = s.optional<double>("beam", o.beam, Range::non_negative());
  o.draught = s.optional<double>("draught", o.draught, Range::positive());
  o.displacement = s.optional<double>("displacement", o.displacement, Range::positive());
  o.density = s.optional<double>("density", o.density, Range::positive());
  o.block_coefficient =
      s.optional<double>("block_coefficient", o.block_coefficient, Range::between(0.3, 0.99));
  o.section_exponent =
      s.optional<double>("section_exponent", o.section_exponent, Range::between(2, 50));
  o.entrance_share =
      s.optional<double>("entrance_share", o.entrance_share, Range::between(0.05, 0.95));
  o.bow_exponent = s.optional<double>("bow_exponent", o.bow_exponent, Range::between(1.5, 6));
  o.stern_exponent = s.optional<double>("stern_exponent", o.stern_exponent, Range::between(1.5, 6));
  o.forefoot_share =
      s.optional<double>("forefoot_share", o.forefoot_share, Range::between(0.01, 1));
  o.stern_rise_share =
      s.optional<double>("stern_rise_share", o.stern_rise_share, Range::between(0.01, 1));
  if (s.has("beam") && s.has("displacement")) {
    throw InputError(s.where("displacement") + ": " + s.path() +
                     ": give either beam or displacement (the beam is solved from it), not both");
  }
  s.finish();
  return build_at(s, [&] { return ShipHullForm(o); });
}

GeneratedGrid ship_hull(const CaseSection& s, const std::string& name, const GridFamily& f) {
  const ShipHullForm form = read_ship_hull_form(s.section("hull"));
  ShipHullGridOptions o;
  o.n_axial = f.count(s.required<int>("n_axial", Range::at_least(4)));
  o.n_around = f.count(s.required<int>("n_around", Range::at_least(2)));
  const std::string wall_note = read_wall_layers(s, f, o);
  o.curvature_weight =
      s.optional<double>("curvature_weight", o.curvature_weight, Range::between(0, 0.95));
  o.pole_spreading = s.optional<double>("pole_spreading", o.pole_spreading, Range::non_negative());
  o.sides = read_sides(s);
  s.finish();
  return with_note(make_ship_hull_grid(form, o, name), wall_note);
}

AppendageForm read_appendage_form(const CaseSection& s) {
  AppendageFormOptions o;
  o.chord = s.required<double>("chord", Range::positive());
  const std::string profile =
      s.has("profile") ? s.choice("profile", {"naca", "suboff-sail", "suboff-fin"}) : "naca";
  if (profile == "naca") {
    o.thickness_ratio = s.required<double>("thickness_ratio", Range::between(0.04, 0.4));
  } else {
    o.profile = profile == "suboff-sail" ? SectionProfile::suboff_sail : SectionProfile::suboff_fin;
    if (s.has("thickness_ratio")) {
      throw InputError(s.where("thickness_ratio") + ": " + s.path() + ".thickness_ratio: the " +
                       profile + " section has its own thickness; remove the key");
    }
  }
  o.taper_axis = s.optional<double>("taper_axis", o.taper_axis, Range::between(0, 1));
  o.span = s.required<double>("span", Range::positive());
  o.taper = s.optional<double>("taper", o.taper, Range::between(0.2, 1.5));
  o.tip_cap = s.optional<double>("tip_cap", o.tip_cap, Range::non_negative());
  if (s.has("tip_cap_shape") && s.choice("tip_cap_shape", {"level", "elliptic"}) == "elliptic")
    o.tip_cap_shape = TipCapShape::elliptic;
  o.root_depth = s.optional<double>("root_depth", o.root_depth, Range::non_negative());
  o.trailing_edge_radius = s.optional<double>("trailing_edge_radius", o.trailing_edge_radius,
                                              Range::between(1e-4, 0.02));
  s.finish();
  return build_at(s, [&] { return AppendageForm(o); });
}

GeneratedGrid naca_appendage(const CaseSection& s, const std::string& name, const GridFamily& f) {
  const AppendageForm form = read_appendage_form(s.section("section"));
  AppendageGridOptions o;
  o.n_span = f.count(s.required<int>("n_span", Range::at_least(4)));
  o.n_around = s.required<int>("n_around", Range::at_least(8));
  if (o.n_around % 2 == 0)  // an odd count is reported as such by the generator
    o.n_around = f.even_count(o.n_around);
  const std::string wall_note = read_wall_layers(s, f, o);
  o.curvature_weight =
      s.optional<double>("curvature_weight", o.curvature_weight, Range::between(0, 0.95));
  o.sides = read_sides(s);
  s.finish();
  return with_note(make_appendage_grid(form, o, name), wall_note);
}

}  // namespace

std::vector<GridGeneratorEntry> grid_generators() {
  return {
      {"cartesian-box", "box of hexahedra with per-direction stretching; 2-D when two_d",
       cartesian_box},
      {"refined-box", "box of hexahedra with nested 2:1 refinement boxes, joined face to face",
       refined_box},
      {"circle-o-grid", "O-grid about a circle (2-D) or a cylinder (extruded)", circle_o_grid},
      {"sphere-o-grid", "cubed-sphere O-grid about a sphere (no pole)", sphere_o_grid},
      {"body-of-revolution", "O-grid about a body of revolution r(x) about the x axis",
       body_of_revolution},
      {"ship-hull", "grid about a full-form ship hull below the waterline (symmetry plane)",
       ship_hull},
      {"naca-appendage", "O-grid about a sail or fin: a NACA section along its span, capped",
       naca_appendage},
  };
}

GeneratedGrid generate_grid(const CaseSection& generator, const std::string& grid_name,
                            const GridFamily& family) {
  const auto entries = grid_generators();
  std::vector<std::string> names;
  for (const auto& e : entries)
    names.push_back(e.name);
  const std::string type = generator.choice("type", names);
  for (const auto& e : entries) {
    if (e.name == type)
      return e.generate(generator, grid_name, family);
  }
  throw std::logic_error("generate_grid: registry lost '" + type + "'");
}

}  // namespace oversea
