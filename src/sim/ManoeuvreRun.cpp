#include "sim/ManoeuvreRun.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <sstream>

#include "bodies/FlowAngles.hpp"
#include "bodies/RigidBodyEquations.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "sim/VtkWriter.hpp"

namespace oversea {
namespace {

constexpr Real degree = std::numbers::pi / 180;

/// What the figures are computed from, one entry a step (and the start).
struct Sample {
  Real time;
  Vec3 position;
  Real yaw_unwrapped, pitch, roll, speed, margin;
};

std::string history_header(const std::string& n) {
  std::ostringstream h;
  h << "time";
  // The CFD run's body columns first, then the fast mode's own.
  for (const char* q : {"x",
                        "y",
                        "z",
                        "vx",
                        "vy",
                        "vz",
                        "yaw_deg",
                        "pitch_deg",
                        "roll_deg",
                        "X",
                        "Y",
                        "Z",
                        "K",
                        "M",
                        "N",
                        "correctors",
                        "increment",
                        "u",
                        "v",
                        "w",
                        "p_deg_s",
                        "q_deg_s",
                        "r_deg_s",
                        "incidence_deg",
                        "orientation_deg",
                        "stern_planes_deg",
                        "rudder_deg",
                        "bow_planes_deg",
                        "commanded_speed",
                        "propeller_rps",
                        "K_propeller",
                        "mass",
                        "xG",
                        "yG",
                        "zG",
                        "dK_dPhi",
                        "roll_stability_margin",
                        "roll_stability_index_U_S",
                        "equilibrium_roll_deg"})
    h << ',' << n << '_' << q;
  h << '\n';
  return h.str();
}

/// Appends `x` (the shortest text that reads back exactly) and a separator:
/// with streams, formatting the history was a quarter of a step's cost, and
/// to_chars with a precision goes through printf in libstdc++.
void append(std::string& out, Real x, char separator = ',') {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, r.ptr);
  out.push_back(separator);
}

void write_row(std::string& rows, FastManoeuvre& fm, const CorrectorReport& report,
               const RollStabilityReport& r) {
  const BodyState& s = fm.state();
  const Real t = fm.time();
  const EulerAngles e = s.euler();
  const Vec3 vi = s.inertial_velocity();
  const Vec6 load = fm.load(t, s);
  const FlowAngles a = flow_angles(s.velocity);
  const ControlDeflections d = fm.deflections(t);
  const MassProperties& m = fm.body().integrator().mass_properties();
  const Real increment = std::max(report.position_increment, report.angle_increment);
  const Real columns[] = {t,
                          s.position.x(),
                          s.position.y(),
                          s.position.z(),
                          vi.x(),
                          vi.y(),
                          vi.z(),
                          e.yaw / degree,
                          e.pitch / degree,
                          e.roll / degree,
                          load(0),
                          load(1),
                          load(2),
                          load(3),
                          load(4),
                          load(5),
                          static_cast<Real>(report.iteration),
                          increment,
                          s.velocity(0),
                          s.velocity(1),
                          s.velocity(2),
                          s.velocity(3) / degree,
                          s.velocity(4) / degree,
                          s.velocity(5) / degree,
                          a.incidence / degree,
                          a.orientation / degree,
                          d.stern_planes / degree,
                          d.rudder / degree,
                          d.bow_planes / degree,
                          fm.commanded_speed(t),
                          fm.propeller_revolutions(t),
                          r.propeller_torque,
                          m.mass,
                          m.centre_of_gravity.x(),
                          m.centre_of_gravity.y(),
                          m.centre_of_gravity.z(),
                          r.dK_dPhi,
                          r.margin,
                          r.index,
                          r.equilibrium_roll / degree};
  for (std::size_t k = 0; k < std::size(columns); ++k)
    append(rows, columns[k], k + 1 < std::size(columns) ? ',' : '\n');
}

bool finite_state(const BodyState& s) {
  return s.position.allFinite() && s.velocity.allFinite() && s.attitude.coeffs().allFinite();
}

/// Time at which f crosses `level` between two samples (linear).
Real crossing(Real t0, Real f0, Real t1, Real f1, Real level) {
  return f1 == f0 ? t1 : t0 + (level - f0) / (f1 - f0) * (t1 - t0);
}

Json turning_figures(const std::vector<Sample>& samples, Real length) {
  Json j = Json::object();
  const Sample& s0 = samples.front();
  const Vec3 ahead(std::cos(s0.yaw_unwrapped), std::sin(s0.yaw_unwrapped), 0);
  const Vec3 side(-ahead.y(), ahead.x(), 0);
  auto at_turn = [&](Real angle, const char* key_a, const char* key_b) {
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const Real c0 = std::abs(samples[i - 1].yaw_unwrapped - s0.yaw_unwrapped);
      const Real c1 = std::abs(samples[i].yaw_unwrapped - s0.yaw_unwrapped);
      if (c0 < angle && c1 >= angle) {
        const Real f = (angle - c0) / (c1 - c0);
        const Vec3 p =
            samples[i - 1].position + f * (samples[i].position - samples[i - 1].position);
        const Vec3 d = p - s0.position;
        if (key_a)
          j[key_a] = d.dot(ahead);
        j[key_b] = std::abs(d.dot(side));
        return true;
      }
    }
    return false;
  };
  if (!at_turn(std::numbers::pi / 2, "advance_m", "transfer_m"))
    j["advance_m"] = nullptr;
  if (!at_turn(std::numbers::pi, nullptr, "tactical_diameter_m"))
    j["tactical_diameter_m"] = nullptr;
  // Steady turning circle: the last full turn's positions about their mean.
  const Real turned = std::abs(samples.back().yaw_unwrapped - s0.yaw_unwrapped);
  if (turned >= 4 * std::numbers::pi) {
    std::size_t first = samples.size() - 1;
    while (first > 0 && std::abs(samples.back().yaw_unwrapped - samples[first].yaw_unwrapped) <
                            2 * std::numbers::pi)
      --first;
    Vec3 centre = Vec3::Zero();
    for (std::size_t i = first; i < samples.size(); ++i)
      centre += samples[i].position;
    centre /= static_cast<Real>(samples.size() - first);
    Real radius = 0;
    for (std::size_t i = first; i < samples.size(); ++i)
      radius +=
          std::hypot(samples[i].position.x() - centre.x(), samples[i].position.y() - centre.y());
    radius /= static_cast<Real>(samples.size() - first);
    j["steady_turning_diameter_m"] = 2 * radius;
    j["steady_turning_diameter_per_length"] = 2 * radius / length;
  } else {
    j["steady_turning_diameter_m"] = nullptr;
  }
  if (j["tactical_diameter_m"].is_number())
    j["tactical_diameter_per_length"] = j["tactical_diameter_m"].number() / length;
  j["heading_change_deg"] = turned / degree;
  j["final_speed"] = samples.back().speed;
  j["final_roll_deg"] = samples.back().roll / degree;
  Real depth_excursion = 0;
  for (const Sample& s : samples)
    depth_excursion = std::max(depth_excursion, std::abs(s.position.z() - s0.position.z()));
  j["max_depth_excursion_m"] = depth_excursion;
  return j;
}

Json zig_zag_figures(const std::vector<Sample>& samples, const std::vector<Real>& switches,
                     const ManoeuvreCase& mc) {
  Json j = Json::object();
  const bool vertical = mc.options.subsystems.zig_zag_plane == ZigZagPlane::vertical;
  const Real switch_angle = mc.options.subsystems.zig_zag->switch_angle;
  const Real start = mc.options.subsystems.zig_zag->start_time;
  Real heading0 = samples.front().yaw_unwrapped;
  for (const Sample& s : samples)
    if (s.time <= start)
      heading0 = s.yaw_unwrapped;
  auto angle = [&](const Sample& s) { return vertical ? s.pitch : s.yaw_unwrapped - heading0; };
  // After the k-th reversal the angle keeps going its old way for a while:
  // the overshoot is how far beyond the switch angle it gets.
  Json overshoots = Json::array();
  for (std::size_t k = 0; k < switches.size(); ++k) {
    const Real end = k + 1 < switches.size() ? switches[k + 1] : samples.back().time;
    Real extreme = 0;
    for (const Sample& s : samples)
      if (s.time >= switches[k] && s.time <= end)
        extreme = std::max(extreme, std::abs(angle(s)));
    if (k + 1 < switches.size())
      overshoots.push_back((extreme - switch_angle) / degree);
  }
  j["switch_times_s"] = Json::array();
  for (Real t : switches)
    j["switch_times_s"].push_back(t);
  j["overshoots_deg"] = overshoots;
  const Json::Array& o = overshoots.array_items();
  j["first_overshoot_deg"] = o.size() > 0 ? o[0] : Json(nullptr);
  j["second_overshoot_deg"] = o.size() > 1 ? o[1] : Json(nullptr);
  j["period_s"] = switches.size() > 2 ? Json(switches[2] - switches[0]) : Json(nullptr);
  Real depth_excursion = 0;
  for (const Sample& s : samples)
    depth_excursion =
        std::max(depth_excursion, std::abs(s.position.z() - samples.front().position.z()));
  j["max_depth_excursion_m"] = depth_excursion;
  return j;
}

BodyState with_equilibrium_roll(const ManoeuvreCase& mc, Log& log) {
  // 5.5 depends on the roll only through the flow angles: two passes settle it.
  BodyState s = mc.initial;
  for (int pass = 0; pass < 3; ++pass) {
    const FastManoeuvre probe(mc.options, 0, s);
    const Real roll = probe.roll_stability().equilibrium_roll;
    if (!std::isfinite(roll)) {
      throw InputError(
          "initial.roll: equilibrium: the boat has no stable roll equilibrium at "
          "the initial state (B·BG·cos θ does not exceed the hydrodynamic "
          "rolling derivative)");
    }
    EulerAngles e = s.euler();
    e.roll = roll;
    s.attitude = quaternion_from_euler(e);
  }
  log.info("manoeuvre: initial roll at equilibrium (seed 5.5): " +
           std::to_string(s.euler().roll / degree) + " deg");
  return s;
}

}  // namespace

Json run_manoeuvre(const ManoeuvreCase& mc, const OutputDirectory& out, bool write_vtk, Log& log) {
  const BodyState initial =
      mc.initial_roll_at_equilibrium ? with_equilibrium_roll(mc, log) : mc.initial;
  FastManoeuvre fm(mc.options, 0, initial);
  const std::string& name = mc.options.name;
  log.info("manoeuvre: '" + name + "' in fast mode (coefficient hydrodynamics), " +
           mc.options.integrator.corrector + " corrector, dt " + std::to_string(mc.dt) + " s, " +
           std::to_string(mc.steps) + " steps");
  const std::string header = history_header(name);
  std::string rows;
  rows.reserve(static_cast<std::size_t>(mc.steps + 1) * 640);
  RollStabilityReport stability = fm.roll_stability();
  write_row(rows, fm, CorrectorReport{}, stability);
  std::vector<Sample> samples;
  Real yaw_unwrapped = initial.euler().yaw;
  auto sample = [&] {
    const BodyState& s = fm.state();
    const EulerAngles e = s.euler();
    if (!samples.empty())
      yaw_unwrapped += std::remainder(e.yaw - samples.back().yaw_unwrapped, 2 * std::numbers::pi);
    samples.push_back({fm.time(), s.position, yaw_unwrapped, e.pitch, e.roll,
                       s.velocity.head<3>().norm(), stability.margin});
  };
  sample();

  Json figures = Json::object();
  Real time_to_surface = std::numeric_limits<Real>::quiet_NaN(), emergence_roll = time_to_surface,
       instability_time = time_to_surface;
  Real max_pitch = 0, max_roll = 0, min_index = std::numeric_limits<Real>::infinity();
  int corrector_total = 0, unconverged = 0, steps_done = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int step = 1; step <= mc.steps; ++step) {
    CorrectorReport report;
    std::string failure;
    try {
      report = fm.step(mc.dt);
      if (!finite_state(fm.state()))
        failure = "the state is no longer finite";
    } catch (const NumericalError& e) {
      failure = e.what();
    }
    if (!failure.empty()) {
      write_file_atomically(out.root() / "history.csv", header + rows);
      std::ostringstream msg;
      msg << "manoeuvre: step " << step << " (t = " << step * mc.dt << " s) of '" << name
          << "' failed: " << failure << " (the " << mc.options.integrator.corrector
          << " corrector diverged?); history.csv holds the steps up to the last good one";
      throw NumericalError(msg.str());
    }
    ++steps_done;
    corrector_total += report.iteration;
    unconverged += report.converged ? 0 : 1;
    stability = fm.roll_stability();
    write_row(rows, fm, report, stability);
    const Sample previous = samples.back();
    sample();
    const Sample& now = samples.back();
    max_pitch = std::max(max_pitch, std::abs(now.pitch));
    max_roll = std::max(max_roll, std::abs(now.roll));
    min_index = std::min(min_index, stability.index);
    if (std::isnan(instability_time) && previous.margin > 0 && now.margin <= 0)
      instability_time = crossing(previous.time, previous.margin, now.time, now.margin, 0);
    if (mc.kind == ManoeuvreKind::rising && now.position.z() <= mc.emergence_depth) {
      time_to_surface = crossing(previous.time, previous.position.z(), now.time, now.position.z(),
                                 mc.emergence_depth);
      const Real f = (time_to_surface - previous.time) / (now.time - previous.time);
      emergence_roll = previous.roll + f * (now.roll - previous.roll);
      log.info("manoeuvre: surfaced (depth " + std::to_string(mc.emergence_depth) +
               " m) at t = " + std::to_string(time_to_surface) + " s with roll " +
               std::to_string(emergence_roll / degree) + " deg");
      break;
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically(out.root() / "history.csv", header + rows);
  if (write_vtk) {
    std::vector<Vec3> path;
    std::vector<int> step_index;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      path.push_back(samples[i].position);
      step_index.push_back(static_cast<int>(i));
    }
    write_points_vtp(out.vtk() / "trajectory.vtp", path, {{"step", step_index}});
  }

  const BodyState& s = fm.state();
  const EulerAngles e = s.euler();
  figures["type"] = mc.kind == ManoeuvreKind::rising           ? "rising"
                    : mc.kind == ManoeuvreKind::turning_circle ? "turning-circle"
                    : mc.kind == ManoeuvreKind::zig_zag        ? "zig-zag"
                                                               : "free";
  figures["steps"] = steps_done;
  figures["dt"] = mc.dt;
  figures["simulated_time_s"] = fm.time();
  figures["loop_wall_time_s"] = wall;
  figures["real_time_factor"] = wall > 0 ? fm.time() / wall : Json(nullptr);
  figures["correctors_per_step"] =
      steps_done ? static_cast<Real>(corrector_total) / steps_done : 0.0;
  figures["unconverged_steps"] = unconverged;
  figures["final_depth_m"] = s.position.z();
  figures["final_speed"] = s.velocity.head<3>().norm();
  figures["final_pitch_deg"] = e.pitch / degree;
  figures["final_roll_deg"] = e.roll / degree;
  figures["max_abs_pitch_deg"] = max_pitch / degree;
  figures["max_abs_roll_deg"] = max_roll / degree;
  figures["min_roll_stability_index"] = std::isfinite(min_index) ? Json(min_index) : Json(nullptr);
  figures["instability_time_s"] =
      std::isnan(instability_time) ? Json(nullptr) : Json(instability_time);
  if (mc.kind == ManoeuvreKind::rising) {
    figures["emergence_depth_m"] = mc.emergence_depth;
    figures["surfaced"] = !std::isnan(time_to_surface);
    figures["time_to_surface_s"] =
        std::isnan(time_to_surface) ? Json(nullptr) : Json(time_to_surface);
    figures["emergence_roll_deg"] =
        std::isnan(emergence_roll) ? Json(nullptr) : Json(emergence_roll / degree);
    if (std::isnan(time_to_surface)) {
      log.warn("manoeuvre: the boat did not reach the surface in " + std::to_string(fm.time()) +
               " s (final depth " + std::to_string(s.position.z()) + " m)");
    }
  } else if (mc.kind == ManoeuvreKind::turning_circle) {
    figures["turning_circle"] = turning_figures(samples, mc.options.hydrodynamics.length);
  } else if (mc.kind == ManoeuvreKind::zig_zag) {
    figures["zig_zag"] = zig_zag_figures(samples, fm.zig_zag_switch_times(), mc);
  }
  log.info("manoeuvre: " + std::to_string(steps_done) + " steps, " + std::to_string(fm.time()) +
           " s simulated in " + std::to_string(wall) + " s (" +
           std::to_string(wall > 0 ? fm.time() / wall : 0.0) + "x real time)");
  return figures;
}

}  // namespace oversea
