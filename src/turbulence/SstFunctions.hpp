#pragma once
// The pointwise parts of the SST model (NASA TMR, SST-2003; kinematic
// quantities, incompressible): blending functions, eddy viscosity and the
// limited production, for one cell at a time. SstModel applies them.

#include "turbulence/SstCoefficients.hpp"

namespace oversea {

/// CD_kω = max(2 σ_ω2 ∇k·∇ω / ω, floor) [1/s²].
Real sst_cross_diffusion(const SstCoefficients& c, Real omega, Real grad_k_dot_grad_omega);

/// F1 = tanh(arg1⁴), arg1 = min(max(√k/(β* ω d), 500 ν/(d² ω)), 4 σ_ω2 k/(CD_kω d²)),
/// with d the wall distance [m] and `cross_diffusion` CD_kω.
Real sst_f1(const SstCoefficients& c, Real k, Real omega, Real wall_distance, Real nu,
            Real cross_diffusion);

/// F2 = tanh(arg2²), arg2 = max(2√k/(β* ω d), 500 ν/(d² ω)).
Real sst_f2(const SstCoefficients& c, Real k, Real omega, Real wall_distance, Real nu);

/// ν_t = a1 k / max(a1 ω, S F2), S = √(2 S_ij S_ij) the strain rate [m²/s].
Real sst_eddy_viscosity(const SstCoefficients& c, Real k, Real omega, Real strain_rate, Real f2);

/// P̃_k = min(ν_t S², limiter·β*·k·ω) [m²/s³].
Real sst_production(const SstCoefficients& c, Real nu_t, Real strain_rate, Real k, Real omega);

}  // namespace oversea
