#include "fv/Operators.hpp"

#include <algorithm>

#include "core/Error.hpp"

namespace oversea {

ConvectionScheme convection_scheme_from_name(const std::string& name, const std::string& context) {
  if (name == "upwind")
    return ConvectionScheme::upwind;
  if (name == "linear-upwind")
    return ConvectionScheme::linear_upwind;
  if (name == "high-resolution")
    return ConvectionScheme::high_resolution;
  throw InputError(context + ": unknown convection scheme '" + name +
                   "'; valid: upwind, linear-upwind, high-resolution");
}

TimeScheme time_scheme_from_name(const std::string& name, const std::string& context) {
  if (name == "euler")
    return TimeScheme::euler;
  if (name == "bdf2")
    return TimeScheme::bdf2;
  throw InputError(context + ": unknown time scheme '" + name + "'; valid: euler, bdf2");
}

void add_diffusion(const FvGeometry& g, const std::vector<Real>& gamma, const ScalarField& phi,
                   const std::vector<Vec3>& grad, FaceMatrix& m) {
  const bool correct = !grad.empty();
  for (Index f = 0; f < g.n_internal_faces; ++f) {
    const Index o = g.owner[f], n = g.neighbour[f];
    const Real c = gamma[f] * g.diffusion_coefficient[f];
    const bool own_n = n < g.n_owned_cells;
    m.diagonal[o] += c;
    m.upper[f] -= c;
    if (own_n) {
      m.diagonal[n] += c;
      m.lower[f] -= c;
    }
    if (correct) {
      const Vec3 face_grad = g.weight[f] * grad[o] + (1 - g.weight[f]) * grad[n];
      const Real corr = gamma[f] * g.non_orthogonal[f].dot(face_grad);
      m.source[o] += corr;
      if (own_n)
        m.source[n] -= corr;
    }
  }
  for (Index p = 0; p < static_cast<Index>(g.patches.size()); ++p) {
    const Patch& patch = g.patches[p];
    const PatchBc& bc = phi.bcs[p];
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      const Index o = g.owner[f];
      const Real v = bc.value[f - patch.first_face];
      // The face-centre-to-centroid line of a sheared boundary cell is not
      // normal to the face: the orthogonal part alone would miss the
      // tangential change of φ along it, an O(1) error in the wall gradient.
      // A fixed value's change along the face is known from the boundary
      // data: the owner's gradient would take it at the centroid, an O(h)
      // error in the flux that left the pressure first order next to skewed
      // walls (mms-steady-skewed).
      const bool from_data = bc.kind == BcKind::fixed_value && !bc.tangential_derivative.empty();
      Real corr = 0.0;
      if (correct && bc.kind != BcKind::fixed_gradient) {
        corr = gamma[f] * (from_data ? bc.tangential_derivative[f - patch.first_face]
                                     : g.non_orthogonal[f].dot(grad[o]));
      }
      if (bc.kind == BcKind::fixed_value) {
        const Real c = gamma[f] * g.diffusion_coefficient[f];
        m.diagonal[o] += c;
        m.source[o] += c * v + corr;
      } else if (bc.kind == BcKind::linear) {
        // Γ D (φ_f − φ_P) with φ_f = a φ_P + b.
        const Real c = gamma[f] * g.diffusion_coefficient[f];
        m.diagonal[o] += c * (1.0 - bc.internal[f - patch.first_face]);
        m.source[o] += c * v + corr;
      } else {
        m.source[o] += gamma[f] * g.area_magnitude[f] * v;
      }
    }
  }
}

Real wall_difference(const FvGeometry& g, const ScalarField& phi, Index f) {
  const Index b = g.boundary_index(f);
  const Index o = g.owner[f];
  const Real to_owner = phi.cells[o] - phi.boundary[b];
  const Index second = g.wall_second_cell(b);
  if (second < 0)
    return -to_owner;
  // φ(s) = φ_b + c₁ s + c₂ s² through s = −1 and s = −σ; c₁ is d·∇φ.
  const Real sigma = g.wall_second_position[b];
  return (phi.cells[second] - phi.boundary[b] - sigma * sigma * to_owner) / (sigma * (sigma - 1.0));
}

void add_second_order_wall_flux(const FvGeometry& g, const std::vector<Real>& gamma,
                                const ScalarField& phi, FaceMatrix& m) {
  if (g.wall_second_face.empty())
    return;
  for (Index p = 0; p < static_cast<Index>(g.patches.size()); ++p) {
    if (phi.bcs[p].kind != BcKind::fixed_value)
      continue;
    const Patch& patch = g.patches[p];
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      const Index b = g.boundary_index(f);
      if (g.wall_second_face[b] < 0)
        continue;
      const Index o = g.owner[f], to_second = g.wall_second_face[b];
      const Real c = gamma[f] * g.diffusion_coefficient[f];
      const Real sigma = g.wall_second_position[b];
      // −c c₁ = c [σ² φ_P − φ_N − (σ² − 1) φ_b] / (σ(σ − 1)), less the
      // two-point c (φ_P − φ_b).
      m.diagonal[o] += c * (sigma / (sigma - 1.0) - 1.0);
      (g.owner[to_second] == o ? m.upper : m.lower)[to_second] -= c / (sigma * (sigma - 1.0));
      m.source[o] += c * phi.boundary[b] / sigma;
    }
  }
}

void add_convection(const FvGeometry& g, const std::vector<Real>& flux, ConvectionScheme scheme,
                    const ScalarField& phi, const std::vector<Vec3>& grad, FaceMatrix& m) {
  const bool high_order = scheme != ConvectionScheme::upwind;
  for (Index f = 0; f < g.n_internal_faces; ++f) {
    const Index o = g.owner[f], n = g.neighbour[f];
    const Real F = flux[f];
    const bool own_n = n < g.n_owned_cells;
    m.diagonal[o] += std::max(F, 0.0);
    m.upper[f] += std::min(F, 0.0);
    if (own_n) {
      m.diagonal[n] += std::max(-F, 0.0);
      m.lower[f] += std::min(-F, 0.0);
    }
    if (high_order) {
      const Index u = F >= 0 ? o : n;
      const Real correction = F * grad[u].dot(g.face_centre[f] - g.cell_centre[u]);
      m.source[o] -= correction;
      if (own_n)
        m.source[n] += correction;
    }
  }
  for (Index p = 0; p < static_cast<Index>(g.patches.size()); ++p) {
    const Patch& patch = g.patches[p];
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      Real a, b;
      boundary_value_coefficients(g, phi, p, f, a, b);
      const Index o = g.owner[f];
      m.diagonal[o] += flux[f] * a;
      m.source[o] -= flux[f] * b;
    }
  }
}

void subtract_net_outflow(const FvGeometry& g, const std::vector<Real>& flux,
                          std::vector<Real>& diagonal) {
  const Index n = g.n_owned_cells;
  for (Index f = 0; f < g.n_faces; ++f) {
    diagonal[g.owner[f]] -= flux[f];
    if (f < g.n_internal_faces && g.neighbour[f] < n)
      diagonal[g.neighbour[f]] += flux[f];
  }
}

Real time_diagonal_factor(Real dt, TimeScheme scheme) {
  return scheme == TimeScheme::euler ? 1.0 / dt : 1.5 / dt;
}

namespace {

// Euler or BDF2 per cell; with keep_positive, Euler wherever BDF2's old-time
// source would be negative. Returns the cells that took Euler for BDF2.
Index add_time_terms(const FvGeometry& g, Real dt, TimeScheme scheme, bool keep_positive,
                     const std::vector<Real>& old, const std::vector<Real>& old_old,
                     FaceMatrix& m) {
  Index euler = 0;
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    const Real vdt = g.volume[c] / dt;
    if (scheme == TimeScheme::bdf2) {
      const Real bdf2_old = 2.0 * old[c] - 0.5 * old_old[c];
      if (!keep_positive || bdf2_old >= 0) {
        m.diagonal[c] += 1.5 * vdt;
        m.source[c] += vdt * bdf2_old;
        continue;
      }
      ++euler;
    }
    m.diagonal[c] += vdt;
    m.source[c] += vdt * old[c];
  }
  return euler;
}

}  // namespace

void add_time_derivative(const FvGeometry& g, Real dt, TimeScheme scheme,
                         const std::vector<Real>& old, const std::vector<Real>& old_old,
                         FaceMatrix& m) {
  add_time_terms(g, dt, scheme, false, old, old_old, m);
}

Index add_positive_time_derivative(const FvGeometry& g, Real dt, TimeScheme scheme,
                                   const std::vector<Real>& old, const std::vector<Real>& old_old,
                                   FaceMatrix& m) {
  return add_time_terms(g, dt, scheme, true, old, old_old, m);
}

std::vector<Real> off_diagonal_product(const FvGeometry& g, const FaceMatrix& m,
                                       const std::vector<Real>& x) {
  std::vector<Real> y(g.n_owned_cells, 0.0);
  for (Index f = 0; f < g.n_internal_faces; ++f) {
    const Index o = g.owner[f], n = g.neighbour[f];
    y[o] += m.upper[f] * x[n];
    if (n < g.n_owned_cells)
      y[n] += m.lower[f] * x[o];
  }
  for (const ExtraCoupling& e : m.extra)
    y[e.row] += e.value * x[e.column];
  return y;
}

std::vector<Real> residual(const FvGeometry& g, const FaceMatrix& m, const std::vector<Real>& x) {
  std::vector<Real> r = off_diagonal_product(g, m, x);
  for (Index c = 0; c < g.n_owned_cells; ++c)
    r[c] = m.source[c] - m.diagonal[c] * x[c] - r[c];
  return r;
}

}  // namespace oversea
