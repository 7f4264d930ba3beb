#pragma once
// Finite-volume terms added into a FaceMatrix (rows of owned cells). Signs:
// every term is added as it appears on the left of
//   ∂φ/∂t + ∇·(F φ) − ∇·(Γ ∇φ) = S,
// so the matrix of a well-posed problem has a positive diagonal.

#include <string>
#include <vector>

#include "fv/Gradient.hpp"
#include "linalg/FaceMatrix.hpp"

namespace oversea {

/// Convection discretisation. Higher orders go in by deferred correction: the
/// matrix is upwind and the difference to the higher-order face value is a
/// source, so the matrix stays an M-matrix.
enum class ConvectionScheme {
  upwind,           ///< first order
  linear_upwind,    ///< second order: φ_f = φ_U + ∇φ_U·(x_f − x_U)
  high_resolution,  ///< linear upwind with Barth–Jespersen-limited gradients (bounded)
};

/// Parses "upwind" / "linear-upwind" / "high-resolution"; throws InputError.
ConvectionScheme convection_scheme_from_name(const std::string& name, const std::string& context);

/// Time discretisation.
enum class TimeScheme { euler, bdf2 };

/// Parses "euler" / "bdf2"; throws InputError.
TimeScheme time_scheme_from_name(const std::string& name, const std::string& context);

/// −∇·(Γ∇φ): implicit orthogonal part, explicit non-orthogonal correction with
/// the face gradient interpolated from `grad` (may be empty: no correction).
/// At a fixed value with PatchBc::tangential_derivative the correction is
/// that derivative; elsewhere on the boundary it is k·∇φ of the owner.
/// `gamma` holds one diffusivity per face.
void add_diffusion(const FvGeometry& g, const std::vector<Real>& gamma, const ScalarField& phi,
                   const std::vector<Vec3>& grad, FaceMatrix& m);

/// d·∇φ at boundary face f (d = C_f − C_P, FvGeometry::delta) of a fixed
/// value: the slope at the face of the quadratic along the face normal
/// through φ_b, φ_P and the second cell's φ_N (FvGeometry::wall_second_face).
/// Exact for quadratics along the normal, where the two-point φ_b − φ_P is
/// off by half the second derivative; that two-point difference where the
/// face has no second cell.
Real wall_difference(const FvGeometry& g, const ScalarField& phi, Index f);

/// Makes the orthogonal part of add_diffusion's flux through fixed-value
/// faces second order where the geometry has a second cell: takes off the
/// two-point terms add_diffusion put in and adds −Γ D wall_difference
/// implicitly, so the owner's diagonal grows to Γ D σ/(σ − 1) and its row
/// couples to the second cell with −Γ D/(σ(σ − 1)), negative as a
/// neighbour's coefficient is. Implicit, the wall shear follows the wall's
/// and the fluid's velocities within one solve, as the two-point one does
/// (moving bodies' corrector iterations need that). The two-point difference
/// is first order in the face's gradient; in a wall cell that is an O(1)
/// error in the momentum balance over one layer, which on stretched grids
/// keeps the pressure's largest error below second order
/// (mms-steady-stretched). Call after add_diffusion with the same Γ.
void add_second_order_wall_flux(const FvGeometry& g, const std::vector<Real>& gamma,
                                const ScalarField& phi, FaceMatrix& m);

/// ∇·(F φ) with face volume fluxes `flux` (F_f = u_f·S_f, owner → neighbour,
/// outward on boundaries). `grad` (owned and ghost cells, ghosts exchanged) is
/// used by the second-order schemes; for high_resolution pass it limited
/// (limit_gradient) before the exchange, so every rank sees the same values.
void add_convection(const FvGeometry& g, const std::vector<Real>& flux, ConvectionScheme scheme,
                    const ScalarField& phi, const std::vector<Vec3>& grad, FaceMatrix& m);

/// Takes each owned cell's net outflow Σ_f F_f (internal and boundary faces)
/// off `diagonal`, so that ∇·(F φ) becomes ∇·(F φ) − φ ∇·F, the advective
/// form: the diagonal then equals the sum of the inflows however far the
/// fluxes are from conserving mass, and nothing changes once they do.
void subtract_net_outflow(const FvGeometry& g, const std::vector<Real>& flux,
                          std::vector<Real>& diagonal);
inline void subtract_net_outflow(const FvGeometry& g, const std::vector<Real>& flux,
                                 FaceMatrix& m) {
  subtract_net_outflow(g, flux, m.diagonal);
}

/// ∂φ/∂t with step dt: Euler (φ − φ⁰)/Δt or BDF2 (3φ − 4φ⁰ + φ⁻¹)/(2Δt),
/// times the cell volume. `old_old` is ignored by Euler.
void add_time_derivative(const FvGeometry& g, Real dt, TimeScheme scheme,
                         const std::vector<Real>& old, const std::vector<Real>& old_old,
                         FaceMatrix& m);

/// The same for a quantity that must stay positive (k, ω): BDF2 where its
/// old-time source 2φ⁰ − ½φ⁻¹ is not negative, Euler in the cells where it
/// is (φ fell more than fourfold in the last step), since a negative source
/// drives the cell below zero whatever the rest of its row. Returns the
/// number of owned cells that took Euler (0 for Euler throughout).
Index add_positive_time_derivative(const FvGeometry& g, Real dt, TimeScheme scheme,
                                   const std::vector<Real>& old, const std::vector<Real>& old_old,
                                   FaceMatrix& m);

/// Coefficient of φ_P in the time term per unit volume (1/Δt or 3/(2Δt)).
Real time_diagonal_factor(Real dt, TimeScheme scheme);

/// r = b − A x on owned cells, with x given on owned and ghost cells.
std::vector<Real> residual(const FvGeometry& g, const FaceMatrix& m, const std::vector<Real>& x);

/// Σ_N a_N x_N (off-diagonal product) on owned cells.
std::vector<Real> off_diagonal_product(const FvGeometry& g, const FaceMatrix& m,
                                       const std::vector<Real>& x);

}  // namespace oversea
