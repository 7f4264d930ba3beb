#pragma once
// Options of a body's time integrator (plain struct; case parsing lives in sim).

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bodies/CorrectorMethod.hpp"
#include "bodies/HydrodynamicDerivatives.hpp"
#include "bodies/RelaxedFixedPoint.hpp"

namespace oversea {

/// How the BDF2 predictor–corrector of one body iterates and when it stops.
struct IntegratorOptions {
  /// "newton" (seed 3.10–3.12, preferred) or "relaxed-fixed-point" (3.8).
  std::string corrector = "newton";
  /// Hydrodynamic part of Newton's approximate Jacobian (added mass, damping),
  /// e.g. equivalent_spheroid_derivatives() or a coefficient model's.
  HydrodynamicDerivatives newton_derivatives;
  /// γ and its ramp for the relaxed fixed point.
  RelaxedFixedPointOptions fixed_point;
  /// Correctors at least / at most per step in advance() (seed: at least 2
  /// always, so the corrector's truncation error alone sets the accuracy;
  /// 2–3 Newton, 10 fixed point). A driver calling correct() itself uses
  /// these via Bdf2PredictorCorrector::wants_more_correctors().
  int min_correctors = 2;
  int max_correctors = 3;
  /// Converged when the last corrector moved the body origin by at most this
  /// [m] (seed: 1e-6 body lengths) …
  Real position_tolerance = 1e-6;
  /// … and turned it by at most this [rad] (seed: 1e-4 rad) …
  Real angle_tolerance = 1e-4;
  /// … and changed u, v, w by at most this [m/s] (default: not checked) …
  Real velocity_tolerance = std::numeric_limits<Real>::infinity();
  /// … and p, q, r by at most this [rad/s] (default: not checked).
  Real angular_rate_tolerance = std::numeric_limits<Real>::infinity();
  /// If true, advance() throws NumericalError when max_correctors did not
  /// converge; if false it accepts the last iterate (seed: fixed M).
  bool require_convergence = false;

  /// InputError naming `body` and the bad option.
  void validate(const std::string& body) const;
};

/// Valid corrector names.
std::vector<std::string> corrector_names();

/// The corrector chosen by `options.corrector`; InputError lists the valid names.
std::unique_ptr<CorrectorMethod> make_corrector(const IntegratorOptions& options);

}  // namespace oversea
