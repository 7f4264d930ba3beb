#pragma once
// Interpolation weights of one receptor from a stencil of donor-cell centres:
// a kernel on small values (STYLE.md §5), testable without any grid.

#include <cstdint>
#include <span>
#include <string_view>

#include "assembly/AssemblyOptions.hpp"
#include "core/Types.hpp"

namespace oversea {

/// How a receptor's weights were computed.
enum class InterpolationMethod : std::uint8_t {
  linear,            ///< least-squares linear: exact for constant and linear fields
  inverse_distance,  ///< bounded fallback: exact for constants only
  quadratic          ///< least-squares quadratic: exact for quadratic fields
};

/// Lower-case name of a method, for messages.
inline std::string_view to_string(InterpolationMethod method) {
  switch (method) {
    case InterpolationMethod::linear:
      return "linear";
    case InterpolationMethod::quadratic:
      return "quadratic";
    default:
      return "inverse-distance";
  }
}

/// Fills `weights` (same size as `stencil`) so that f(receptor) ≈ Σ w_i f(x_i),
/// and returns the method used. Least-squares linear fit f ≈ a + g·(x − x_r)
/// weighted by 1/(d² + (0.1 h)²) first; directions in which the stencil is
/// flat (2-D grids, one cell thick) are dropped by a pseudo-inverse. Falls back
/// to inverse-distance weights when the fit is ill-conditioned (options'
/// max_condition), is not exact for linear fields (too few or collinear
/// points), or has a weight outside [min_weight, max_weight].
InterpolationMethod interpolation_weights(const Vec3& receptor, std::span<const Vec3> stencil,
                                          const AssemblyOptions& options, std::span<Real> weights);

/// The least-squares quadratic fit f ≈ a + g·x + ½xᵀHx (x = point − receptor)
/// over `stencil`, with the same weighting, dropped flat directions and
/// checks as the linear fit, the check being exactness for quadratics.
/// Returns false (weights unspecified) when the fit fails a check; the
/// caller then falls back to interpolation_weights().
bool quadratic_interpolation_weights(const Vec3& receptor, std::span<const Vec3> stencil,
                                     const AssemblyOptions& options, std::span<Real> weights);

}  // namespace oversea
