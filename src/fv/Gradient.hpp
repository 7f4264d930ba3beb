#pragma once
// Cell-centred gradients of a scalar: Green–Gauss with linearly interpolated
// face values, and weighted least squares (weights 1/|d|²). Both are exact for
// linear fields on any mesh when face values are (least squares always; Green–
// Gauss on meshes where linear interpolation is exact at face centroids).
// Gradients are computed on owned cells; ghost entries are the caller's to
// exchange.

#include <string>
#include <vector>

#include "fv/ScalarField.hpp"

namespace oversea {

/// Gradient reconstruction method.
enum class GradientScheme { green_gauss, least_squares };

/// Parses "green-gauss" / "least-squares"; throws InputError listing both.
GradientScheme gradient_scheme_from_name(const std::string& name, const std::string& context);

/// Precomputed inverse least-squares matrices, one per owned cell.
struct LeastSquaresWeights {
  std::vector<Mat3> inverse;
  std::vector<bool> use_patch;  ///< boundary patches in the stencil
};

/// Builds the least-squares matrices of a geometry from internal faces and the
/// boundary faces of every patch p with use_patch[p] (all patches when empty).
LeastSquaresWeights make_least_squares_weights(const FvGeometry& g,
                                               const std::vector<bool>& use_patch = {});

/// ∇φ on owned cells (size n_cells; ghost entries left zero). Least squares
/// uses the boundary faces of the patches `ls` was built with, so a boundary
/// whose value is only a zero-gradient extrapolation (pressure at a wall) can
/// be left out and the gradient stays exact for linear fields there.
std::vector<Vec3> gradient(const FvGeometry& g, const ScalarField& phi, GradientScheme scheme,
                           const LeastSquaresWeights& ls);

/// Barth–Jespersen limiting of `grad` on owned cells, so the reconstruction at
/// every face centroid stays within the cell's neighbour min/max (bounded
/// second-order convection).
void limit_gradient(const FvGeometry& g, const ScalarField& phi, std::vector<Vec3>& grad);

}  // namespace oversea
