#pragma once
// Sinusoidal oscillation about a mean pose: the forced motions of the
// oscillating-cylinder benchmark (Dütsch et al. 1998: x(t) = −A sin 2πft)
// and of planar-motion-mechanism tests (pure heave, pure pitch).
//
//   position  x(t) = x0 + a sin(2πf(t − t0) + φ)         (a: inertial amplitude vector)
//   attitude  q(t) = q0 ⊗ rot(e, Θ sin(2πf(t − t0) + φ_r)) (e: body axis, Θ: angle amplitude)

#include "bodies/PrescribedMotion.hpp"

namespace oversea {

/// What a harmonic motion oscillates and how.
struct HarmonicMotionSpec {
  BodyState mean;                      ///< mean position and attitude (its velocities ignored)
  Vec3 amplitude = Vec3::Zero();       ///< translation amplitude, inertial axes [m]
  Real frequency = 0;                  ///< f [Hz], > 0
  Real phase = 0;                      ///< φ of the translation [rad]
  Vec3 rotation_axis = Vec3::UnitY();  ///< e, body axes (unit after normalising)
  Real rotation_amplitude = 0;         ///< Θ [rad]
  Real rotation_phase = 0;             ///< φ_r [rad]
  Real start_time = 0;                 ///< t0 [s]
};

/// Position, attitude, body-axis velocity and acceleration of the
/// oscillation, mutually consistent (exact derivatives, with the coupling of
/// translation and rotation in body axes).
class HarmonicMotion : public PrescribedMotion {
 public:
  /// InputError for a non-positive or non-finite frequency, a zero rotation
  /// axis with a rotation amplitude, or non-finite values.
  explicit HarmonicMotion(const HarmonicMotionSpec& spec);
  BodyState state_at(Real time) const override;

 private:
  HarmonicMotionSpec m_spec;
};

}  // namespace oversea
