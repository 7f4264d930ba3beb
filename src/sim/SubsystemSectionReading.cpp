#include "sim/SubsystemSectionReading.hpp"

#include <numbers>

#include "core/Error.hpp"
#include "sim/BodySectionReading.hpp"

namespace oversea {
namespace {

constexpr Real degree = std::numbers::pi / 180;

ControlSurfaceOptions read_control_surfaces(const CaseSection& c, Real length, Real density) {
  ControlSurfaceOptions o;
  o.length = length;
  o.density = density;
  o.Z_deltas = c.optional<double>("Z_deltas", 0.0);
  o.M_deltas = c.optional<double>("M_deltas", 0.0);
  o.Y_deltar = c.optional<double>("Y_deltar", 0.0);
  o.N_deltar = c.optional<double>("N_deltar", 0.0);
  o.Z_deltab = c.optional<double>("Z_deltab", 0.0);
  o.M_deltab = c.optional<double>("M_deltab", 0.0);
  o.X_deltas_deltas = c.optional<double>("X_deltas_deltas", 0.0);
  o.X_deltar_deltar = c.optional<double>("X_deltar_deltar", 0.0);
  o.X_deltab_deltab = c.optional<double>("X_deltab_deltab", 0.0);
  o.stern_plane_limit = degree * c.optional<double>("stern_plane_limit", 30.0);
  o.rudder_limit = degree * c.optional<double>("rudder_limit", 30.0);
  o.bow_plane_limit = degree * c.optional<double>("bow_plane_limit", 30.0);
  o.stall_angle = degree * c.optional<double>("stall_angle", 30.0);
  c.finish();
  validated(c, [&] { o.validate(); });
  return o;
}

PropellerOptions read_propeller(const CaseSection& p, Real density) {
  PropellerOptions o;
  o.density = density;
  o.diameter = p.required<double>("diameter", Range::positive());
  o.thrust_coefficients = p.required<std::vector<double>>("thrust_coefficients");
  o.torque_coefficients = p.required<std::vector<double>>("torque_coefficients");
  o.thrust_deduction_factor =
      p.optional<double>("thrust_deduction_factor", o.thrust_deduction_factor);
  o.wake_fraction = p.optional<double>("wake_fraction", o.wake_fraction);
  o.wake_decay = p.optional<double>("wake_decay", o.wake_decay);
  o.wake_exponent = p.optional<double>("wake_exponent", o.wake_exponent);
  if (p.has("max_advance_ratio"))
    o.max_advance_ratio = p.required<double>("max_advance_ratio", Range::positive());
  const bool given = p.has("self_propulsion_advance_ratio");
  const auto resistance = p.optional_section("self_propulsion_resistance");
  if (given == resistance.has_value()) {
    throw InputError(p.where() + ": " + p.path() +
                     ": give one of self_propulsion_advance_ratio (J_bs) or "
                     "self_propulsion_resistance: {force, speed} (J_bs from the thrust that "
                     "balances it)");
  }
  if (given) {
    o.self_propulsion_advance_ratio =
        p.required<double>("self_propulsion_advance_ratio", Range::positive());
  }
  p.finish();
  validated(p, [&] { o.validate(); });
  if (resistance) {
    const Real force = resistance->required<double>("force", Range::positive());
    const Real speed = resistance->required<double>("speed", Range::positive());
    resistance->finish();
    validated(*resistance, [&] {
      o.self_propulsion_advance_ratio = Propeller::self_propulsion_advance_ratio(o, force, speed);
    });
  }
  return o;
}

/// Plane actuators in degrees; the speed actuator in m/s.
ActuatorOptions read_actuator(const std::optional<CaseSection>& actuators, const std::string& key,
                              bool angle) {
  ActuatorOptions o;
  const Real unit = angle ? degree : 1.0;
  if (!angle) {
    o.lower_limit = 0;
    o.upper_limit = 20;
  }
  if (auto a = actuators ? actuators->optional_section(key) : std::nullopt) {
    o.natural_frequency = a->required<double>("natural_frequency", Range::positive());
    o.damping_ratio = a->optional<double>("damping_ratio", o.damping_ratio);
    o.rate_limit = unit * a->required<double>("rate_limit", Range::positive());
    o.lower_limit = unit * a->optional<double>("lower_limit", o.lower_limit / unit);
    o.upper_limit = unit * a->optional<double>("upper_limit", o.upper_limit / unit);
    a->finish();
    validated(*a, [&] { o.validate(); });
  } else {
    // A channel without its actuator follows its commands almost at once.
    o = SubmarineSubsystemsOptions::prompt_actuator(o.lower_limit, o.upper_limit);
  }
  return o;
}

/// `key: [{time, value}, ...]` of `commands`, in `unit` per file unit; the
/// value before the first tag from `initial.key` (else `fallback`).
CommandSchedule read_schedule(const CaseSection& commands,
                              const std::optional<CaseSection>& initial, const std::string& key,
                              Real unit, Real fallback) {
  const Real before = initial ? unit * initial->optional<double>(key, fallback / unit) : fallback;
  std::vector<CommandTag> tags;
  for (const CaseSection& t : commands.optional_sections(key)) {
    tags.push_back({t.required<double>("time"), unit * t.required<double>("value")});
    t.finish();
  }
  try {
    return CommandSchedule(before, tags);
  } catch (const InputError& e) {
    throw InputError(commands.where(key) + ": " + commands.path() + "." + key + ": " + e.what());
  }
}

PidGains read_gains(const CaseSection& autopilot, const std::string& key) {
  PidGains g;
  if (auto s = autopilot.optional_section(key)) {
    g.proportional = s->optional<double>("proportional", 0.0);
    g.integral = s->optional<double>("integral", 0.0);
    g.derivative = s->optional<double>("derivative", 0.0);
    s->finish();
  }
  return g;
}

void read_autopilot(const CaseSection& a, SubmarineSubsystemsOptions& o) {
  AutopilotOptions p;
  // Depth keeping: m of depth error → rad of pitch; pitch and heading
  // loops: rad → rad of plane. The gains are nondimensional per rad except
  // the depth loop's, which the file gives in degrees of pitch per metre.
  p.depth = read_gains(a, "depth");
  p.depth.proportional *= degree;
  p.depth.integral *= degree;
  p.depth.derivative *= degree;
  p.pitch = read_gains(a, "pitch");
  p.heading = read_gains(a, "heading");
  p.max_pitch_command = degree * a.optional<double>("max_pitch_command", 20.0, Range::positive());
  p.stern_plane_limit = degree * a.optional<double>("stern_plane_limit", 30.0, Range::positive());
  p.rudder_limit = degree * a.optional<double>("rudder_limit", 30.0, Range::positive());
  p.stern_plane_sign = a.optional<double>("stern_plane_sign", -1.0);
  p.rudder_sign = a.optional<double>("rudder_sign", -1.0);
  p.reaction_delay = a.optional<double>("reaction_delay", 0.0, Range::non_negative());
  for (const CaseSection& order : a.optional_sections("orders")) {
    AutopilotOrder r;
    r.time = order.required<double>("time");
    const bool depth = order.has("depth"), pitch = order.has("pitch"),
               heading = order.has("heading"), speed = order.has("speed");
    if (depth + pitch + heading + speed != 1) {
      throw InputError(order.where() + ": " + order.path() +
                       ": an order keeps one of depth [m], pitch [deg] or heading [deg], or "
                       "sets speed [m/s]");
    }
    if (depth) {
      r.kind = AutopilotOrder::Kind::depth;
      r.value = order.required<double>("depth");
    } else if (pitch) {
      r.kind = AutopilotOrder::Kind::pitch;
      r.value = degree * order.required<double>("pitch");
    } else if (heading) {
      r.kind = AutopilotOrder::Kind::heading;
      r.value = degree * order.required<double>("heading");
    } else {
      r.kind = AutopilotOrder::Kind::speed;
      r.value = order.required<double>("speed", Range::non_negative());
    }
    order.finish();
    o.autopilot_orders.push_back(r);
  }
  a.finish();
  validated(a, [&] { p.validate(); });
  o.autopilot = p;
}

BallastTanksOptions read_ballast(const CaseSection& ballast, const MassProperties& dry) {
  BallastTanksOptions b;
  b.dry = dry;
  for (const CaseSection& t : ballast.sections("tanks")) {
    BallastTank tank;
    tank.volume = t.required<double>("volume", Range::positive());
    tank.centroid = t.required<Vec3>("centroid");
    tank.height = t.required<double>("height", Range::positive());
    tank.initial_fill = t.optional<double>("fill", 1.0, Range::between(0.0, 1.0));
    t.finish();
    b.tanks.push_back(tank);
  }
  b.reservoir_air_mass = ballast.required<double>("reservoir_air_mass", Range::non_negative());
  b.blowing_constant = ballast.required<double>("blowing_constant", Range::positive());
  if (ballast.has("blow_start_time"))
    b.blow_start_time = ballast.required<double>("blow_start_time");
  b.air_temperature =
      ballast.optional<double>("air_temperature", b.air_temperature, Range::positive());
  ballast.finish();
  validated(ballast, [&] { b.validate(); });
  return b;
}

ZigZagOptions read_zig_zag(const CaseSection& z, ZigZagPlane& plane) {
  plane = z.choice("plane", {"vertical", "horizontal"}, "vertical") == "vertical"
              ? ZigZagPlane::vertical
              : ZigZagPlane::horizontal;
  ZigZagOptions zz;
  zz.deflection = degree * z.required<double>("deflection", Range::positive());
  zz.switch_angle = degree * z.required<double>("switch_angle", Range::positive());
  zz.start_time = z.optional<double>("start_time", 0.0);
  zz.plane_sign = z.optional<double>("plane_sign", -1.0);
  z.finish();
  validated(z, [&] { zz.validate(); });
  return zz;
}

}  // namespace

SubmarineSubsystemsOptions read_subsystems(const CaseSection& components,
                                           const std::optional<CaseSection>& commands,
                                           const std::optional<CaseSection>& autopilot,
                                           const std::optional<CaseSection>& zig_zag, Real length,
                                           Real density, const MassProperties& mass,
                                           Real initial_speed) {
  SubmarineSubsystemsOptions o;
  o.mass = mass;
  if (auto c = components.optional_section("control_surfaces"))
    o.control_surfaces = read_control_surfaces(*c, length, density);
  if (auto p = components.optional_section("propeller"))
    o.propeller = read_propeller(*p, density);
  if (auto b = components.optional_section("ballast"))
    o.ballast = read_ballast(*b, mass);
  const auto actuators = components.optional_section("actuators");
  o.stern_plane_actuator = read_actuator(actuators, "stern_planes", true);
  o.rudder_actuator = read_actuator(actuators, "rudder", true);
  o.bow_plane_actuator = read_actuator(actuators, "bow_planes", true);
  o.speed_actuator = read_actuator(actuators, "speed", false);
  if (actuators)
    actuators->finish();
  if (commands) {
    const auto before = commands->optional_section("initial");
    o.stern_planes = read_schedule(*commands, before, "stern_planes", degree, 0);
    o.rudder = read_schedule(*commands, before, "rudder", degree, 0);
    o.bow_planes = read_schedule(*commands, before, "bow_planes", degree, 0);
    o.commanded_speed = read_schedule(*commands, before, "speed", 1.0, initial_speed);
    if (before)
      before->finish();
    commands->finish();
  } else {
    o.commanded_speed = CommandSchedule(initial_speed);
  }
  if (autopilot)
    read_autopilot(*autopilot, o);
  if (zig_zag)
    o.zig_zag = read_zig_zag(*zig_zag, o.zig_zag_plane);
  return o;
}

}  // namespace oversea
