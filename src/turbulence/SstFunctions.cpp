#include "turbulence/SstFunctions.hpp"

#include <algorithm>
#include <cmath>

namespace oversea {

Real sst_cross_diffusion(const SstCoefficients& c, Real omega, Real grad_k_dot_grad_omega) {
  return std::max(2 * c.sigma_omega2 * grad_k_dot_grad_omega / omega, c.cross_diffusion_floor);
}

Real sst_f1(const SstCoefficients& c, Real k, Real omega, Real wall_distance, Real nu,
            Real cross_diffusion) {
  const Real d = wall_distance;
  const Real arg1 =
      std::min(std::max(std::sqrt(k) / (c.beta_star * omega * d), 500 * nu / (d * d * omega)),
               4 * c.sigma_omega2 * k / (cross_diffusion * d * d));
  return std::tanh(std::pow(arg1, 4));
}

Real sst_f2(const SstCoefficients& c, Real k, Real omega, Real wall_distance, Real nu) {
  const Real d = wall_distance;
  const Real arg2 =
      std::max(2 * std::sqrt(k) / (c.beta_star * omega * d), 500 * nu / (d * d * omega));
  return std::tanh(arg2 * arg2);
}

Real sst_eddy_viscosity(const SstCoefficients& c, Real k, Real omega, Real strain_rate, Real f2) {
  return c.a1 * k / std::max(c.a1 * omega, strain_rate * f2);
}

Real sst_production(const SstCoefficients& c, Real nu_t, Real strain_rate, Real k, Real omega) {
  return std::min(nu_t * strain_rate * strain_rate, c.production_limiter * c.beta_star * k * omega);
}

}  // namespace oversea
