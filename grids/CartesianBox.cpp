#include "grids/CartesianBox.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "core/Error.hpp"
#include "grids/WallClustering.hpp"
#include "mesh/MeshBuilder.hpp"

namespace oversea {
namespace {

// Length of n cells h·r, h·r², …, h·rⁿ [m], summed directly: exact enough for
// r near 1, where the closed form cancels.
Real side_length(Real h, Real r, Index n) {
  Real sum = 0, c = h;
  for (Index k = 0; k < n; ++k) {
    c *= r;
    sum += c;
  }
  return sum;
}

// The ratio r > 0 at which n ≥ 1 cells h·r, …, h·rⁿ fill `length` > 0, by
// bisection (the length is increasing in r). Below 1 when n·h > length.
Real side_ratio(Real length, Real h, Index n) {
  // At r = (length/h)^(1/n) the last cell alone fills the length.
  Real lo = 0, hi = std::max<Real>(1, std::pow(length / h, 1 / static_cast<Real>(n))) * (1 + 1e-12);
  for (int it = 0; it < 200 && hi - lo > 4 * std::numeric_limits<Real>::epsilon() * hi; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (side_length(h, mid, n) < length ? lo : hi) = mid;
  }
  const Real r = 0.5 * (lo + hi);
  // A side that is exactly n core cells wide is uniform, not 1 ± round-off.
  return std::abs(r - 1) < 1e-10 ? 1.0 : r;
}

// Node coordinates of `core` spacing (see CartesianBox.hpp), exactly lo, from,
// to and hi at the ends of the sides and of the core.
std::vector<Real> core_axis_nodes(const std::string& context, const std::string& axis, Real lo,
                                  Real hi, Index n, const AxisStretching& spacing,
                                  std::string& note) {
  const Real from = spacing.from, to = spacing.to;
  if (!(std::isfinite(from) && std::isfinite(to) && lo <= from && from < to && to <= hi)) {
    std::ostringstream m;
    m << context << "from (" << from << ") and to (" << to << ") must satisfy " << axis << "_min ("
      << lo << ") <= from < to <= " << axis << "_max (" << hi << "): the core lies inside the box";
    throw InputError(m.str());
  }
  const Index nc = spacing.core_cells;
  if (nc < 1 || nc >= n) {
    std::ostringstream m;
    m << context << "core_cells (" << nc << ") must be at least 1 and fewer than the " << axis
      << " cell count (" << n << "); the remaining cells stretch outside the core";
    throw InputError(m.str());
  }
  const Real h = (to - from) / static_cast<Real>(nc);
  const Real left = from - lo, right = hi - to;  // widths of the two sides [m]
  const Index outer = n - nc;
  const int n_sides = (left > 0 ? 1 : 0) + (right > 0 ? 1 : 0);
  if (n_sides == 0) {
    std::ostringstream m;
    m << context << "from (" << from << ") and to (" << to << ") span the whole box, leaving no "
      << "side for the " << outer << " cells outside core_cells; use kind: uniform";
    throw InputError(m.str());
  }
  if (outer < n_sides) {
    std::ostringstream m;
    m << context << "core_cells (" << nc << ") leaves " << outer << " cell(s) of the " << n
      << " for the " << n_sides << " sides outside [from, to]; each needs at least one";
    throw InputError(m.str());
  }

  // Split the outer cells: n_left on the min side. The left ratio falls and the
  // right one rises as n_left grows, so the first n_left whose left ratio no
  // longer exceeds the right one is found by bisection, and it or its
  // predecessor makes the two ratios the most nearly equal (in log r).
  auto ratio = [&](Real width, Index cells) {
    return cells > 0 ? side_ratio(width, h, cells) : 1.0;
  };
  Index n_left = left > 0 ? outer : 0;
  if (n_sides == 2) {
    Index a = 1, b = outer - 1;  // both sides keep at least one cell
    while (a < b) {
      const Index mid = a + (b - a) / 2;
      if (ratio(left, mid) <= ratio(right, outer - mid))
        b = mid;
      else
        a = mid + 1;
    }
    n_left = a;
    auto mismatch = [&](Index k) {
      return std::abs(std::log(ratio(left, k) / ratio(right, outer - k)));
    };
    if (n_left > 1 && mismatch(n_left - 1) < mismatch(n_left))
      --n_left;
  }
  const Index n_right = outer - n_left;
  const Real r_left = ratio(left, n_left), r_right = ratio(right, n_right);
  const std::array<std::tuple<Real, Index, Real, std::string>, 2> sides = {
      std::tuple{r_left, n_left, left, axis + "_min"},
      std::tuple{r_right, n_right, right, axis + "_max"}};
  for (const auto& [r, cells, width, face] : sides) {
    if (r < 1 || r > k_max_core_growth_ratio) {
      std::ostringstream m;
      m << context << "core_cells (" << nc << ") of " << h << " m and cells (" << n << ") leave "
        << cells << " cell(s) for the " << width << " m toward " << face
        << ", which need a growth ratio of " << r << ", outside [1, " << k_max_core_growth_ratio
        << "]: "
        << (r < 1 ? "the side would be finer than the core; use fewer cells or more core_cells"
                  : "too abrupt; use more cells or fewer core_cells");
      throw InputError(m.str());
    }
  }

  // Nodes from lo to hi; the round-off of each side's sum goes into its
  // outermost cell, so from, to and the box faces are hit exactly.
  std::vector<Real> nodes(n + 1);
  nodes[n_left] = from;
  Real c = h, x = from;
  for (Index k = n_left - 1; k >= 0; --k) {
    c *= r_left;
    x -= c;
    nodes[k] = x;
  }
  nodes[0] = lo;
  for (Index i = 1; i < nc; ++i)
    nodes[n_left + i] = from + (to - from) * static_cast<Real>(i) / static_cast<Real>(nc);
  nodes[n_left + nc] = to;
  c = h;
  x = to;
  for (Index k = 1; k <= n_right; ++k) {
    c *= r_right;
    x += c;
    nodes[n_left + nc + k] = x;
  }
  nodes[n] = hi;

  std::ostringstream out;
  out << std::setprecision(5) << "core of " << nc << " cells of " << h << " m over [" << from
      << ", " << to << "] m; " << n_left << " cells to " << axis << "_min growing by " << r_left
      << " (outermost " << (n_left > 0 ? nodes[1] - nodes[0] : 0.0) << " m), " << n_right << " to "
      << axis << "_max growing by " << r_right << " (outermost "
      << (n_right > 0 ? nodes[n] - nodes[n - 1] : 0.0) << " m)";
  note = out.str();
  return nodes;
}

// Node coordinates of one direction, exactly `lo` and `hi` at the ends.
std::vector<Real> axis_nodes(const std::string& where, const std::string& axis, Real lo, Real hi,
                             Index n, const AxisStretching& spacing,
                             std::vector<std::string>& notes) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo)) {
    std::ostringstream m;
    m << where << axis << "_max (" << hi << ") must exceed " << axis << "_min (" << lo << ")";
    throw InputError(m.str());
  }
  if (n < 1) {
    std::ostringstream m;
    m << where << "n" << axis << " (" << n << ") must be at least 1";
    throw InputError(m.str());
  }
  const std::string context = where + axis + "_spacing: ";
  if (spacing.kind == AxisSpacing::core) {
    std::string core_note;
    std::vector<Real> nodes = core_axis_nodes(context, axis, lo, hi, n, spacing, core_note);
    std::ostringstream note;
    note << axis << ": [" << lo << ", " << hi << "] m, " << n << " cells, " << core_note;
    notes.push_back(note.str());
    return nodes;
  }
  const Real length = hi - lo;
  WallClustering layers;
  std::string kind;
  switch (spacing.kind) {
    case AxisSpacing::uniform:
      layers = uniform_clustering(length, n, context);
      kind = "uniform";
      break;
    case AxisSpacing::geometric:
      layers = clustering_by_ratio(length, n, spacing.growth_ratio, context);
      kind = "geometric";
      break;
    case AxisSpacing::both_ends:
      layers = both_ends_clustering(length, n, spacing.first_cell_height, context);
      kind = "clustered to both ends";
      break;
    case AxisSpacing::core:  // handled above
      break;
  }
  if (layers.thicknesses.empty())
    throw std::logic_error(context + "unknown AxisSpacing");
  std::ostringstream note;
  note << axis << ": [" << lo << ", " << hi << "] m, " << kind << ": " << layers.describe();
  notes.push_back(note.str());
  std::vector<Real> nodes = layers.coordinates();
  for (Real& x : nodes)
    x += lo;
  nodes.back() = hi;
  return nodes;
}

}  // namespace

GeneratedGrid make_cartesian_box(const CartesianBoxOptions& options, const std::string& grid_name) {
  const std::string where = "grid '" + grid_name + "': ";
  GeneratedGrid grid;
  const auto xs = axis_nodes(where, "x", options.x_min, options.x_max, options.nx,
                             options.x_spacing, grid.notes);
  const auto ys = axis_nodes(where, "y", options.y_min, options.y_max, options.ny,
                             options.y_spacing, grid.notes);
  std::vector<Real> zs;
  if (options.two_d) {
    if (!(std::isfinite(options.z_min) && std::isfinite(options.z_max) &&
          options.z_max > options.z_min)) {
      std::ostringstream m;
      m << where << "z_max (" << options.z_max << ") must exceed z_min (" << options.z_min << ")";
      throw InputError(m.str());
    }
    zs = {options.z_min, options.z_max};
    std::ostringstream note;
    note << "two_d: one cell in z over [" << options.z_min << ", " << options.z_max << "] m";
    if (options.nz != 1)
      note << " (nz = " << options.nz << " ignored)";
    grid.notes.push_back(note.str());
  } else {
    zs = axis_nodes(where, "z", options.z_min, options.z_max, options.nz, options.z_spacing,
                    grid.notes);
  }

  const Index nx = static_cast<Index>(xs.size()) - 1;
  const Index ny = static_cast<Index>(ys.size()) - 1;
  const Index nz = static_cast<Index>(zs.size()) - 1;
  auto node = [&](Index i, Index j, Index k) { return i + (nx + 1) * (j + (ny + 1) * k); };

  const Real a = options.distortion;
  if (!(std::abs(a) < 1.0 / (2 * std::numbers::pi))) {
    std::ostringstream m;
    m << where << "distortion " << a << " must be below 1/(2 pi) = 0.159 in magnitude "
      << "(larger folds cells)";
    throw InputError(m.str());
  }
  const Real lx = options.x_max - options.x_min, ly = options.y_max - options.y_min,
             lz = options.z_max - options.z_min;
  auto place = [&](Real x, Real y, Real z) {
    if (a == 0.0)
      return Vec3(x, y, z);
    const Real pi = std::numbers::pi;
    const Real sx = (x - options.x_min) / lx, sy = (y - options.y_min) / ly,
               sz = (z - options.z_min) / lz;
    const Real dx = a * lx * std::sin(pi * sx) * std::sin(2 * pi * sy);
    const Real dy = a * ly * std::sin(pi * sy) * std::sin(2 * pi * sx);
    const Real dz = options.two_d ? 0.0 : a * lz * std::sin(pi * sz) * std::sin(2 * pi * sx);
    return Vec3(x + dx, y + dy, z + dz);
  };
  if (a != 0.0) {
    std::ostringstream note;
    note << "distortion " << a << ": interior points displaced by up to " << std::abs(a)
         << " of the box size (sinusoidal)";
    grid.notes.push_back(note.str());
  }

  MeshBuilder builder;
  for (Index k = 0; k <= nz; ++k) {
    for (Index j = 0; j <= ny; ++j) {
      for (Index i = 0; i <= nx; ++i)
        builder.add_point(place(xs[i], ys[j], zs[k]));
    }
  }
  // VTK hexahedron: bottom quad counter-clockwise seen from +z, then the top.
  for (Index k = 0; k < nz; ++k) {
    for (Index j = 0; j < ny; ++j) {
      for (Index i = 0; i < nx; ++i) {
        const std::array<Index, 8> v = {node(i, j, k),
                                        node(i + 1, j, k),
                                        node(i + 1, j + 1, k),
                                        node(i, j + 1, k),
                                        node(i, j, k + 1),
                                        node(i + 1, j, k + 1),
                                        node(i + 1, j + 1, k + 1),
                                        node(i, j + 1, k + 1)};
        builder.add_cell(CellShape::hexahedron, v);
      }
    }
  }

  const std::string z_lo = options.two_d ? "back" : "z_min";
  const std::string z_hi = options.two_d ? "front" : "z_max";
  const std::vector<std::string> sides = {"x_min", "x_max", "y_min", "y_max", z_lo, z_hi};
  // Split sides: the split, the face's centre and which half it is in.
  std::vector<const BoxPatchSplit*> split_of(sides.size(), nullptr);
  for (const BoxPatchSplit& split : options.splits) {
    const auto it = std::find(sides.begin(), sides.end(), split.patch);
    const std::string where = grid_name + ": split of patch '" + split.patch + "'";
    require_input(it != sides.end(), where + ": no such side (x_min, x_max, y_min, y_max, " + z_lo +
                                         ", " + z_hi + ")");
    const auto side = static_cast<std::size_t>(it - sides.begin());
    require_input(!split_of[side], where + ": the side is split twice");
    require_input(split.axis >= 0 && split.axis < 3 && split.axis != static_cast<int>(side / 2),
                  where + ": axis must run along the side, not across it");
    require_input(!split.below.empty() && !split.above.empty() && split.below != split.above,
                  where + ": give two different names, below and above");
    split_of[side] = &split;
  }
  std::vector<std::array<Index, 2>> split_counts(sides.size(), {0, 0});
  auto side_patch = [&](std::size_t side, const std::array<Index, 4>& f) -> std::string {
    const BoxPatchSplit* split = split_of[side];
    if (!split)
      return sides[side];
    Vec3 centre = Vec3::Zero();
    for (const Index v : f)
      centre +=
          place(xs[v % (nx + 1)], ys[(v / (nx + 1)) % (ny + 1)], zs[v / ((nx + 1) * (ny + 1))]);
    const bool below = centre[split->axis] / 4 < split->at;
    ++split_counts[side][below ? 0 : 1];
    return below ? split->below : split->above;
  };
  for (std::size_t side = 0; side < sides.size(); ++side) {
    if (split_of[side]) {
      builder.declare_patch(split_of[side]->below);
      builder.declare_patch(split_of[side]->above);
    } else {
      builder.declare_patch(sides[side]);
    }
  }
  for (Index k = 0; k < nz; ++k) {
    for (Index j = 0; j < ny; ++j) {
      for (Index side = 0; side < 2; ++side) {
        const Index i = side == 0 ? 0 : nx;
        const std::array<Index, 4> f = {node(i, j, k), node(i, j + 1, k), node(i, j + 1, k + 1),
                                        node(i, j, k + 1)};
        builder.add_boundary_face(f, side_patch(static_cast<std::size_t>(side), f));
      }
    }
  }
  for (Index k = 0; k < nz; ++k) {
    for (Index i = 0; i < nx; ++i) {
      for (Index side = 0; side < 2; ++side) {
        const Index j = side == 0 ? 0 : ny;
        const std::array<Index, 4> f = {node(i, j, k), node(i + 1, j, k), node(i + 1, j, k + 1),
                                        node(i, j, k + 1)};
        builder.add_boundary_face(f, side_patch(static_cast<std::size_t>(2 + side), f));
      }
    }
  }
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i) {
      for (Index side = 0; side < 2; ++side) {
        const Index k = side == 0 ? 0 : nz;
        const std::array<Index, 4> f = {node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                                        node(i, j + 1, k)};
        builder.add_boundary_face(f, side_patch(static_cast<std::size_t>(4 + side), f));
      }
    }
  }
  for (std::size_t side = 0; side < sides.size(); ++side) {
    if (split_of[side] && (split_counts[side][0] == 0 || split_counts[side][1] == 0)) {
      throw InputError(
          grid_name + ": split of patch '" + sides[side] + "' at " +
          std::to_string(split_of[side]->at) + " m leaves patch '" +
          (split_counts[side][0] == 0 ? split_of[side]->below : split_of[side]->above) +
          "' without faces; put `at` inside the side");
    }
  }
  grid.topology = builder.build(grid_name);
  return grid;
}

}  // namespace oversea
