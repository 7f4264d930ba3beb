#include "fv/Gradient.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"

namespace oversea {

GradientScheme gradient_scheme_from_name(const std::string& name, const std::string& context) {
  if (name == "green-gauss")
    return GradientScheme::green_gauss;
  if (name == "least-squares")
    return GradientScheme::least_squares;
  throw InputError(context + ": unknown gradient scheme '" + name +
                   "'; valid: green-gauss, least-squares");
}

LeastSquaresWeights make_least_squares_weights(const FvGeometry& g,
                                               const std::vector<bool>& use_patch) {
  LeastSquaresWeights w;
  w.use_patch = use_patch.empty() ? std::vector<bool>(g.patches.size(), true) : use_patch;
  std::vector<Mat3> m(g.n_owned_cells, Mat3::Zero());
  auto add = [&](Index f) {
    const Vec3& d = g.delta[f];
    const Mat3 dd = d * d.transpose() / d.squaredNorm();
    if (g.owner[f] < g.n_owned_cells)
      m[g.owner[f]] += dd;
    if (f < g.n_internal_faces && g.neighbour[f] < g.n_owned_cells)
      m[g.neighbour[f]] += dd;
  };
  for (Index f = 0; f < g.n_internal_faces; ++f)
    add(f);
  for (std::size_t p = 0; p < g.patches.size(); ++p) {
    if (!w.use_patch[p])
      continue;
    for (Index f = g.patches[p].first_face; f < g.patches[p].first_face + g.patches[p].n_faces; ++f)
      add(f);
  }
  w.inverse.resize(g.n_owned_cells);
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    if (std::abs(m[c].determinant()) < 1e-12) {
      throw NumericalError("least-squares gradient: cell " + std::to_string(c) +
                           " has too few neighbours in its stencil to fix a gradient");
    }
    w.inverse[c] = m[c].inverse();
  }
  return w;
}

std::vector<Vec3> gradient(const FvGeometry& g, const ScalarField& phi, GradientScheme scheme,
                           const LeastSquaresWeights& ls) {
  std::vector<Vec3> grad(g.n_cells, Vec3::Zero());
  const auto& v = phi.cells;
  if (scheme == GradientScheme::green_gauss) {
    for (Index f = 0; f < g.n_internal_faces; ++f) {
      const Index o = g.owner[f], n = g.neighbour[f];
      const Real face = g.weight[f] * v[o] + (1 - g.weight[f]) * v[n];
      grad[o] += face * g.area[f];
      grad[n] -= face * g.area[f];
    }
    for (Index f = g.n_internal_faces; f < g.n_faces; ++f) {
      grad[g.owner[f]] += phi.boundary[g.boundary_index(f)] * g.area[f];
    }
    for (Index c = 0; c < g.n_owned_cells; ++c)
      grad[c] /= g.volume[c];
  } else {
    for (Index f = 0; f < g.n_internal_faces; ++f) {
      const Index o = g.owner[f], n = g.neighbour[f];
      const Vec3& d = g.delta[f];
      const Vec3 r = d * ((v[n] - v[o]) / d.squaredNorm());
      grad[o] += r;
      grad[n] += r;  // (φ_o − φ_n)(−d)/|d|² is the same vector
    }
    for (std::size_t p = 0; p < g.patches.size(); ++p) {
      if (!ls.use_patch[p])
        continue;
      for (Index f = g.patches[p].first_face; f < g.patches[p].first_face + g.patches[p].n_faces;
           ++f) {
        const Index o = g.owner[f];
        const Vec3& d = g.delta[f];
        grad[o] += d * ((phi.boundary[g.boundary_index(f)] - v[o]) / d.squaredNorm());
      }
    }
    for (Index c = 0; c < g.n_owned_cells; ++c)
      grad[c] = ls.inverse[c] * grad[c];
  }
  for (Index c = g.n_owned_cells; c < g.n_cells; ++c)
    grad[c].setZero();
  return grad;
}

void limit_gradient(const FvGeometry& g, const ScalarField& phi, std::vector<Vec3>& grad) {
  const auto& v = phi.cells;
  std::vector<Real> lo(v.begin(), v.begin() + g.n_owned_cells), hi = lo;
  auto widen = [&](Index c, Real x) {
    if (c < g.n_owned_cells) {
      lo[c] = std::min(lo[c], x);
      hi[c] = std::max(hi[c], x);
    }
  };
  for (Index f = 0; f < g.n_internal_faces; ++f) {
    widen(g.owner[f], v[g.neighbour[f]]);
    widen(g.neighbour[f], v[g.owner[f]]);
  }
  for (Index f = g.n_internal_faces; f < g.n_faces; ++f)
    widen(g.owner[f], phi.boundary[g.boundary_index(f)]);
  std::vector<Real> limiter(g.n_owned_cells, 1.0);
  auto limit = [&](Index c, const Vec3& x_f) {
    if (c >= g.n_owned_cells)
      return;
    const Real dphi = grad[c].dot(x_f - g.cell_centre[c]);
    Real l = 1.0;
    if (dphi > 1e-300)
      l = std::min(1.0, (hi[c] - v[c]) / dphi);
    if (dphi < -1e-300)
      l = std::min(1.0, (lo[c] - v[c]) / dphi);
    limiter[c] = std::min(limiter[c], l);
  };
  for (Index f = 0; f < g.n_faces; ++f) {
    limit(g.owner[f], g.face_centre[f]);
    if (f < g.n_internal_faces)
      limit(g.neighbour[f], g.face_centre[f]);
  }
  for (Index c = 0; c < g.n_owned_cells; ++c)
    grad[c] *= limiter[c];
}

}  // namespace oversea
