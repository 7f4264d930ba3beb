#include "BenchConfiguration.hpp"

#include <algorithm>
#include <numbers>
#include <string>

#include "grids/BodyOfRevolution.hpp"
#include "grids/CartesianBox.hpp"
#include "grids/RadiusProfile.hpp"
#include "grids/SphereOGrid.hpp"

namespace oversea::bench {
namespace {

constexpr Real deg = std::numbers::pi / 180;

// Dimensions [m]. The hull is a 4 m spheroid of L/D 6.7. The sail is a
// vertical spheroid 0.3 m tall and 0.16 m thick above the hull's forebody
// (whose surface lies at z = −0.2750 there): 0.05 m clear of it by default,
// or rooted 0.1 m inside it; its grid reaches into the hull either way. The
// sphere sits 0.77 m from the hull's tail point, within the hull grid.
//
// Today's assembly needs every body grid to reach a few donor cells beyond
// the fringe that its body cuts in the grid around it (else receptors on both
// sides wait for each other and become orphans): so the sail grid reaches
// 0.2 m out (at 0.1 m the hull grid's fringe about the sail's hole reached the
// sail grid's outer boundary), and the hull grid 0.8 m, 0.25 m beyond the
// sail grid's top.
constexpr Real hull_half_length = 2.0, hull_radius = 0.3, hull_grid_depth = 0.8;
constexpr Real sail_half_height = 0.15, sail_radius = 0.08, sail_grid_depth = 0.2;
constexpr Real sail_x = -0.8, hull_top_at_sail = -0.2750;
constexpr Real sail_gap = 0.05, sail_root_depth = 0.1;
constexpr Real sphere_radius = 0.3, sphere_outer_radius = 0.8;
const Vec3 sphere_centre(2.3, 0.0, 0.75);
constexpr Real box_x_min = -5, box_x_max = 7, box_half_width = 3;

// Wall-normal size of the first cell of every body grid [m]; the layer count
// is fixed by the resolution, so the growth ratio follows from it. The body
// surfaces are flat facets through the wall points, which depart from the
// cells' wall faces by about spacing² / radius; below the resolution factor
// 1 the first cell grows with that, so its centre stays outside the facets
// (else a body cuts its own grid's wall cells and leaves orphans there).
Real first_cell_height(Real factor) {
  const Real f = std::min(factor, Real(1));
  return 1e-3 / (f * f);
}

void finish(BenchGrid& g, GeneratedGrid generated) {
  g.topology = std::move(generated.topology);
  g.geometry = compute_geometry(g.topology);
  g.body_surface = std::move(generated.body_surface);
}

std::unique_ptr<BenchGrid> background(const BenchResolution& r) {
  CartesianBoxOptions o;
  o.x_min = box_x_min;
  o.x_max = box_x_max;
  o.y_min = o.z_min = -box_half_width;
  o.y_max = o.z_max = box_half_width;
  o.nx = r.background_nx;
  o.ny = r.background_ny;
  o.nz = r.background_nz;
  // Stretched across y and z (finer toward the box faces, coarser through the
  // middle), so donor cells differ in size and shape and the search does not
  // run on a lattice only.
  o.y_spacing = {AxisSpacing::both_ends, 1.0, 0.7 * 2 * box_half_width / r.background_ny};
  o.z_spacing = {AxisSpacing::both_ends, 1.0, 0.7 * 2 * box_half_width / r.background_nz};
  auto g = std::make_unique<BenchGrid>();
  g->name = "background";
  finish(*g, make_cartesian_box(o, g->name));
  return g;
}

std::unique_ptr<BenchGrid> body_grid(const std::string& name, Real half_length, Real radius,
                                     Real depth, Index n_axial, Index n_around, Index n_radial,
                                     Real factor) {
  const RadiusProfile profile = RadiusProfile::spheroid(half_length, radius);
  BodyOfRevolutionOptions o;
  o.n_axial = n_axial;
  o.n_around = n_around;
  o.n_radial = n_radial;
  o.outer_distance = depth;
  o.first_cell_height = first_cell_height(factor);
  // Finer stations toward nose and tail, where the meridian turns fastest.
  o.end_spacing = 0.4 * profile.arc_length() / n_axial;
  auto g = std::make_unique<BenchGrid>();
  g->name = name;
  finish(*g, make_body_of_revolution(profile, o, name));
  g->overset_patches = {"outer"};
  g->wall_patches = {"wall"};
  return g;
}

std::unique_ptr<BenchGrid> sphere(const BenchResolution& r) {
  SphereOGridOptions o;
  o.radius = sphere_radius;
  o.outer_radius = sphere_outer_radius;
  o.n_per_edge = r.sphere_n_per_edge;
  o.n_radial = r.sphere_n_radial;
  o.first_cell_height = first_cell_height(r.factor);
  auto g = std::make_unique<BenchGrid>();
  g->name = "sphere";
  finish(*g, make_sphere_o_grid(o, g->name));
  g->overset_patches = {"outer"};
  g->wall_patches = {"wall"};
  g->placement.translation = sphere_centre;
  g->moved_by = RigidBody::sphere;
  return g;
}

}  // namespace

Index BenchConfiguration::n_cells() const {
  Index n = 0;
  for (const auto& g : grids)
    n += g->topology.n_cells();
  return n;
}

BenchConfiguration make_bench_configuration(const BenchResolution& r, SailRoot root) {
  BenchConfiguration c;
  c.resolution = r;
  c.grids.push_back(background(r));
  auto hull = body_grid("hull", hull_half_length, hull_radius, hull_grid_depth, r.hull_n_axial,
                        r.hull_n_around, r.hull_n_radial, r.factor);
  hull->moved_by = RigidBody::hull;
  c.grids.push_back(std::move(hull));
  // The sail's axis of revolution turns from x to z (pitch 90°); it is fixed
  // to the hull, so it moves with it. z is down, so it stands at z < 0.
  auto sail = body_grid("sail", sail_half_height, sail_radius, sail_grid_depth, r.sail_n_axial,
                        r.sail_n_around, r.sail_n_radial, r.factor);
  const Real sail_bottom =
      root == SailRoot::junction ? hull_top_at_sail + sail_root_depth : hull_top_at_sail - sail_gap;
  sail->placement =
      RigidTransform::from_euler(0, 90 * deg, 0, Vec3(sail_x, 0, sail_bottom - sail_half_height));
  sail->moved_by = RigidBody::hull;
  c.grids.push_back(std::move(sail));
  c.grids.push_back(sphere(r));
  c.background_spacing = (box_x_max - box_x_min) / r.background_nx;
  c.hull_centre = Vec3::Zero();
  c.sphere_centre = sphere_centre;
  return c;
}

}  // namespace oversea::bench
