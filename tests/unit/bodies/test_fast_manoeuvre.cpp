// The seed's integrator tests on its coefficient-based rising manoeuvre
// (ch. 5.2), here with the SUBOFF coefficients scaled to the study's 70 m,
// 3000 t submarine: BDF2 with Newton against a Runge–Kutta reference of the
// same model (second order, 4 significant digits at Δt = 0.0125 s), Newton
// converging with the Jacobian halved or doubled, and the relaxed fixed point
// converging with γ = 0.5, 0.25 and diverging with 0.75 at a large step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "BodyTestSupport.hpp"
#include "bodies/FastManoeuvre.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real deg = std::numbers::pi / 180;
constexpr Real length = 70, rho = 1025;

// Rising run S1 (Table 5.1): from 100 m at 3 m/s, level; at t = 0 blow all
// four tanks, δs −20° (then −1° at 17 s, 3° at 38 s), u_c 3 → 6 m/s.
// SUBOFF vertical-plane coefficients (Roddy 1990); the horizontal plane
// mirrored from them except Roddy's measured Y'_v, N'_v; ESTIMATES marked.
FastManoeuvreOptions rising_s1() {
  FastManoeuvreOptions o;
  CoefficientHydrodynamicsOptions& h = o.hydrodynamics;
  h.length = length;
  h.coefficients = {{"Z_w", -0.01391},     {"M_w", 0.010324},     {"Z_q", -0.007545},
                    {"M_q", -0.003702},    {"Z_wdot", -0.014529}, {"M_wdot", -0.000561},
                    {"Z_qdot", -0.000633}, {"M_qdot", -0.00086},  {"Y_v", -0.027834},
                    {"N_v", -0.013648}};
  h.coefficients = with_mirrored_horizontal_plane(h.coefficients);
  h.coefficients["Y_vdot"] = -0.0193;  // ESTIMATE: Y_v̇/m ≈ −1.13 with the sail (appendix B)
  h.coefficients["K_v"] = -0.000697;   // Roddy hull + sail (Config 4)
  h.coefficients["K_pdot"] = -1e-5;    // ESTIMATE
  h.coefficients["K_p"] = -1e-4;       // ESTIMATE
  h.coefficients["X_udot"] = -0.0005;  // ESTIMATE (Lamb k1 m')
  h.coefficients["X_uu"] = -0.00277;   // ESTIMATE: 250 kN at 6 m/s
  h.coefficients["Z_w|w|"] = -0.05;    // ESTIMATE (cross-flow drag)
  h.coefficients["M_w|w|"] = -0.01;    // ESTIMATE: fins aft, the cross-flow moment restores
  h.coefficients["Y_v|v|"] = -0.05;    // ESTIMATE
  h.coefficients["N_v|v|"] = 0.01;     // ESTIMATE: mirror of M_w|w|

  ControlSurfaceOptions& c = o.subsystems.control_surfaces.emplace();
  c.length = length;
  c.Z_deltas = -0.005603;                          // Roddy
  c.M_deltas = -0.002409;                          // Roddy
  c.Y_deltar = 0.01241;                            // illustrative
  c.N_deltar = -0.00624;                           // illustrative
  c.X_deltas_deltas = c.X_deltar_deltar = -0.002;  // illustrative

  PropellerOptions& p = o.subsystems.propeller.emplace();
  p.diameter = 5;
  p.thrust_coefficients = {0.60, -0.35, -0.05};  // illustrative
  p.torque_coefficients = {0.11, -0.05, -0.01};
  const Real resistance = 0.00277 * 0.5 * rho * length * length * 36;
  p.self_propulsion_advance_ratio = Propeller::self_propulsion_advance_ratio(p, resistance, 6);

  BallastTanksOptions& b = o.subsystems.ballast.emplace();
  for (const auto& [volume, x] :
       {std::pair{90.0, 25.0}, {90.0, 20.0}, {60.0, -20.0}, {60.0, -25.0}})
    b.tanks.push_back({volume, Vec3(x, 0, 0), 7.2, 1.0});
  b.dry.mass = 2.7e6;
  const Real water = rho * 300, water_x = rho * (90 * 45.0 - 60 * 45.0) / water;
  b.dry.centre_of_gravity = Vec3(-water * water_x / b.dry.mass, 0, 0.3);  // trimmed in pitch
  const Vec3& g = b.dry.centre_of_gravity;
  b.dry.inertia = Vec3(3.0e7, 9.0e8, 9.0e8).asDiagonal();
  b.dry.inertia += b.dry.mass * (g.squaredNorm() * Mat3::Identity() - g * g.transpose());
  b.dry.volume = (b.dry.mass + water) / rho;  // neutrally buoyant flooded
  b.reservoir_air_mass = 1500;
  b.blowing_constant = 0.1;
  b.blow_start_time = 0;

  o.subsystems.stern_plane_actuator = {2.0, 0.7, 5 * deg, -30 * deg, 30 * deg};
  o.subsystems.rudder_actuator = o.subsystems.stern_plane_actuator;
  o.subsystems.bow_plane_actuator = o.subsystems.stern_plane_actuator;
  o.subsystems.speed_actuator = {0.3, 0.9, 0.1, 0, 10};
  o.subsystems.stern_planes = CommandSchedule(0, {{0, -20 * deg}, {17, -1 * deg}, {38, 3 * deg}});
  o.subsystems.commanded_speed = CommandSchedule(3, {{0, 6}});
  return o;
}

BodyState initial_state() {
  BodyState s;
  s.position = Vec3(0, 0, 100);
  s.velocity(0) = 3;
  return s;
}

struct Final {
  Real roll, p, pitch, depth;
};

Final of(const BodyState& s) {
  return {s.euler().roll, s.velocity(3), s.euler().pitch, s.position.z()};
}

Final bdf2(Real dt, Real t_end, const std::string& corrector = "newton") {
  FastManoeuvreOptions o = rising_s1();
  o.integrator = test::tight_options(corrector);
  o.integrator.position_tolerance = 1e-9 * length;
  o.integrator.angle_tolerance = o.integrator.angular_rate_tolerance = 1e-11;
  o.integrator.velocity_tolerance = 1e-10;
  FastManoeuvre sub(o, 0, initial_state());
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int i = 0; i < n; ++i)
    sub.step(dt);
  return of(sub.state());
}

Final rk4(Real dt, Real t_end, Real* max_p = nullptr) {
  const FastManoeuvre sub(rising_s1(), 0, initial_state());
  Vec13 y = pack_state(initial_state());
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int i = 0; i < n; ++i) {
    const Real t = i * dt;
    const Vec13 k1 = sub.state_rate(t, y);
    const Vec13 k2 = sub.state_rate(t + dt / 2, y + dt / 2 * k1);
    const Vec13 k3 = sub.state_rate(t + dt / 2, y + dt / 2 * k2);
    const Vec13 k4 = sub.state_rate(t + dt, y + dt * k3);
    y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (max_p)
      *max_p = std::max(*max_p, std::abs(y(3)));
  }
  return of(unpack_state(y, Vec6::Zero()));
}

// Not a verification (the coefficients are partly estimates): a record of
// what this model does with the S1 commands, so a change of behaviour shows.
TEST(FastManoeuvre, RisingRunRecord) {
  FastManoeuvre sub(rising_s1(), 0, initial_state());
  Real peak_pitch = 0, worst_roll = 0, emptied_at = INFINITY;
  for (int i = 0; i < 420; ++i) {
    sub.step(0.1);
    const BodyState& s = sub.state();
    const EulerAngles e = s.euler();
    peak_pitch = std::max(peak_pitch, e.pitch);
    worst_roll = std::max(worst_roll, std::abs(e.roll));
    if (sub.body().integrator().mass_properties().mass == rising_s1().subsystems.ballast->dry.mass)
      emptied_at = std::min(emptied_at, sub.time());
    if ((i + 1) % 40 == 0)
      std::printf(
          "t %4.1f depth %6.2f u %5.2f w %6.3f pitch %6.2f roll %6.3f deg, ds %6.2f deg, "
          "u_c %4.2f, mass %.0f kg\n",
          sub.time(), s.position.z(), s.velocity(0), s.velocity(2), e.pitch / deg, e.roll / deg,
          sub.deflections(sub.time()).stern_planes / deg, sub.commanded_speed(sub.time()),
          sub.body().integrator().mass_properties().mass);
  }
  std::printf("peak pitch %.2f deg, worst roll %.2f deg, tanks empty at %.1f s\n", peak_pitch / deg,
              worst_roll / deg, emptied_at);
  EXPECT_LT(sub.state().position.z(), 10);  // near the surface after 42 s
  EXPECT_GT(peak_pitch, 8 * deg);           // bow up (S9-like ≈10°; see the report)
  EXPECT_LT(peak_pitch, 13 * deg);
  EXPECT_LT(worst_roll, 2 * deg);  // propeller-torque heel only
  EXPECT_GT(emptied_at, 35.0);
  EXPECT_LT(emptied_at, 41.0);
  EXPECT_GT(sub.state().velocity(0), 5.5);  // speeding up to u_c = 6 m/s
}

TEST(FastManoeuvre, Bdf2NewtonIsSecondOrderAndMatchesRungeKutta) {
  const Real t_end = 40;
  Real max_p = 0;
  const Final ref = rk4(0.003125, t_end, &max_p);
  const Final ref2 = rk4(0.00625, t_end);
  std::printf("RK4 reference: roll %.10e p %.10e pitch %.10e depth %.10e (RK4 self-check %.1e)\n",
              ref.roll, ref.p, ref.pitch, ref.depth, std::abs(ref.roll - ref2.roll));
  EXPECT_LT(std::abs(ref.roll - ref2.roll), 1e-9);  // the reference is converged
  std::vector<Real> roll_err, p_err, depth_err;
  Final finest{};
  for (Real dt : {0.2, 0.1, 0.05, 0.025, 0.0125}) {
    const Final f = bdf2(dt, t_end);
    finest = f;
    roll_err.push_back(std::abs(f.roll - ref.roll));
    p_err.push_back(std::abs(f.p - ref.p));
    depth_err.push_back(std::abs(f.depth - ref.depth) + std::abs(f.pitch - ref.pitch) * length);
    std::printf("dt %.4f: roll %.10e p %.10e pitch %.10e depth %.10e\n", dt, f.roll, f.p, f.pitch,
                f.depth);
  }
  for (const auto* e : {&roll_err, &p_err, &depth_err}) {
    const std::vector<Real> orders = test::observed_orders(*e);
    std::printf("errors %.3e %.3e %.3e %.3e %.3e orders %.3f %.3f %.3f %.3f\n", (*e)[0], (*e)[1],
                (*e)[2], (*e)[3], (*e)[4], orders[0], orders[1], orders[2], orders[3]);
    for (Real order : orders)
      EXPECT_GE(order, 1.9);
  }
  // Four significant digits at Δt = 0.0125 s (seed Fig. 5.3): relative to the
  // value, and for p (which crosses zero) to its largest value in the run.
  std::printf(
      "dt 0.0125 relative errors: roll %.2e, p %.2e (of max |p| %.3e), pitch %.2e, depth %.2e\n",
      roll_err.back() / std::abs(ref.roll), p_err.back() / max_p, max_p,
      std::abs(finest.pitch - ref.pitch) / std::abs(ref.pitch),
      std::abs(finest.depth - ref.depth) / std::abs(ref.depth));
  EXPECT_LT(roll_err.back(), 5e-5 * std::abs(ref.roll));
  EXPECT_LT(p_err.back(), 5e-5 * max_p);
  EXPECT_LT(std::abs(finest.pitch - ref.pitch), 5e-5 * std::abs(ref.pitch));
  EXPECT_LT(std::abs(finest.depth - ref.depth), 5e-5 * std::abs(ref.depth));
}

struct RunResult {
  bool converged = false;
  int correctors = 0;    // total over the run
  Real worst_ratio = 0;  // largest last-corrector contraction |Δ_j| / |Δ_{j−1}|
  Final final{};
  std::string error;
};

// The whole run at Δt with one corrector method, every step corrected until
// the increments are below 1e-9 (at most 60 correctors).
RunResult run_with(Real dt, Real t_end, const std::string& corrector, Real parameter) {
  FastManoeuvreOptions o = rising_s1();
  o.integrator.corrector = corrector;
  o.integrator.min_correctors = 2;
  o.integrator.max_correctors = 60;
  o.integrator.position_tolerance = 1e-9;
  o.integrator.angle_tolerance = o.integrator.angular_rate_tolerance = 1e-11;
  o.integrator.velocity_tolerance = 1e-10;
  o.integrator.require_convergence = true;
  if (corrector == "newton") {
    o.jacobian_scale = parameter;
  } else {
    o.integrator.fixed_point.relaxation = o.integrator.fixed_point.initial_relaxation = parameter;
  }
  RunResult r;
  try {
    FastManoeuvre sub(o, 0, initial_state());
    const int n = static_cast<int>(std::lround(t_end / dt));
    for (int i = 0; i < n; ++i)
      r.correctors += sub.step(dt).iteration;
    r.final = of(sub.state());
    r.converged = std::isfinite(r.final.depth);
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

// Acceleration increments of the first `n` correctors of the first step.
std::vector<Real> first_step_increments(Real dt, const std::string& corrector, Real parameter,
                                        int n) {
  FastManoeuvreOptions o = rising_s1();
  o.integrator.corrector = corrector;
  o.jacobian_scale = corrector == "newton" ? parameter : 1.0;
  o.integrator.fixed_point.relaxation = o.integrator.fixed_point.initial_relaxation = parameter;
  FastManoeuvre sub(o, 0, initial_state());
  RigidBody& body = sub.body();
  body.integrator().set_load_derivatives(
      sub.hydrodynamics().derivatives(sub.state().velocity).scaled(o.jacobian_scale));
  body.predict(dt);
  std::vector<Real> increments;
  for (int j = 0; j < n; ++j)
    increments.push_back(body.correct(sub.load(body.time(), body.state())).acceleration_increment);
  return increments;
}

TEST(FastManoeuvre, CorrectorConvergence) {
  // Whole runs to 40 s, every step converged to 1e-9 m / 1e-11 rad.
  for (const Real dt : {0.2, 2.0}) {
    const RunResult reference = run_with(dt, 40, "newton", 1.0);
    ASSERT_TRUE(reference.converged) << reference.error;
    for (const auto& [method, parameter] : {std::pair<std::string, Real>{"newton", 0.5},
                                            {"newton", 2.0},
                                            {"relaxed-fixed-point", 0.25},
                                            {"relaxed-fixed-point", 0.5},
                                            {"relaxed-fixed-point", 0.75}}) {
      const RunResult r = run_with(dt, 40, method, parameter);
      std::printf(
          "dt %.1f %s %.2f: %s, %d correctors (exact-Jacobian Newton: %d), depth diff %.2e m %s\n",
          dt, method.c_str(), parameter, r.converged ? "converged" : "FAILED", r.correctors,
          reference.correctors, r.converged ? std::abs(r.final.depth - reference.final.depth) : 0.0,
          r.error.substr(0, 100).c_str());
      if (method == "relaxed-fixed-point" && parameter == 0.75 && dt == 2.0) {
        EXPECT_FALSE(r.converged);  // the seed's large-step divergence
        continue;
      }
      ASSERT_TRUE(r.converged) << method << " " << parameter << " dt " << dt << ": " << r.error;
      // Same answer whatever the corrector (to the convergence tolerance).
      EXPECT_LT(std::abs(r.final.depth - reference.final.depth), 1e-6);
      EXPECT_LT(std::abs(r.final.roll - reference.final.roll), 1e-8);
      EXPECT_GT(r.correctors, reference.correctors);  // the exact Jacobian is fastest
    }
  }
  // Within one step: Newton with the model's Jacobian gains more than an
  // order of magnitude per corrector (seed Fig. 5.1); the fixed point with
  // γ = 0.75 grows at Δt = 2 s while γ = 0.5 contracts.
  const std::vector<Real> newton = first_step_increments(0.2, "newton", 1.0, 4);
  std::printf("Newton increments (m/s²): %.2e %.2e %.2e %.2e\n", newton[0], newton[1], newton[2],
              newton[3]);
  EXPECT_LT(newton[2], 0.1 * newton[1]);
  const std::vector<Real> wild = first_step_increments(2.0, "relaxed-fixed-point", 0.75, 40);
  const std::vector<Real> tame = first_step_increments(2.0, "relaxed-fixed-point", 0.5, 40);
  std::printf("fixed point at dt 2 s, increment 40 / increment 5: gamma 0.75 %.2e, 0.5 %.2e\n",
              wild[39] / wild[4], tame[39] / tame[4]);
  EXPECT_GT(wild[39], 10 * wild[4]);
  EXPECT_LT(tame[39], 1e-3 * tame[4]);
}

TEST(FastManoeuvre, RollStabilityAtTheStartIsTheHandFormula) {
  // Level at 3 m/s: no cross-flow, so ∂K'/∂Φ = 0, U_S = +∞ and 5.5 reduces
  // to φ_E = K_P / (BG·B) (lateral CG 0).
  const FastManoeuvre sub(rising_s1(), 0, initial_state());
  const RollStabilityReport r = sub.roll_stability();
  const MassProperties& m = sub.subsystems().ballast()->mass_properties(0);
  const Real bg = m.centre_of_gravity.z() - m.centre_of_buoyancy.z();
  EXPECT_EQ(r.dK_dPhi, 0);
  EXPECT_TRUE(std::isinf(r.index));
  EXPECT_NEAR(r.margin, m.buoyancy() * bg, 1e-6 * m.buoyancy() * bg);
  EXPECT_NE(r.propeller_torque, 0);
  EXPECT_NEAR(r.equilibrium_roll, r.propeller_torque / (bg * m.buoyancy()), 1e-12);
}

TEST(FastManoeuvre, RollStabilityMarginAndIndexAgreeInSignDuringTheRise) {
  FastManoeuvre sub(rising_s1(), 0, initial_state());
  int unstable = 0;
  for (int i = 0; i < 420; ++i) {
    sub.step(0.1);
    const RollStabilityReport r = sub.roll_stability();
    EXPECT_EQ(r.margin > 0, r.index > 0) << sub.time();
    EXPECT_GE(r.dK_dPhi, 0);  // the sail's K'_v < 0 destabilises
    unstable += r.index < 0;
  }
  std::printf("unstable in roll for %d of 420 steps with SUBOFF's own sail\n", unstable);
}

TEST(FastManoeuvre, AutopilotHoldsAnOrderedPitch) {
  FastManoeuvreOptions o = rising_s1();
  o.subsystems.ballast->blow_start_time = INFINITY;  // no blowing
  o.subsystems.stern_planes = CommandSchedule(0);
  o.subsystems.commanded_speed = CommandSchedule(3);
  AutopilotOptions a;
  a.pitch = {4.0, 0.1, 30.0};
  o.subsystems.autopilot = a;
  o.subsystems.autopilot_orders = {{5.0, AutopilotOrder::Kind::pitch, 8 * deg}};
  FastManoeuvre sub(o, 0, initial_state());
  for (int i = 0; i < 1200; ++i)
    sub.step(0.1);
  EXPECT_NEAR(sub.state().euler().pitch, 8 * deg, 0.3 * deg);
  EXPECT_LT(sub.deflections(sub.time()).stern_planes, 0);  // bow-up planes hold it
  // A schedule that still commands the planes after the autopilot takes them is refused.
  o.subsystems.stern_planes = CommandSchedule(0, {{10, 0.1}});
  EXPECT_THROW(FastManoeuvre(o, 0, initial_state()), InputError);
}

TEST(FastManoeuvre, ZigZagReversesThePlanesAtTheSwitchPitch) {
  FastManoeuvreOptions o = rising_s1();
  o.subsystems.ballast->blow_start_time = INFINITY;
  o.subsystems.stern_planes = CommandSchedule(0);
  o.subsystems.commanded_speed = CommandSchedule(6);
  o.subsystems.zig_zag = ZigZagOptions{10 * deg, 5 * deg, 2.0, -1};
  BodyState s = initial_state();
  s.velocity(0) = 6;
  FastManoeuvre sub(o, 0, s);
  Real pitch_at_switch = 0;
  std::size_t switches = 0;
  for (int i = 0; i < 1200 && switches < 2; ++i) {
    sub.step(0.05);
    if (sub.zig_zag_switch_times().size() > switches) {
      switches = sub.zig_zag_switch_times().size();
      if (switches == 1)
        pitch_at_switch = sub.state().euler().pitch;
    }
  }
  ASSERT_EQ(switches, 2u);
  // The rule samples at step starts: the first reversal within a step of +5°.
  EXPECT_NEAR(pitch_at_switch, 5 * deg, 0.2 * deg);
  EXPECT_GT(sub.deflections(sub.time()).stern_planes, -10 * deg);  // planes reversed twice
}

}  // namespace
}  // namespace oversea
