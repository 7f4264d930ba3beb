#include "grids/CircleOGrid.hpp"

#include <array>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <vector>

#include "core/Error.hpp"
#include "grids/WallClustering.hpp"
#include "mesh/MeshBuilder.hpp"

namespace oversea {
namespace {

void validate(const CircleOGridOptions& o, const std::string& where) {
  auto fail = [&](const std::string& what) { throw InputError(where + what); };
  std::ostringstream m;
  if (!(std::isfinite(o.radius) && o.radius > 0)) {
    m << "radius (" << o.radius << ") must be positive";
    fail(m.str());
  }
  if (!(std::isfinite(o.outer_radius) && o.outer_radius > o.radius)) {
    m << "outer_radius (" << o.outer_radius << ") must exceed radius (" << o.radius << ")";
    fail(m.str());
  }
  if (o.n_around < 3) {
    m << "n_around (" << o.n_around << ") must be at least 3";
    fail(m.str());
  }
  if (o.n_radial < 0) {
    m << "n_radial (" << o.n_radial << ") must be 0 (derive from growth_ratio) or positive";
    fail(m.str());
  }
  if (!(std::isfinite(o.thickness) && o.thickness > 0)) {
    m << "thickness (" << o.thickness << ") must be positive";
    fail(m.str());
  }
  if (o.n_z < 1) {
    m << "n_z (" << o.n_z << ") must be at least 1";
    fail(m.str());
  }
}

}  // namespace

GeneratedGrid make_circle_o_grid(const CircleOGridOptions& options, const std::string& grid_name) {
  const std::string where = "grid '" + grid_name + "': ";
  validate(options, where);
  GeneratedGrid grid;

  const Real gap = options.outer_radius - options.radius;
  const std::string context = where + "radial layers: ";
  const WallClustering layers =
      options.n_radial > 0
          ? clustering_by_count(gap, options.first_cell_height, options.n_radial, context)
          : clustering_by_max_ratio(gap, options.first_cell_height, options.growth_ratio, context);
  std::vector<Real> radii = layers.coordinates();
  for (Real& r : radii)
    r += options.radius;
  radii.back() = options.outer_radius;

  const Index n_around = options.n_around;
  const Index n_radial = layers.n_layers();
  const Index n_z = options.n_z;
  const bool two_d = n_z == 1;
  const Real dtheta = 2 * std::numbers::pi / static_cast<Real>(n_around);
  const Real z0 = -0.5 * options.thickness;
  auto z_of = [&](Index k) {
    return k == n_z ? 0.5 * options.thickness : z0 + options.thickness * k / n_z;
  };
  // Node (i, j, k): i around (periodic), j radial from the wall, k along z.
  auto node = [&](Index i, Index j, Index k) {
    return i % n_around + n_around * (j + (n_radial + 1) * k);
  };

  {
    std::ostringstream note;
    note << "radial: " << layers.describe();
    if (options.n_radial == 0)
      note << " (requested growth ratio <= " << options.growth_ratio << ")";
    grid.notes.push_back(note.str());
    if (options.n_radial > 0 && layers.growth_ratio > options.growth_ratio) {
      std::ostringstream warn;
      warn << "radial growth ratio " << std::setprecision(5) << layers.growth_ratio
           << " exceeds growth_ratio (" << options.growth_ratio << "): n_radial ("
           << options.n_radial << ") is too small for first_cell_height ("
           << options.first_cell_height << " m)";
      grid.notes.push_back(warn.str());
    }
    std::ostringstream around;
    around << "around: " << n_around << " cells, spacing " << std::setprecision(4)
           << options.radius * dtheta << " m at the wall, " << options.outer_radius * dtheta
           << " m at the outer boundary";
    grid.notes.push_back(around.str());
    std::ostringstream z;
    z << "z: " << n_z << (two_d ? " layer (2-D)" : " layers") << " over [" << z0 << ", " << -z0
      << "] m";
    grid.notes.push_back(z.str());
  }

  std::vector<Real> cos_t(n_around), sin_t(n_around);
  for (Index i = 0; i < n_around; ++i) {
    cos_t[i] = std::cos(dtheta * i);
    sin_t[i] = std::sin(dtheta * i);
  }

  MeshBuilder builder;
  for (Index k = 0; k <= n_z; ++k) {
    for (Index j = 0; j <= n_radial; ++j) {
      for (Index i = 0; i < n_around; ++i) {
        builder.add_point(Vec3(radii[j] * cos_t[i], radii[j] * sin_t[i], z_of(k)));
      }
    }
  }
  // Base quad (radial, then around) has normal e_r × e_θ = +e_z, toward the top
  // quad at k + 1, as VTK_HEXAHEDRON requires.
  for (Index k = 0; k < n_z; ++k) {
    for (Index j = 0; j < n_radial; ++j) {
      for (Index i = 0; i < n_around; ++i) {
        const std::array<Index, 8> v = {node(i, j, k),
                                        node(i, j + 1, k),
                                        node(i + 1, j + 1, k),
                                        node(i + 1, j, k),
                                        node(i, j, k + 1),
                                        node(i, j + 1, k + 1),
                                        node(i + 1, j + 1, k + 1),
                                        node(i + 1, j, k + 1)};
        builder.add_cell(CellShape::hexahedron, v);
      }
    }
  }

  const std::string z_lo = two_d ? "back" : "z_min";
  const std::string z_hi = two_d ? "front" : "z_max";
  for (const std::string& p : {std::string("wall"), std::string("outer"), z_lo, z_hi}) {
    builder.declare_patch(p);
  }
  for (Index k = 0; k < n_z; ++k) {
    for (Index i = 0; i < n_around; ++i) {
      for (Index side = 0; side < 2; ++side) {
        const Index j = side == 0 ? 0 : n_radial;
        const std::array<Index, 4> f = {node(i, j, k), node(i + 1, j, k), node(i + 1, j, k + 1),
                                        node(i, j, k + 1)};
        builder.add_boundary_face(f, side == 0 ? "wall" : "outer");
      }
    }
  }
  for (Index j = 0; j < n_radial; ++j) {
    for (Index i = 0; i < n_around; ++i) {
      for (Index side = 0; side < 2; ++side) {
        const Index k = side == 0 ? 0 : n_z;
        const std::array<Index, 4> f = {node(i, j, k), node(i, j + 1, k), node(i + 1, j + 1, k),
                                        node(i + 1, j, k)};
        builder.add_boundary_face(f, side == 0 ? z_lo : z_hi);
      }
    }
  }
  grid.topology = builder.build(grid_name);

  // Body surface: the wall points of every z level, plus one centre per end cap.
  SurfaceMesh body;
  body.name = grid_name;
  for (Index k = 0; k <= n_z; ++k) {
    for (Index i = 0; i < n_around; ++i) {
      body.points.emplace_back(options.radius * cos_t[i], options.radius * sin_t[i], z_of(k));
    }
  }
  const Index bottom = static_cast<Index>(body.points.size());
  body.points.emplace_back(0.0, 0.0, z_of(0));
  const Index top = bottom + 1;
  body.points.emplace_back(0.0, 0.0, z_of(n_z));
  auto ring = [&](Index i, Index k) { return i % n_around + n_around * k; };
  for (Index k = 0; k < n_z; ++k) {
    for (Index i = 0; i < n_around; ++i) {
      // (around, then up) has normal e_θ × e_z = +e_r: out of the cylinder.
      const Index a = ring(i, k), b = ring(i + 1, k), c = ring(i + 1, k + 1), d = ring(i, k + 1);
      body.triangles.push_back({a, b, c});
      body.triangles.push_back({a, c, d});
    }
  }
  for (Index i = 0; i < n_around; ++i) {
    body.triangles.push_back({bottom, ring(i + 1, 0), ring(i, 0)});   // normal −e_z
    body.triangles.push_back({top, ring(i, n_z), ring(i + 1, n_z)});  // normal +e_z
  }
  grid.body_surface = std::move(body);
  return grid;
}

}  // namespace oversea
