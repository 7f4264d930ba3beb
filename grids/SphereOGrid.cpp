#include "grids/SphereOGrid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "core/Error.hpp"
#include "grids/WallClustering.hpp"
#include "mesh/MeshBuilder.hpp"

namespace oversea {
namespace {

void validate(const SphereOGridOptions& o, const std::string& where) {
  std::ostringstream m;
  if (!(std::isfinite(o.radius) && o.radius > 0)) {
    m << "radius (" << o.radius << ") must be positive";
  } else if (!(std::isfinite(o.outer_radius) && o.outer_radius > o.radius)) {
    m << "outer_radius (" << o.outer_radius << ") must exceed radius (" << o.radius << ")";
  } else if (o.n_per_edge < 1 || o.n_per_edge > 2048) {
    m << "n_per_edge (" << o.n_per_edge << ") must be between 1 and 2048";
  } else if (o.n_radial < 0) {
    m << "n_radial (" << o.n_radial << ") must be 0 (derive from growth_ratio) or positive";
  } else {
    return;
  }
  throw InputError(where + m.str());
}

// The cubed-sphere surface on the unit sphere: the lattice points of the cube
// [0, n]³ that lie on its surface, each mapped once (so edges and corners of
// the six faces are shared), and 6·n² quads counter-clockwise seen from outside.
struct CubedSphere {
  std::vector<Vec3> directions;             // unit vectors
  std::vector<std::array<Index, 4>> quads;  // outward
};

CubedSphere cubed_sphere(Index n) {
  // Equiangular gnomonic coordinate of lattice value a: tan of an angle spaced
  // evenly over [−π/4, π/4]. Computed on one half and mirrored, so the grid is
  // exactly symmetric and the cube faces sit at exactly ±1.
  std::vector<Real> u(n + 1);
  for (Index a = 0; 2 * a <= n; ++a) {
    const Real angle = 0.25 * std::numbers::pi * (2.0 * a / n - 1.0);
    const Real value = a == 0 ? -1.0 : (2 * a == n ? 0.0 : std::tan(angle));
    u[n - a] = -value;
    u[a] = value;
  }
  // Index of every surface lattice point, −1 inside or not yet seen. The
  // per-component tan map agrees on shared edges (tan(±π/4) = ±1), so a point
  // has one position whichever face it is reached from.
  const Index m = n + 1;
  std::vector<Index> id(static_cast<std::size_t>(m) * m * m, -1);
  CubedSphere s;
  auto lattice = [&](const std::array<Index, 3>& c) -> Index {
    Index& slot = id[(static_cast<std::size_t>(c[2]) * m + c[1]) * m + c[0]];
    if (slot < 0) {
      slot = static_cast<Index>(s.directions.size());
      s.directions.push_back(Vec3(u[c[0]], u[c[1]], u[c[2]]).normalized());
    }
    return slot;
  };
  for (int d = 0; d < 3; ++d) {
    // (e1, e2) cyclic after d, so e1 × e2 = +e_d.
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    for (Index side : {Index{0}, n}) {
      auto at = [&](Index p, Index q) {
        std::array<Index, 3> c{};
        c[d] = side;
        c[e1] = p;
        c[e2] = q;
        return lattice(c);
      };
      for (Index q = 0; q < n; ++q) {
        for (Index p = 0; p < n; ++p) {
          if (side == n) {
            s.quads.push_back({at(p, q), at(p + 1, q), at(p + 1, q + 1), at(p, q + 1)});
          } else {  // outward is −e_d on the low face: reverse
            s.quads.push_back({at(p, q), at(p, q + 1), at(p + 1, q + 1), at(p + 1, q)});
          }
        }
      }
    }
  }
  return s;
}

}  // namespace

GeneratedGrid make_sphere_o_grid(const SphereOGridOptions& options, const std::string& grid_name) {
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
  const Index n_radial = layers.n_layers();

  const CubedSphere shell = cubed_sphere(options.n_per_edge);
  const Index n_shell = static_cast<Index>(shell.directions.size());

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
    Real shortest = std::numeric_limits<Real>::infinity(), longest = 0;
    for (const auto& q : shell.quads) {
      for (int e = 0; e < 4; ++e) {
        const Real len = (shell.directions[q[(e + 1) % 4]] - shell.directions[q[e]]).norm();
        shortest = std::min(shortest, len);
        longest = std::max(longest, len);
      }
    }
    std::ostringstream surface;
    surface << "surface: cubed sphere, 6 faces of " << options.n_per_edge << "x"
            << options.n_per_edge << " cells (equiangular), wall edge lengths "
            << std::setprecision(4) << options.radius * shortest << " to "
            << options.radius * longest << " m";
    grid.notes.push_back(surface.str());
  }

  MeshBuilder builder;
  for (Index j = 0; j <= n_radial; ++j) {
    for (const Vec3& d : shell.directions)
      builder.add_point(radii[j] * d);
  }
  // The outward shell quad at layer j is the VTK hexahedron's base (its normal
  // points to the top quad at j + 1).
  for (Index j = 0; j < n_radial; ++j) {
    const Index lo = j * n_shell, hi = (j + 1) * n_shell;
    for (const auto& q : shell.quads) {
      const std::array<Index, 8> v = {lo + q[0], lo + q[1], lo + q[2], lo + q[3],
                                      hi + q[0], hi + q[1], hi + q[2], hi + q[3]};
      builder.add_cell(CellShape::hexahedron, v);
    }
  }
  builder.declare_patch("wall");
  builder.declare_patch("outer");
  for (const auto& q : shell.quads) {
    builder.add_boundary_face(q, "wall");
    const Index hi = n_radial * n_shell;
    const std::array<Index, 4> outer = {hi + q[0], hi + q[1], hi + q[2], hi + q[3]};
    builder.add_boundary_face(outer, "outer");
  }
  grid.topology = builder.build(grid_name);

  SurfaceMesh body;
  body.name = grid_name;
  body.points.reserve(n_shell);
  for (const Vec3& d : shell.directions)
    body.points.push_back(options.radius * d);
  for (const auto& q : shell.quads) {
    body.triangles.push_back({q[0], q[1], q[2]});
    body.triangles.push_back({q[0], q[2], q[3]});
  }
  grid.body_surface = std::move(body);
  return grid;
}

}  // namespace oversea
