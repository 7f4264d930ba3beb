#pragma once
// Figures of merit of flow past a circular cylinder (axis z, free stream
// along +x): force coefficients, the steady wake's
// recirculation length, and for periodic shedding the mean drag, lift
// amplitude and Strouhal number from the force history.

#include <vector>

#include "core/Communicator.hpp"
#include "flow/PimpleSolver.hpp"

namespace oversea {

/// Reference quantities of the coefficients.
struct CylinderReference {
  Real diameter = 1.0;         ///< D [m]
  Real speed = 1.0;            ///< U [m/s]
  Real span = 1.0;             ///< length of the cylinder in the grid [m]
  Real density = 1.0;          ///< ρ [kg/m³]
  Vec3 centre = Vec3::Zero();  ///< a point on the axis [m]
};

/// Drag and lift coefficients of wall patch `patch` now: F / (½ρU²D·span).
void cylinder_force_coefficients(const PimpleSolver& solver, Index patch,
                                 const CylinderReference& ref, Real& cd, Real& cl);

/// Length of the steady recirculation bubble behind the cylinder over D: from
/// the rear surface (x = x_c + D/2) to where u changes sign on the wake axis
/// y = y_c.
/// Returns 0 when there is no reversed flow. Collective.
Real recirculation_length(const PimpleSolver& solver, const CylinderReference& ref,
                          const Communicator& comm);

/// Kinematic pressure on the face of wall patch `patch` nearest to x (every
/// rank gets the value of the rank holding that face). Collective.
Real wall_pressure_near(const PimpleSolver& solver, Index patch, const Vec3& x,
                        const Communicator& comm);

/// Mean drag, lift amplitude (half the peak-to-peak), the largest drag and
/// lift, and Strouhal number f·D/U from the upward zero crossings of the lift
/// over the samples with t ≥ t_start, whole periods only. Fails (returns
/// false) with fewer than two full periods.
struct SheddingStatistics {
  Real cd_mean = 0, cl_amplitude = 0, cl_rms = 0, strouhal = 0;
  Real cd_max = 0, cl_max = 0;
  /// Schäfer & Turek's 2D-2 pressure difference: the probes' Δp half a
  /// period after the last lift maximum whose half period was sampled
  /// (only when a Δp history is given).
  Real delta_p_half_period = 0;
  int periods = 0;
};
bool shedding_statistics(const std::vector<Real>& time, const std::vector<Real>& cd,
                         const std::vector<Real>& cl, Real t_start, const CylinderReference& ref,
                         SheddingStatistics& out, const std::vector<Real>& delta_p = {});

}  // namespace oversea
