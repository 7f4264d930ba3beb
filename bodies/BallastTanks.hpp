#pragma once
// Main ballast tanks blown from an air reservoir (seed appendix A.3, Watt's
// model, eqs A.9–A.11), and the mass properties of the body as water leaves.

#include <limits>
#include <vector>

#include "bodies/MassProperties.hpp"

namespace oversea {

class BinaryWriter;
class BinaryReader;

/// One main ballast tank, in body axes from the body origin. The tank is
/// taken as prismatic in z: the water left in it fills its lower part, so its
/// centroid drops as it empties (this is what shifts the CG in z).
struct BallastTank {
  Real volume = 0;               ///< V_Ti [m³]
  Vec3 centroid = Vec3::Zero();  ///< centroid of the whole tank [m]
  Real height = 0;               ///< vertical extent [m] (the seed: 0.9 d, top at −0.45 d)
  Real initial_fill = 1;         ///< water fraction of the volume before blowing, in [0, 1]
};

/// Ballast system: tanks sharing one reservoir, the dry body and the sea.
struct BallastTanksOptions {
  /// Mass properties of the body WITHOUT the water of these tanks (hull,
  /// equipment, trim water), about the body origin; its volume, CB, ρ and g
  /// are those of the whole body and pass through unchanged.
  MassProperties dry;
  std::vector<BallastTank> tanks;
  Real reservoir_air_mass = 0;  ///< m_r0, air in the bottles when blowing starts [kg]
  Real blowing_constant = 0;  ///< C [1/s]: air delivered ∝ 1 − e^{−C(t − t0)} (seed C2 = −C)
  Real air_temperature = 283.15;       ///< T in the tanks [K]
  Real gas_constant = 287.05;          ///< R of air [J/(kg K)]
  Real atmospheric_pressure = 101325;  ///< p_at [Pa]
  /// t0 [s]; +∞: not blown unless start_blowing() is called.
  Real blow_start_time = std::numeric_limits<Real>::infinity();

  /// InputError naming the option (and the tank index) unless the dry body
  /// is valid, there is at least one tank with V > 0, height > 0, finite
  /// centroid and fill in [0, 1], m_r0 ≥ 0, C > 0, T, R > 0, p_at ≥ 0.
  void validate() const;
};

/// Water left in the tanks and the body's mass properties.
///
/// Air volume of tank i (A.9–A.11, with the tank's own top depth and height
/// in place of the seed's 0.45 d and 0.9 d, which they reduce to):
///   V_ai / V_Ti = A1 + √(A1² + A2),
///   A1 = −(p_at + ρ g z_top,i) / (2 ρ g h_i cos θ),   z_top,i = z0 − x_i sin θ + (z_i − h_i/2) cos
///   θ, A2 = m_r0 R T (1 − e^{−C(t − t0)}) / (ρ g h_i V_T cos θ),
/// the root of the ideal-gas balance (p at the water surface)·V_a = m R T
/// with the air delivered so far shared among the tanks in proportion to
/// their volumes (V_T = Σ V_Ti). Water left: V_Ti·min(fill_i, 1 − V_ai/V_Ti),
/// never below empty (excess air spills from the flood holes). A partly
/// filled tank thus loses water only once the blown air exceeds its initial
/// air space (its initial air is not counted in the balance: approximation).
/// cos θ is floored at 0.05 (the model is for |θ| well below 90°).
///
/// The water is a point mass at the centroid of the water left, added to the
/// dry inertia by the parallel-axis term (its own inertia about that centroid
/// is neglected: free-surface water does not roll with the hull). The mass of
/// the air is neglected. dm/dt terms are not in the equations (seed ch. 2.1).
///
/// Depth and pitch come from the body's state, which the integrator knows but
/// a MassSchedule (time → properties) does not: the driver calls update() at
/// each accepted step with depth, pitch and their rates, and schedule()
/// extrapolates them linearly to the requested time, so the mass used for a
/// new step is O(Δt²) accurate, like the BDF2 step itself.
class BallastTanks {
 public:
  /// Validates `options` (InputError).
  explicit BallastTanks(const BallastTanksOptions& options);

  /// Starts blowing at `time` [s] (replaces blow_start_time).
  void start_blowing(Real time);
  /// Records the body's depth z0 of the origin [m, positive down], pitch θ
  /// [rad] and their rates at `time` (from an accepted state).
  void update(Real time, Real depth, Real depth_rate, Real pitch, Real pitch_rate);
  /// update() from a state: z0 and ż0 (inertial), θ and θ̇ (from 2.2e).
  void update(Real time, const Vec3& position, const Vec3& inertial_velocity, Real pitch,
              Real pitch_rate);

  /// Air fraction V_ai/V_Ti of tank `i` in [0, 1] at `time`, depth, pitch.
  Real air_fraction(std::size_t i, Real time, Real depth, Real pitch) const;
  /// Water mass of tank `i` [kg].
  Real water_mass(std::size_t i, Real time, Real depth, Real pitch) const;
  /// Mass properties of the body with the water left at `time`, `depth`, `pitch`.
  MassProperties mass_properties(Real time, Real depth, Real pitch) const;
  /// Mass properties at `time` with depth and pitch extrapolated from the last update().
  MassProperties mass_properties(Real time) const;
  /// A MassSchedule reading this object (mass_properties(time)). It refers
  /// to *this: the BallastTanks must outlive the integrator using it.
  MassSchedule schedule() const;
  /// Air mass delivered to the tanks by `time` [kg].
  Real delivered_air(Real time) const;
  /// The options in use.
  const BallastTanksOptions& options() const { return m_options; }

  /// Writes the last update()'s depth, pitch and rates (the air delivered
  /// follows from the time).
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote.
  void read_checkpoint(BinaryReader& in);

 private:
  BallastTanksOptions m_options;
  Real m_total_volume = 0;
  Real m_time = 0, m_depth = 0, m_depth_rate = 0, m_pitch = 0, m_pitch_rate = 0;
};

}  // namespace oversea
