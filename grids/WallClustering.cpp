#include "grids/WallClustering.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/Error.hpp"

namespace oversea {
namespace {

// A grid needing more layers than this in one direction is a typo (a first
// cell height in millimetres given in metres, say), not a request.
constexpr Index k_max_layers = 100000;

void check_length(Real length, const std::string& context) {
  if (!(std::isfinite(length) && length > 0)) {
    std::ostringstream m;
    m << context << "the length to fill with layers (" << length << " m) must be positive";
    throw InputError(m.str());
  }
}

void check_count(Index n_layers, const std::string& context) {
  if (n_layers < 1 || n_layers > k_max_layers) {
    std::ostringstream m;
    m << context << "the layer count (" << n_layers << ") must be between 1 and " << k_max_layers;
    throw InputError(m.str());
  }
}

void check_first_height(Real length, Real first_cell_height, const std::string& context) {
  if (!(std::isfinite(first_cell_height) && first_cell_height > 0 && first_cell_height <= length)) {
    std::ostringstream m;
    m << context << "first_cell_height (" << first_cell_height
      << " m) must be positive and at most the length to fill (" << length << " m)";
    throw InputError(m.str());
  }
}

// h1 · (1 + r + … + r^(n−1)), summed directly: exact enough for r near 1,
// where the closed form (r^n − 1)/(r − 1) cancels.
Real geometric_sum(Real h1, Real r, Index n) {
  Real sum = 0, h = h1;
  for (Index k = 0; k < n; ++k) {
    sum += h;
    h *= r;
  }
  return sum;
}

// The ratio r with geometric_sum(h1, r, n) = length, by bisection (the sum is
// increasing in r > 0, so this cannot fail once bracketed; 200 halvings reach
// round-off from any bracket we build).
Real solve_ratio(Real length, Real h1, Index n) {
  if (n == 1)
    return 1.0;
  Real lo = 0, hi = 1;
  if (geometric_sum(h1, 1.0, n) < length) {
    lo = 1;
    // The last term alone reaches `length` at r = (length/h1)^(1/(n−1)).
    hi = std::pow(length / h1, 1.0 / static_cast<Real>(n - 1)) * (1 + 1e-12);
  }
  for (int it = 0; it < 200 && hi - lo > 4 * std::numeric_limits<Real>::epsilon() * hi; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (geometric_sum(h1, mid, n) < length ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

WallClustering geometric(Real length, Real h1, Real ratio, Index n) {
  WallClustering c;
  c.length = length;
  c.growth_ratio = ratio;
  c.thicknesses.resize(n);
  Real h = h1;
  for (Index k = 0; k < n; ++k) {
    c.thicknesses[k] = h;
    h *= ratio;
  }
  // Absorb the round-off of the sum in the last layer so the interfaces end
  // exactly at `length`.
  Real inner = 0;
  for (Index k = 0; k + 1 < n; ++k)
    inner += c.thicknesses[k];
  c.thicknesses.back() = length - inner;
  return c;
}

}  // namespace

std::vector<Real> WallClustering::coordinates() const {
  std::vector<Real> x(thicknesses.size() + 1, 0.0);
  for (std::size_t k = 0; k < thicknesses.size(); ++k)
    x[k + 1] = x[k] + thicknesses[k];
  x.back() = length;
  return x;
}

std::string WallClustering::describe() const {
  std::ostringstream out;
  out << n_layers() << (n_layers() == 1 ? " layer" : " layers") << ", growth ratio "
      << std::setprecision(5) << growth_ratio << ", first " << std::setprecision(4) << first()
      << " m, last " << last() << " m";
  return out.str();
}

WallClustering clustering_by_max_ratio(Real length, Real first_cell_height, Real growth_ratio,
                                       const std::string& context) {
  check_length(length, context);
  check_first_height(length, first_cell_height, context);
  if (!(std::isfinite(growth_ratio) && growth_ratio >= 1)) {
    std::ostringstream m;
    m << context << "growth_ratio (" << growth_ratio << ") must be at least 1";
    throw InputError(m.str());
  }
  // Smallest n whose layers at the maximum ratio reach the length (a relative
  // slack of 1e-12 keeps an exact fit from costing an extra layer).
  Index n = 0;
  Real sum = 0, h = first_cell_height;
  while (sum < length * (1 - 1e-12)) {
    sum += h;
    h *= growth_ratio;
    if (++n > k_max_layers) {
      std::ostringstream m;
      m << context << "first_cell_height (" << first_cell_height << " m) and growth_ratio ("
        << growth_ratio << ") would need more than " << k_max_layers << " layers to fill " << length
        << " m";
      throw InputError(m.str());
    }
  }
  const Real ratio = std::min(solve_ratio(length, first_cell_height, n), growth_ratio);
  return geometric(length, first_cell_height, n == 1 ? 1.0 : ratio, n);
}

WallClustering clustering_by_count(Real length, Real first_cell_height, Index n_layers,
                                   const std::string& context) {
  check_length(length, context);
  check_count(n_layers, context);
  check_first_height(length, first_cell_height, context);
  if (n_layers == 1)
    return uniform_clustering(length, 1, context);
  return geometric(length, first_cell_height, solve_ratio(length, first_cell_height, n_layers),
                   n_layers);
}

WallClustering clustering_by_ratio(Real length, Index n_layers, Real growth_ratio,
                                   const std::string& context) {
  check_length(length, context);
  check_count(n_layers, context);
  if (!(std::isfinite(growth_ratio) && growth_ratio > 0)) {
    std::ostringstream m;
    m << context << "growth_ratio (" << growth_ratio << ") must be positive";
    throw InputError(m.str());
  }
  const Real h1 = length / geometric_sum(1.0, growth_ratio, n_layers);
  return geometric(length, h1, growth_ratio, n_layers);
}

WallClustering uniform_clustering(Real length, Index n_layers, const std::string& context) {
  check_length(length, context);
  check_count(n_layers, context);
  return geometric(length, length / static_cast<Real>(n_layers), 1.0, n_layers);
}

WallClustering both_ends_clustering(Real length, Index n_layers, Real first_cell_height,
                                    const std::string& context) {
  check_length(length, context);
  check_count(n_layers, context);
  const Real uniform = length / static_cast<Real>(n_layers);
  if (!(std::isfinite(first_cell_height) && first_cell_height > 0 &&
        first_cell_height <= uniform * (1 + 1e-12))) {
    std::ostringstream m;
    m << context << "first_cell_height (" << first_cell_height
      << " m) must be positive and at most length/n (" << uniform << " m)";
    throw InputError(m.str());
  }
  if (first_cell_height >= uniform * (1 - 1e-12) || n_layers < 3) {
    // n = 2 has its only interface at the middle whatever β is.
    return uniform_clustering(length, n_layers, context);
  }
  const Real n = static_cast<Real>(n_layers);
  auto first_layer = [&](Real beta) {
    return 0.5 * length * (1 - std::tanh(beta * (1 - 2 / n)) / std::tanh(beta));
  };
  // The first layer shrinks monotonically from L/n (β → 0) toward 0.
  Real lo = 1e-8, hi = 1;
  while (first_layer(hi) > first_cell_height) {
    lo = hi;
    hi *= 2;
    if (hi > 1e3) {
      std::ostringstream m;
      m << context << "first_cell_height (" << first_cell_height
        << " m) is too small for two-sided clustering of " << n_layers << " layers over " << length
        << " m";
      throw InputError(m.str());
    }
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (first_layer(mid) > first_cell_height ? lo : hi) = mid;
  }
  const Real beta = 0.5 * (lo + hi);
  std::vector<Real> x(n_layers + 1);
  for (Index i = 0; i <= n_layers; ++i) {
    x[i] = 0.5 * length * (1 + std::tanh(beta * (2 * i / n - 1)) / std::tanh(beta));
  }
  x.front() = 0;
  x.back() = length;
  WallClustering c;
  c.length = length;
  c.thicknesses.resize(n_layers);
  for (Index i = 0; i < n_layers; ++i)
    c.thicknesses[i] = x[i + 1] - x[i];
  c.growth_ratio = 1;
  for (Index i = 0; i + 1 < n_layers; ++i) {
    const Real r = c.thicknesses[i + 1] / c.thicknesses[i];
    c.growth_ratio = std::max(c.growth_ratio, std::max(r, 1 / r));
  }
  return c;
}

WallClustering wall_normal_layers(Real outer_distance, Real first_cell_height, Real growth_ratio,
                                  Index n_radial, const std::string& context) {
  return n_radial > 0
             ? clustering_by_count(outer_distance, first_cell_height, n_radial, context)
             : clustering_by_max_ratio(outer_distance, first_cell_height, growth_ratio, context);
}

}  // namespace oversea
