#pragma once
// An actuator driven open loop by a command schedule (the seed's Table 5.1
// runs): its response as a pure function of time.

#include <vector>

#include "bodies/Actuator.hpp"
#include "bodies/CommandSchedule.hpp"

namespace oversea {

class BinaryWriter;
class BinaryReader;

/// Response of an Actuator to every tag of a CommandSchedule from
/// `start_time` on. The actuator starts at rest at the schedule's value just
/// before `start_time`; each tag at or after it is a command issued at its
/// time. Because the whole command history is known, the response can be
/// evaluated at any time ≥ start_time in any order (Runge–Kutta stages,
/// corrector iterates, a restarted step) with the same result.
class ActuatedCommand {
 public:
  /// InputError from the actuator's options.
  ActuatedCommand(const ActuatorOptions& actuator, const CommandSchedule& schedule,
                  Real start_time = 0);
  /// A command issued at `time` (not before the last one; InputError
  /// otherwise), e.g. by an autopilot sampling once a step: the response
  /// hands over smoothly from its state at `time`. A command equal to the
  /// one in force adds nothing.
  void command(Real time, Real value);
  /// The value last commanded.
  Real target() const { return m_phases.back().target(); }
  /// δ at `time` (InputError before start_time).
  Real value(Real time) const;
  /// dδ/dt at `time`.
  Real rate(Real time) const;

  /// Writes the commands issued so far (for a restart: an autopilot's are
  /// not in the schedule).
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote, on an object built from the
  /// same actuator options.
  void read_checkpoint(BinaryReader& in);

 private:
  const Actuator& at(Real time) const;
  Real m_start_time;
  std::vector<Real> m_times;       // command times, ascending (first = start_time)
  std::vector<Actuator> m_phases;  // the actuator just after each command
};

}  // namespace oversea
