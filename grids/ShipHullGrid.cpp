#include "grids/ShipHullGrid.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <vector>

#include "core/Error.hpp"
#include "grids/EqualMeasure.hpp"
#include "grids/PolarGrid.hpp"
#include "grids/WallClustering.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;
constexpr int k_samples = 8192;

void validate(const ShipHullGridOptions& o, const std::string& where) {
  std::ostringstream m;
  if (o.n_axial < 4) {
    m << "n_axial (" << o.n_axial << ") must be at least 4";
  } else if (o.n_around < 2) {
    m << "n_around (" << o.n_around << ") must be at least 2";
  } else if (!(std::isfinite(o.outer_distance) && o.outer_distance > 0)) {
    m << "outer_distance (" << o.outer_distance << " m) must be positive";
  } else if (o.n_radial < 0) {
    m << "n_radial (" << o.n_radial << ") must be 0 (derive from growth_ratio) or positive";
  } else if (!(o.curvature_weight >= 0 && o.curvature_weight < 1)) {
    m << "curvature_weight (" << o.curvature_weight << ") must lie in [0, 1)";
  } else if (!(std::isfinite(o.pole_spreading) && o.pole_spreading >= 0)) {
    m << "pole_spreading (" << o.pole_spreading << ") must be 0 (straight offsets) or positive";
  } else {
    return;
  }
  throw InputError(where + m.str());
}

// Stations x_i from bow to stern, spaced by a blend of length and of the
// turning of the waterline in plan and of the keel in profile.
std::vector<Real> stations(const ShipHullForm& form, Index n_axial, Real weight, Real grading) {
  return stations_by_turning(0.0, form.length(), n_axial, weight, grading, [&](Real x) {
    return std::pair{form.half_breadth_slope(x), form.depth_slope(x)};
  });
}

// Section angles θ_k ∈ [0, π] at station x, k = 0 … n_whole, spaced by a
// blend of arc length and of the turning of the section's normal. The share
// by length shrinks with the section toward the poles: there the whole
// section is smaller than the outer layers' distance from it, and points
// spaced along its nearly flat sides, whose normals hardly differ, would stay
// bunched in the offset layers while the bilge's normals fan out.
std::vector<Real> section_angles(const ShipHullForm& form, Real x, Index n_whole,
                                 Real curvature_weight) {
  const Real size = form.half_breadth(x) / (0.5 * form.beam()) * form.depth(x) / form.draught();
  const Real weight = 1 - (1 - curvature_weight) * size;
  const Real n = form.section_exponent(x);
  const Real grading = std::max(1.0, n / 2);
  std::vector<Real> theta(2 * k_samples + 1), s(2 * k_samples + 1), m(2 * k_samples + 1);
  for (int q = 0; q <= 2 * k_samples; ++q) {
    const Real t = static_cast<Real>(q) / k_samples;  // two quadrants, graded in each
    theta[q] = t <= 1 ? 0.5 * pi * end_graded(t, grading)
                      : 0.5 * pi + 0.5 * pi * end_graded(t - 1, grading);
  }
  theta[k_samples] = 0.5 * pi;
  theta.back() = pi;
  Vec3 previous = form.point(x, 0.0);
  s[0] = 0;
  std::vector<Real> beta(theta.size());
  for (std::size_t q = 0; q < theta.size(); ++q) {
    const Vec3 p = form.point(x, theta[q]);
    if (q > 0)
      s[q] = s[q - 1] + (p - previous).norm();
    previous = p;
    const Vec3 normal = form.normal(x, theta[q]);
    beta[q] = std::atan2(normal.z(), normal.y());
  }
  beta.front() = 0;
  beta[k_samples] = 0.5 * pi;
  beta.back() = pi;
  for (std::size_t q = 0; q < theta.size(); ++q) {
    m[q] = weight * beta[q] / pi + (1 - weight) * s[q] / s.back();
    if (q > 0)
      m[q] = std::max(m[q], m[q - 1]);
  }
  return equal_measure(theta, m, n_whole);
}

// Offset direction n + lean · r, normalised: r is the unit vector of the
// wall normal n's part across the axis, so the line turns away from the axis
// in the plane of n and the axis (0, and the poles, whose normal is the axis:
// along n). Points on the waterplane (n_z = 0) and on the centreplane
// (n_y = 0) keep their line in that plane.
Vec3 leaned_direction(const Vec3& n, Real lean) {
  const Vec3 across(0, n.y(), n.z());
  const Real size = across.norm();
  if (lean == 0 || size == 0)
    return n;
  return (n + (lean / size) * across).normalized();
}

}  // namespace

std::string to_string(HullSides sides) {
  switch (sides) {
    case HullSides::both:
      return "both";
    case HullSides::y_positive:
      return "y-positive";
    case HullSides::y_negative:
      return "y-negative";
  }
  return "?";
}

GeneratedGrid make_ship_hull_grid(const ShipHullForm& form, const ShipHullGridOptions& options,
                                  const std::string& grid_name) {
  const std::string where = "grid '" + grid_name + "': ";
  validate(options, where);
  GeneratedGrid grid;

  const Index n_axial = options.n_axial;
  const bool one_side = options.sides != HullSides::both;
  const Index n_whole = one_side ? 2 * options.n_around : options.n_around;
  const Index k_first = options.sides == HullSides::y_negative ? options.n_around : 0;
  const std::vector<Real> x =
      stations(form, n_axial, options.curvature_weight, std::max(2.0, form.largest_end_exponent()));
  std::vector<std::vector<Real>> theta(static_cast<std::size_t>(n_axial + 1));
  for (Index i = 1; i < n_axial; ++i)
    theta[i] = section_angles(form, x[i], n_whole, options.curvature_weight);

  const WallClustering layers =
      wall_normal_layers(options.outer_distance, options.first_cell_height, options.growth_ratio,
                         options.n_radial, where + "normal layers: ");
  const std::vector<Real> d = layers.coordinates();

  auto wall = [&](Index i, Index k_whole) -> std::pair<Vec3, Vec3> {
    if (i == 0 || i == n_axial) {
      const Real xi = i == 0 ? 0.0 : form.length();
      return {Vec3(xi, 0, 0), form.normal(xi, 0.0)};
    }
    const Real t = theta[i][k_whole];
    return {form.point(x[i], t), form.normal(x[i], t)};
  };

  // Grid lines marched layer by layer along the leaning directions, taken at
  // mid-layer (second order in the layer thickness); the first layer along
  // the exact normal, for y+ and the wall functions. The lean grows linearly
  // with d so that a ring next to a pole, whose radius grows like d times the
  // small angle of its normals off the axis, keeps its cells' width in
  // proportion to the layers' thickness (which grows like d too); a lean
  // growing like d² left the middle layers nearly as thin as before (on the
  // demo's grid 0.058 times as wide around as deep, against 0.039 straight
  // and 0.086 linear).
  const Index n_radial = layers.n_layers();
  const Index ring = options.n_around + 1;
  std::vector<Vec3> lines(static_cast<std::size_t>((n_axial + 1) * ring * (n_radial + 1)));
  auto line_point = [&](Index i, Index j, Index k) -> Vec3& {
    return lines[static_cast<std::size_t>((i * ring + k) * (n_radial + 1) + j)];
  };
  Real max_turn = 0;  // largest angle between a line and its wall normal [rad]
  for (Index i = 0; i <= n_axial; ++i) {
    for (Index k = 0; k < ring; ++k) {
      const auto [p, n] = wall(i, k_first + k);
      line_point(i, 0, k) = p;
      for (Index j = 0; j < n_radial; ++j) {
        const Real mid = 0.5 * (d[j] + d[j + 1]) / options.outer_distance;  // d / outer_distance
        const Real lean = j == 0 ? 0.0 : options.pole_spreading * mid;
        const Vec3 m = leaned_direction(n, lean);
        line_point(i, j + 1, k) = line_point(i, j, k) + (d[j + 1] - d[j]) * m;
        max_turn = std::max(max_turn, std::acos(std::clamp(m.dot(n), -1.0, 1.0)));
      }
    }
  }

  PolarGridLayout layout;
  layout.n_axial = n_axial;
  layout.n_around = options.n_around;
  layout.n_radial = n_radial;
  layout.closed_ring = false;
  layout.first_side_patch = options.sides == HullSides::y_negative ? "centreplane" : "waterplane";
  layout.last_side_patch = options.sides == HullSides::y_positive ? "centreplane" : "waterplane";
  try {
    grid.topology = build_polar_grid(
        layout, [&](Index i, Index j, Index k) { return line_point(i, j, k); }, grid_name, where);
  } catch (const InputError& e) {
    if (options.pole_spreading == 0)
      throw;
    std::ostringstream m;
    m << e.what() << "; or lower pole_spreading (" << options.pole_spreading
      << "), which leans the lines off the wall normals";
    throw InputError(m.str());
  }

  // The whole hull, both sides, then its waterplane: the waterline points
  // (k = 0 and n_whole) of every station, joined across.
  PolarGridLayout hull_layout = layout;
  hull_layout.n_around = n_whole;
  SurfaceMesh body = polar_surface(
      hull_layout, [&](Index i, Index k) { return wall(i, k).first; }, grid_name);
  const Real wetted_area = body.area();
  auto waterline = [&](Index i, Index k) { return 1 + (i - 1) * (n_whole + 1) + k; };
  const Index bow = 0, stern = static_cast<Index>(body.points.size()) - 1;
  auto add_lid = [&](std::array<Index, 3> t) {
    const Vec3 normal =
        (body.points[t[1]] - body.points[t[0]]).cross(body.points[t[2]] - body.points[t[0]]);
    if (normal.z() > 0)  // out of the hull is up, −z
      std::swap(t[1], t[2]);
    body.triangles.push_back(t);
  };
  add_lid({bow, waterline(1, 0), waterline(1, n_whole)});
  for (Index i = 1; i + 1 < n_axial; ++i) {
    add_lid({waterline(i, 0), waterline(i + 1, 0), waterline(i + 1, n_whole)});
    add_lid({waterline(i, 0), waterline(i + 1, n_whole), waterline(i, n_whole)});
  }
  add_lid({stern, waterline(n_axial - 1, 0), waterline(n_axial - 1, n_whole)});
  const Real volume = body.enclosed_volume();
  const Vec3 cb = body.enclosed_centroid();
  grid.body_surface = std::move(body);

  std::ostringstream layer_note, station_note, body_note;
  grid.notes.push_back(form.describe());
  station_note << "stations: " << n_axial << " bow to stern, " << options.n_around
               << " cells around "
               << (one_side ? "the " + to_string(options.sides) + " half of " : "")
               << "each section, spaced " << options.curvature_weight
               << " by the turning of the wall normal and the rest by length; prisms at the "
               << "poles";
  grid.notes.push_back(station_note.str());
  layer_note << "normal layers: " << layers.describe() << " over " << options.outer_distance
             << " m";
  if (options.n_radial == 0)
    layer_note << " (requested growth ratio <= " << options.growth_ratio << ")";
  grid.notes.push_back(layer_note.str());
  std::ostringstream offset_note;
  if (options.pole_spreading == 0) {
    offset_note << "offsets: straight along the exact wall normals (pole_spreading = 0)";
  } else {
    offset_note << "offsets: leaning off the axis by pole_spreading (" << options.pole_spreading
                << ") x d / outer_distance, the first layer along the wall normal; lines turn up "
                << "to " << std::setprecision(3) << max_turn * 180 / pi << " deg from it";
  }
  grid.notes.push_back(offset_note.str());
  body_note << std::setprecision(6) << "hull surface (both sides): wetted area " << wetted_area
            << " m^2, volume " << volume << " m^3 (form " << form.volume()
            << " m^3), centre of buoyancy (" << cb.x() << ", " << cb.y() << ", " << cb.z()
            << ") m (form (" << form.centre_of_buoyancy().x() << ", 0, "
            << form.centre_of_buoyancy().z() << ") m)";
  grid.notes.push_back(body_note.str());
  return grid;
}

}  // namespace oversea
