#include "grids/BodyOfRevolution.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <vector>

#include "core/Error.hpp"
#include "grids/PolarGrid.hpp"
#include "grids/WallClustering.hpp"

namespace oversea {
namespace {

using Vec2 = Eigen::Vector2d;
constexpr Real pi = std::numbers::pi;

void validate(const BodyOfRevolutionOptions& o, const RadiusProfile& profile,
              const std::string& where) {
  std::ostringstream m;
  if (o.n_axial < 2) {
    m << "n_axial (" << o.n_axial << ") must be at least 2";
  } else if (o.n_around < 3) {
    m << "n_around (" << o.n_around << ") must be at least 3";
  } else if (!(std::isfinite(o.end_spacing) && o.end_spacing >= 0 &&
               o.end_spacing <= profile.arc_length() / o.n_axial * (1 + 1e-12))) {
    m << "end_spacing (" << o.end_spacing << " m) must be 0 (uniform) or positive and at most "
      << "the meridian length over n_axial (" << profile.arc_length() / o.n_axial << " m)";
  } else if (!(std::isfinite(o.outer_distance) && o.outer_distance > 0)) {
    m << "outer_distance (" << o.outer_distance << " m) must be positive";
  } else if (o.n_radial < 0) {
    m << "n_radial (" << o.n_radial << ") must be 0 (derive from growth_ratio) or positive";
  } else if (!(std::isfinite(o.normal_smoothing) && o.normal_smoothing >= 0)) {
    m << "normal_smoothing (" << o.normal_smoothing << ") must be 0 (none) or positive";
  } else {
    return;
  }
  throw InputError(where + m.str());
}

// 2-D cross product (z component), positive when b is counter-clockwise of a.
Real cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Offset directions of the meridian grid lines: the angle α of the wall normal
// (α = π at the nose, 0 at the tail, in (0, π) between since r > 0 there),
// averaged with a Gaussian of width σ along the arc length. α is extended past
// the poles by odd reflection, α(−s) = 2π − α(s) and α(L + s) = −α(L − s) (the
// mirrored meridian), so the average keeps the poles' directions on the axis and
// stays inside (0, π) in between.
class OffsetDirections {
 public:
  explicit OffsetDirections(const RadiusProfile& profile)
      : m_length(profile.arc_length()), m_step(m_length / k_samples), m_alpha(k_samples + 1) {
    for (int q = 0; q <= k_samples; ++q) {
      const Vec2 n = profile.normal(q * m_step);
      m_alpha[q] = std::atan2(n.y(), n.x());
    }
    m_alpha.front() = pi;
    m_alpha.back() = 0;
  }

  // Direction at arc length s for smoothing width sigma [m]; `wall` is the exact
  // wall normal there, used when sigma is below the sampling step.
  Vec2 direction(Real s, Real sigma, const Vec2& wall) const {
    if (sigma < m_step)
      return wall;
    sigma = std::min(sigma, m_length);
    const int n = std::clamp(static_cast<int>(std::ceil(8 * sigma / m_step)), 16, 512);
    const Real h = 8 * sigma / n;
    Real sum = 0, weight = 0;
    for (int q = 0; q < n; ++q) {
      const Real u = -4 * sigma + (q + 0.5) * h;  // midpoint rule over ±4σ
      const Real w = std::exp(-0.5 * (u / sigma) * (u / sigma));
      sum += w * extended_alpha(s + u);
      weight += w;
    }
    const Real alpha = sum / weight;
    return {std::cos(alpha), std::sin(alpha)};
  }

 private:
  static constexpr int k_samples = 4096;

  Real sampled_alpha(Real s) const {  // s in [0, L]
    const Real t = std::clamp(s / m_step, 0.0, static_cast<Real>(k_samples));
    const int q = std::min(static_cast<int>(t), k_samples - 1);
    const Real w = t - q;
    return (1 - w) * m_alpha[q] + w * m_alpha[q + 1];
  }

  // The reflections make α(s + 2L) = α(s) − 2π.
  Real extended_alpha(Real s) const {
    const Real period = 2 * m_length;
    const Real turns = std::floor(s / period);
    const Real u = s - turns * period;  // in [0, 2L)
    const Real base = u <= m_length ? sampled_alpha(u) : -sampled_alpha(period - u);
    return base - 2 * pi * turns;
  }

  Real m_length, m_step;
  std::vector<Real> m_alpha;
};

// First angle of a sector, θ measured from +y toward +z.
Real sector_start(RevolutionSector sector) {
  switch (sector) {
    case RevolutionSector::full:
    case RevolutionSector::z_positive:
      return 0;
    case RevolutionSector::y_positive:
      return -pi / 2;
    case RevolutionSector::y_negative:
      return pi / 2;
    case RevolutionSector::z_negative:
      return pi;
  }
  return 0;
}

}  // namespace

std::string to_string(RevolutionSector sector) {
  switch (sector) {
    case RevolutionSector::full:
      return "full";
    case RevolutionSector::y_positive:
      return "y-positive";
    case RevolutionSector::y_negative:
      return "y-negative";
    case RevolutionSector::z_positive:
      return "z-positive";
    case RevolutionSector::z_negative:
      return "z-negative";
  }
  return "?";
}

GeneratedGrid make_body_of_revolution(const RadiusProfile& profile,
                                      const BodyOfRevolutionOptions& options,
                                      const std::string& grid_name) {
  const std::string where = "grid '" + grid_name + "': ";
  validate(options, profile, where);
  GeneratedGrid grid;

  // Meridian stations by arc length: i = 0 is the nose pole, i = n_axial the tail.
  const Index n_axial = options.n_axial;
  const Real length = profile.arc_length();
  const WallClustering axial =
      options.end_spacing > 0
          ? both_ends_clustering(length, n_axial, options.end_spacing, where + "end_spacing: ")
          : uniform_clustering(length, n_axial, where + "n_axial: ");
  const std::vector<Real> s = axial.coordinates();

  const WallClustering layers =
      wall_normal_layers(options.outer_distance, options.first_cell_height, options.growth_ratio,
                         options.n_radial, where + "normal layers: ");
  const Index n_radial = layers.n_layers();
  const std::vector<Real> d = layers.coordinates();

  // Meridian grid p[i][j] in the (x, r) half plane.
  const OffsetDirections directions(profile);
  std::vector<std::vector<Vec2>> p(n_axial + 1, std::vector<Vec2>(n_radial + 1));
  Real max_turn = 0;  // largest angle between a grid line and the wall normal [rad]
  for (Index i = 0; i <= n_axial; ++i) {
    const Vec2 wall = profile.point(s[i]);
    const Vec2 normal = profile.normal(s[i]);
    p[i][0] = wall;
    for (Index j = 0; j < n_radial; ++j) {
      if (options.normal_smoothing == 0 || i == 0 || i == n_axial) {
        // Straight along the normal; at the poles exactly along the axis.
        p[i][j + 1] = wall + d[j + 1] * normal;
        continue;
      }
      // March along the direction field, taken at mid-layer (second order).
      const Real sigma = options.normal_smoothing * 0.5 * (d[j] + d[j + 1]);
      const Vec2 m = directions.direction(s[i], sigma, normal);
      p[i][j + 1] = p[i][j] + (d[j + 1] - d[j]) * m;
      max_turn = std::max(max_turn, std::acos(std::clamp(m.dot(normal), -1.0, 1.0)));
    }
  }

  // Every meridian cell must be strictly convex (counter-clockwise in (x, r)),
  // and every point off the poles strictly off the axis, or the revolved cells
  // fold.
  for (Index i = 0; i < n_axial; ++i) {
    for (Index j = 0; j < n_radial; ++j) {
      const std::array<Vec2, 4> c = {p[i][j], p[i + 1][j], p[i + 1][j + 1], p[i][j + 1]};
      bool convex = true;
      for (int k = 0; k < 4; ++k) {
        convex = convex && cross(c[(k + 1) % 4] - c[k], c[(k + 3) % 4] - c[k]) > 0;
      }
      const bool off_axis =
          (i == 0 || p[i][j + 1].y() > 0) && (i + 1 == n_axial || p[i + 1][j + 1].y() > 0);
      if (!convex || !off_axis) {
        const Vec2 centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
        std::ostringstream m;
        m << where << "offset layers cross near x = " << centre.x() << " m, r = " << centre.y()
          << " m (meridian cell " << i << " of " << n_axial << ", layer " << j << " of " << n_radial
          << "), which would give cells of negative volume; increase "
          << "normal_smoothing (" << options.normal_smoothing << ") or reduce outer_distance ("
          << options.outer_distance << " m)";
        throw InputError(m.str());
      }
    }
  }

  {
    grid.notes.push_back("profile: " + profile.describe());
    std::ostringstream axial_note;
    axial_note << "meridian: " << n_axial << " cells by arc length, "
               << (options.end_spacing > 0 ? "clustered to nose and tail, " : "uniform, ")
               << axial.describe();
    grid.notes.push_back(axial_note.str());
    std::ostringstream layer_note;
    layer_note << "normal layers: " << layers.describe() << " over " << options.outer_distance
               << " m";
    if (options.n_radial == 0) {
      layer_note << " (requested growth ratio <= " << options.growth_ratio << ")";
    }
    grid.notes.push_back(layer_note.str());
    if (options.n_radial > 0 && layers.growth_ratio > options.growth_ratio) {
      std::ostringstream warn;
      warn << "normal growth ratio " << std::setprecision(5) << layers.growth_ratio
           << " exceeds growth_ratio (" << options.growth_ratio << "): n_radial ("
           << options.n_radial << ") is too small for first_cell_height ("
           << options.first_cell_height << " m)";
      grid.notes.push_back(warn.str());
    }
    std::ostringstream smoothing;
    if (options.normal_smoothing == 0) {
      smoothing << "offsets: straight along the wall normals (normal_smoothing = 0)";
    } else {
      smoothing << "offsets: directions smoothed over " << options.normal_smoothing
                << " x wall distance; grid lines turn up to " << std::setprecision(3)
                << max_turn * 180 / pi << " deg from the wall normal";
    }
    grid.notes.push_back(smoothing.str());
    std::ostringstream around;
    around << "around: " << options.n_around << " cells"
           << (options.sector == RevolutionSector::full
                   ? ""
                   : " over the half " + to_string(options.sector) + ", sides on patch symmetry")
           << "; prisms at nose and tail";
    grid.notes.push_back(around.str());
  }

  // Revolve the meridian grid over the sector.
  const Index n_around = options.n_around;
  const bool full = options.sector == RevolutionSector::full;
  const Real theta_first = sector_start(options.sector);
  const Real theta_span = full ? 2 * pi : pi;
  std::vector<Real> cos_t(n_around + 1), sin_t(n_around + 1);
  for (Index k = 0; k <= n_around; ++k) {
    const Real theta = theta_first + theta_span * k / n_around;
    cos_t[k] = std::cos(theta);
    sin_t[k] = std::sin(theta);
  }
  PolarGridLayout layout;
  layout.n_axial = n_axial;
  layout.n_around = n_around;
  layout.n_radial = n_radial;
  layout.closed_ring = full;
  layout.first_side_patch = layout.last_side_patch = "symmetry";
  grid.topology = build_polar_grid(
      layout,
      [&](Index i, Index j, Index k) {
        const Vec2& q = p[i][j];
        if (i == 0 || i == n_axial)
          return Vec3(q.x(), 0, 0);
        return Vec3(q.x(), q.y() * cos_t[k], q.y() * sin_t[k]);
      },
      grid_name, where);
  // The whole body, also for a sector (hole cutting needs it closed): the
  // sector's wall points are every other ring point of it.
  PolarGridLayout whole = layout;
  whole.n_around = full ? n_around : 2 * n_around;
  whole.closed_ring = true;
  const Index n_whole = whole.n_around;
  grid.body_surface = polar_surface(
      whole,
      [&](Index i, Index k) {
        const Vec2& q = p[i][0];
        if (i == 0 || i == n_axial)
          return Vec3(q.x(), 0, 0);
        const Real theta = theta_first + 2 * pi * k / n_whole;
        return Vec3(q.x(), q.y() * std::cos(theta), q.y() * std::sin(theta));
      },
      grid_name);
  return grid;
}

}  // namespace oversea
