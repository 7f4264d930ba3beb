#include "grids/AppendageGrid.hpp"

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

void validate(const AppendageGridOptions& o, const std::string& where) {
  std::ostringstream m;
  if (o.n_span < 4) {
    m << "n_span (" << o.n_span << ") must be at least 4";
  } else if (o.n_around < 8 || o.n_around % 2 != 0) {
    m << "n_around (" << o.n_around << ") must be even and at least 8 (the tip folds the "
      << "two sides onto each other)";
  } else if (!(std::isfinite(o.outer_distance) && o.outer_distance > 0)) {
    m << "outer_distance (" << o.outer_distance << " m) must be positive";
  } else if (o.n_radial < 0) {
    m << "n_radial (" << o.n_radial << ") must be 0 (derive from growth_ratio) or positive";
  } else if (!(o.curvature_weight >= 0 && o.curvature_weight < 1)) {
    m << "curvature_weight (" << o.curvature_weight << ") must lie in [0, 1)";
  } else {
    return;
  }
  throw InputError(where + m.str());
}

// Stations from root end to tip: length blended with the turning of the
// section's extent along and across the chord (π each over the caps), their
// slopes by central differences.
std::vector<Real> stations(const AppendageForm& form, Index n_span, Real weight) {
  const Real z0 = form.z_root_end(), height = form.z_tip_end() - z0;
  const Real h = 1e-6 * height;
  return stations_by_turning(z0, height, n_span, weight, 2.0, [&](Real z) {
    const Real lo = std::max(z - h, z0), hi = std::min(z + h, z0 + height);
    return std::pair{0.5 * (form.section_length(hi) - form.section_length(lo)) / (hi - lo),
                     0.5 * (form.section_thickness(hi) - form.section_thickness(lo)) / (hi - lo)};
  });
}

// Ring positions of one section at fixed chordwise fractions ξ_k (cosine
// spaced, so fine at both edges): the k-th point on the −y side and its
// mirror on the +y side, at the same ξ at every station. Positions that stay
// put along the span keep the cells unsheared where the caps change the
// section quickly, and at the ends, where the section is its flat, they stay
// distinct. (Spacing by the turning of the normal, as the hulls do, would
// have to fade out toward the ends and slide the points along the chord.)
std::vector<Real> ring_positions(const AppendageForm& form, Real z, Index n_around,
                                 const std::vector<Real>& lower_half) {
  std::vector<Real> xi(lower_half.size());
  const Real x_le = form.point(z, lower_half.front()).x();
  const Real x_te = form.point(z, lower_half.back()).x();
  for (std::size_t q = 0; q < lower_half.size(); ++q) {
    xi[q] = (form.point(z, lower_half[q]).x() - x_le) / (x_te - x_le);
    if (q > 0)
      xi[q] = std::max(xi[q], xi[q - 1]);
  }
  xi.back() = 1;
  const Index half = n_around / 2;
  std::vector<Real> targets(static_cast<std::size_t>(half + 1));
  for (Index k = 0; k <= half; ++k)
    targets[k] = 0.5 * (1 - std::cos(pi * static_cast<Real>(k) / static_cast<Real>(half)));
  const std::vector<Real> lower = invert_measure(lower_half, xi, targets);
  std::vector<Real> ring(static_cast<std::size_t>(n_around));
  for (Index k = 0; k <= half; ++k)
    ring[k] = lower[k];
  for (Index k = half + 1; k < n_around; ++k)
    ring[k] = form.ring_length() - lower[n_around - k];
  return ring;
}

}  // namespace

GeneratedGrid make_appendage_grid(const AppendageForm& form, const AppendageGridOptions& options,
                                  const std::string& grid_name) {
  const std::string where = "grid '" + grid_name + "': ";
  validate(options, where);
  GeneratedGrid grid;
  const Index n_span = options.n_span, n_around = options.n_around;
  const std::vector<Real> z = stations(form, n_span, options.curvature_weight);

  std::vector<Real> lower_half;
  for (Real r : form.ring_samples()) {
    if (r <= 0.5 * form.ring_length())
      lower_half.push_back(r);
  }
  if (lower_half.back() != 0.5 * form.ring_length())
    lower_half.push_back(0.5 * form.ring_length());
  std::vector<std::vector<Real>> ring(static_cast<std::size_t>(n_span + 1));
  for (Index i = 0; i <= n_span; ++i)
    ring[i] = ring_positions(form, z[i], n_around, lower_half);

  const WallClustering layers =
      wall_normal_layers(options.outer_distance, options.first_cell_height, options.growth_ratio,
                         options.n_radial, where + "normal layers: ");
  const std::vector<Real> d = layers.coordinates();
  auto wall = [&](Index i, Index k) -> std::pair<Vec3, Vec3> {
    return {form.point(z[i], ring[i][k]), form.normal(z[i], ring[i][k])};
  };

  PolarGridLayout whole;
  whole.n_axial = n_span;
  whole.n_around = n_around;
  whole.n_radial = layers.n_layers();
  whole.closed_ring = true;
  whole.first_end = whole.last_end = PolarEnd::fold;
  // One side: the ring's −y half (k = 0 … n/2, leading to trailing edge) or
  // its +y half, ending on the chord plane at both edges and both folds.
  PolarGridLayout layout = whole;
  Index k_first = 0;
  if (options.sides != HullSides::both) {
    layout.closed_ring = false;
    layout.n_around = n_around / 2;
    layout.first_side_patch = layout.last_side_patch = "symmetry";
    k_first = options.sides == HullSides::y_negative ? 0 : n_around / 2;
  }
  grid.topology = build_polar_grid(
      layout,
      [&](Index i, Index j, Index k) {
        const auto [p, n] = wall(i, (k_first + k) % n_around);
        return Vec3(p + d[j] * n);
      },
      grid_name, where);
  grid.body_surface = polar_surface(
      whole, [&](Index i, Index k) { return wall(i, k).first; }, grid_name);

  std::ostringstream stations_note, layer_note, body_note;
  grid.notes.push_back(form.describe());
  stations_note << "stations: " << n_span << " root end to tip, spaced " << options.curvature_weight
                << " by the turning of the wall normal and the rest by length; " << n_around
                << " cells around each section at cosine-spaced chord fractions; the two "
                << "sides fold onto each other at both ends";
  grid.notes.push_back(stations_note.str());
  layer_note << "normal layers: " << layers.describe() << " over " << options.outer_distance
             << " m along the exact wall normals";
  if (options.n_radial == 0)
    layer_note << " (requested growth ratio <= " << options.growth_ratio << ")";
  grid.notes.push_back(layer_note.str());
  body_note << std::setprecision(6) << "appendage surface: area " << grid.body_surface->area()
            << " m^2 (root cap to tip, the part inside the hull included), volume "
            << grid.body_surface->enclosed_volume() << " m^3 (form " << form.volume() << " m^3)";
  grid.notes.push_back(body_note.str());
  return grid;
}

}  // namespace oversea
