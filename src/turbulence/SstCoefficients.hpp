#pragma once
// Constants of Menter's k-ω SST model in its 2003 form (Menter, Kuntz &
// Langtry 2003), exactly as NASA's Turbulence Modeling Resource lists them
// (../shared/reference/sst_model.json, "SST-2003"): set 1 near walls (k-ω),
// set 2 away from them (k-ε transformed), blended by F1.

#include "core/Types.hpp"

namespace oversea {

/// SST-2003 constants. Never tuned: these are the model.
struct SstCoefficients {
  Real sigma_k1 = 0.85, sigma_omega1 = 0.5, beta1 = 0.075, gamma1 = 5.0 / 9.0;
  Real sigma_k2 = 1.0, sigma_omega2 = 0.856, beta2 = 0.0828, gamma2 = 0.44;
  Real beta_star = 0.09;
  Real kappa = 0.41;
  Real a1 = 0.31;
  /// P̃_k = min(P_k, limiter·β*·k·ω), in both equations (SST-2003).
  Real production_limiter = 10.0;
  /// Floor of the cross-diffusion term CD_kω in F1 [1/s²] (SST-2003).
  Real cross_diffusion_floor = 1e-10;
};

/// φ = F1·φ1 + (1 − F1)·φ2.
inline Real sst_blend(Real f1, Real inner, Real outer) {
  return f1 * inner + (1 - f1) * outer;
}

}  // namespace oversea
