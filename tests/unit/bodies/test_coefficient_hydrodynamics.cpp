// Coefficient-based hydrodynamics (Gertler–Hagen/Feldman standard equations)
// with the SUBOFF captive-model coefficients (Roddy 1990, as in
// reference/suboff_coefficients.csv): the table reader, signs, added-mass
// structure, loads at a heave velocity against a hand sum, the exact damping
// Jacobian, and scaling from SUBOFF to 70 m.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "bodies/CoefficientHydrodynamics.hpp"
#include "bodies/CoefficientTable.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

// The reference file's format and the rows used here, verbatim.
const char* const suboff_csv =
    "\"# Roddy, R.F. (1990) ... Nondimensionalised on L = LBP = 13.9792 ft (4.261 m)\"\n"
    "plane,configuration,coefficient,value\n"
    "vertical,Config 1: fully appended WITH ring wing 1,Z_w',-0.01391\n"
    "vertical,Config 1: fully appended WITH ring wing 1,M_w',0.010324\n"
    "vertical,Config 1: fully appended WITH ring wing 1,Z_q',-0.007545\n"
    "vertical,Config 1: fully appended WITH ring wing 1,M_q',-0.003702\n"
    "vertical,Config 1: fully appended WITH ring wing 1,Z_wdot',-0.014529\n"
    "vertical,Config 1: fully appended WITH ring wing 1,M_wdot',-0.000561\n"
    "vertical,Config 1: fully appended WITH ring wing 1,Z_qdot',-0.000633\n"
    "vertical,Config 1: fully appended WITH ring wing 1,M_qdot',-0.00086\n"
    "vertical,Config 1: fully appended WITH ring wing 1,G (margin of stability),-1.162874\n"
    "vertical,Config 1: fully appended WITH ring wing 1,Z_deltas',-0.005603\n"
    "vertical,Config 1: fully appended WITH ring wing 1,M_deltas',-0.002409\n"
    "horizontal,Config 2: fully appended WITH ring wing 1,Y_v',-0.027834\n"
    "horizontal,Config 2: fully appended WITH ring wing 1,N_v',-0.013648\n"
    "horizontal,Config 3: bare hull,Y_v',-0.005948\n"
    "horizontal,Config 3: bare hull,N_v',-0.012795\n"
    "horizontal,Config 3: bare hull,K_v',-1.9e-05\n"
    "\"# NOT FOUND in any accessible source: Y_r', N_r', ...\"\n";

constexpr Real suboff_length = 4.261;  // LBP the coefficients are made nondimensional with

CoefficientTable suboff_table() {
  std::istringstream in(suboff_csv);
  return CoefficientTable::read(in, "fully appended WITH ring wing 1", "suboff.csv");
}

CoefficientHydrodynamicsOptions suboff_options(Real length = suboff_length) {
  CoefficientHydrodynamicsOptions o;
  o.length = length;
  o.coefficients = suboff_table().subset(coefficient_names());
  return o;
}

TEST(CoefficientTable, ReadsTheSuboffFormat) {
  const CoefficientTable t = suboff_table();
  EXPECT_EQ(t.value("Z_w"), -0.01391);
  EXPECT_EQ(t.value("M_qdot"), -0.00086);
  EXPECT_EQ(t.value("Y_v"), -0.027834);  // Config 2 in the horizontal plane
  EXPECT_EQ(t.value("Z_deltas"), -0.005603);
  EXPECT_TRUE(t.has("G (margin of stability)"));
  EXPECT_FALSE(t.has("K_v"));  // bare hull only
  // The hull subset leaves out control and derived entries.
  const auto hull = t.subset(coefficient_names());
  EXPECT_EQ(hull.size(), 10u);
  EXPECT_EQ(hull.count("Z_deltas"), 0u);
  std::istringstream bare(suboff_csv);
  EXPECT_EQ(CoefficientTable::read(bare, "bare hull").value("K_v"), -1.9e-05);
  try {
    t.value("Z_ww");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Z_w"), std::string::npos) << e.what();
  }
  std::istringstream bad("plane,configuration,coefficient,value\nvertical,C1,Z_w',abc\n");
  try {
    CoefficientTable::read(bad, "C1", "bad.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2"), std::string::npos) << e.what();
  }
}

TEST(CoefficientHydrodynamics, SignsAndAddedMassStructure) {
  const CoefficientHydrodynamics model(suboff_options());
  const Real q3 = 0.5 * 1025 * std::pow(suboff_length, 3);
  const Mat6& ma = model.added_mass();
  // Z'_ẇ < 0 → positive added mass; Z'_w < 0 resists heave; M'_w > 0 is the
  // destabilising Munk moment; M'_q < 0 damps pitch.
  EXPECT_LT(model.coefficient("Z_wdot"), 0);
  EXPECT_NEAR(ma(2, 2), -q3 * -0.014529, 1e-12);
  EXPECT_GT(ma(2, 2), 0);
  EXPECT_GT(ma(4, 4), 0);
  EXPECT_NEAR(ma(4, 4), -q3 * suboff_length * suboff_length * -0.00086, 1e-12);
  EXPECT_NEAR(ma(2, 4), -q3 * suboff_length * -0.000633, 1e-12);
  EXPECT_NEAR(ma(4, 2), -q3 * suboff_length * -0.000561, 1e-12);
  Vec6 ahead = Vec6::Zero();
  ahead(0) = 2;
  const HydrodynamicDerivatives d = model.derivatives(ahead);
  EXPECT_LT(d.damping(2, 2), 0);
  EXPECT_GT(d.damping(4, 2), 0);
  EXPECT_LT(d.damping(4, 4), 0);
  // Vertical-plane terms only: no sway/roll/yaw rows, and the block is the
  // only non-zero part. Measured Z'_q̇ and M'_ẇ differ by 12 % (potential
  // flow makes them equal; Roddy's rotary uncertainty is ~10 %), so the
  // coupling is symmetric only to that accuracy.
  EXPECT_EQ(ma.row(1).norm() + ma.row(3).norm() + ma.row(5).norm(), 0.0);
  EXPECT_NEAR((ma(2, 4) - ma(4, 2)) / ma(2, 4), 0.1137, 1e-4);
  // A potential-flow-consistent set is exactly symmetric, and mirroring the
  // vertical plane gives the body of revolution its horizontal twin.
  CoefficientHydrodynamicsOptions o = suboff_options();
  o.coefficients["Z_qdot"] = o.coefficients["M_wdot"];
  o.coefficients.erase("Y_v");
  o.coefficients.erase("N_v");
  o.coefficients = with_mirrored_horizontal_plane(o.coefficients);
  o.coefficients["K_pdot"] = -1e-5;
  const CoefficientHydrodynamics sym(o);
  const Mat6& ms = sym.added_mass();
  EXPECT_LT((ms - ms.transpose()).cwiseAbs().maxCoeff(), 1e-15 * ms.cwiseAbs().maxCoeff());
  EXPECT_EQ(ms(1, 1), ms(2, 2));
  EXPECT_EQ(ms(5, 5), ms(4, 4));
  EXPECT_EQ(ms(1, 5), -ms(2, 4));
  EXPECT_GT(ms(3, 3), 0);
  // Mirrored static terms: Y'_v = Z'_w, N'_v = −M'_w.
  EXPECT_EQ(sym.coefficient("Y_v"), -0.01391);
  EXPECT_EQ(sym.coefficient("N_v"), -0.010324);
  // Measured values are never overwritten by the mirror.
  EXPECT_EQ(with_mirrored_horizontal_plane(suboff_table().subset(coefficient_names())).at("Y_v"),
            -0.027834);
}

TEST(CoefficientHydrodynamics, HeaveLoadsEqualTheHandSum) {
  CoefficientHydrodynamicsOptions o = suboff_options();
  o.coefficients["Z_w|w|"] = -0.05;  // estimates, for the cross-flow terms
  o.coefficients["M_w|w|"] = 0.01;
  o.coefficients["X_ww"] = -0.002;
  o.coefficients["X_uu"] = -0.0015;
  const CoefficientHydrodynamics model(o);
  const Real rho = 1025, l = suboff_length;
  const Real q2 = 0.5 * rho * l * l, q3 = q2 * l, q4 = q3 * l, q5 = q4 * l;
  // Pure heave, w = 0.4 m/s, ẇ = 0.1 m/s²: only the cross-flow, X_ww and
  // added-mass terms act (the Gertler–Hagen velocity terms carry u).
  BodyState s;
  s.velocity(2) = 0.4;
  s.acceleration(2) = 0.1;
  Vec6 f = model.load(s);
  EXPECT_NEAR(f(0), q2 * -0.002 * 0.16, 1e-12);
  EXPECT_NEAR(f(2), q2 * -0.05 * 0.4 * 0.4 + q3 * -0.014529 * 0.1, 1e-12);
  EXPECT_NEAR(f(4), q3 * 0.01 * 0.4 * 0.4 + q4 * -0.000561 * 0.1, 1e-12);
  EXPECT_EQ(f(1), 0.0);
  EXPECT_EQ(f(3), 0.0);
  EXPECT_EQ(f(5), 0.0);
  // Heave at speed u = 2 m/s with pitch rate and acceleration.
  s.velocity << 2, 0, 0.4, 0, 0.05, 0;
  s.acceleration << 0, 0, 0.1, 0, 0.02, 0;
  f = model.load(s);
  const Real z = q2 * (-0.01391 * 2 * 0.4 - 0.05 * 0.4 * 0.4) + q3 * -0.007545 * 2 * 0.05 +
                 q3 * -0.014529 * 0.1 + q4 * -0.000633 * 0.02;
  const Real m = q3 * (0.010324 * 2 * 0.4 + 0.01 * 0.4 * 0.4) + q4 * -0.003702 * 2 * 0.05 +
                 q4 * -0.000561 * 0.1 + q5 * -0.00086 * 0.02;
  const Real x = q2 * (-0.0015 * 4 - 0.002 * 0.16);
  EXPECT_NEAR(f(2), z, 1e-12 * std::abs(z));
  EXPECT_NEAR(f(4), m, 1e-12 * std::abs(m));
  EXPECT_NEAR(f(0), x, 1e-12 * std::abs(x));
  // The LoadFunction is the same model.
  EXPECT_EQ(model.load_function()(0, s), f);
}

TEST(CoefficientHydrodynamics, DampingIsTheExactJacobian) {
  CoefficientHydrodynamicsOptions o = suboff_options();
  o.coefficients = with_mirrored_horizontal_plane(o.coefficients);
  o.coefficients["Z_w|w|"] = -0.05;
  o.coefficients["Y_v|v|"] = -0.05;
  o.coefficients["X_uu"] = -0.0015;
  o.coefficients["X_wq"] = 0.01;
  o.coefficients["K_p"] = -0.001;
  const CoefficientHydrodynamics model(o);
  Vec6 s;
  s << 2, 0.15, -0.3, 0.02, 0.05, -0.04;
  const Mat6 d = model.derivatives(s).damping;
  Real worst = 0;
  for (int k = 0; k < 6; ++k) {
    Vec6 a = s, b = s;
    a(k) += 1e-6;
    b(k) -= 1e-6;
    const Vec6 column = (model.velocity_load(a) - model.velocity_load(b)) / 2e-6;
    worst = std::max(worst, (column - d.col(k)).cwiseAbs().maxCoeff() / d.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-8);
  // Straight ahead: the linear coefficients times ½ρL^k U.
  Vec6 ahead = Vec6::Zero();
  ahead(0) = 2;
  const Mat6 d0 = model.derivatives(ahead).damping;
  const Real q2 = 0.5 * 1025 * suboff_length * suboff_length;
  EXPECT_NEAR(d0(2, 2), q2 * -0.01391 * 2, 1e-12);
  EXPECT_NEAR(d0(2, 4), q2 * suboff_length * -0.007545 * 2, 1e-12);
  EXPECT_NEAR(d0(4, 4), q2 * std::pow(suboff_length, 2) * -0.003702 * 2, 1e-12);
  EXPECT_NEAR(d0(0, 0), q2 * -0.0015 * 2 * 2, 1e-12);  // ∂(u|u|)/∂u = 2|u|
}

TEST(CoefficientHydrodynamics, ScalesFromSuboffTo70Metres) {
  CoefficientHydrodynamicsOptions o = suboff_options();
  o.coefficients = with_mirrored_horizontal_plane(o.coefficients);
  o.coefficients["Z_w|w|"] = -0.05;
  o.coefficients["X_uu"] = -0.0015;
  const CoefficientHydrodynamics model(o);
  CoefficientHydrodynamicsOptions o70 = o;
  o70.length = 70;
  const CoefficientHydrodynamics big(o70);
  // Nondimensionally the same motion: U 2 → 6 m/s; rates ∝ U/L,
  // accelerations ∝ U²/L (translation) and U²/L² (rotation).
  const Real l1 = suboff_length, l2 = 70, u1 = 2, u2 = 6;
  Vec6 nd_velocity, nd_acceleration;
  nd_velocity << 1, 0.05, -0.1, 0.01, 0.03, -0.02;  // s' = [u/U … pL/U …]
  nd_acceleration << 0.01, 0.02, -0.03, 0.001, 0.004, -0.002;
  const auto state = [&](Real l, Real u) {
    BodyState s;
    for (int i = 0; i < 3; ++i) {
      s.velocity(i) = nd_velocity(i) * u;
      s.velocity(3 + i) = nd_velocity(3 + i) * u / l;
      s.acceleration(i) = nd_acceleration(i) * u * u / l;
      s.acceleration(3 + i) = nd_acceleration(3 + i) * u * u / (l * l);
    }
    return s;
  };
  const Vec6 f1 = model.load(state(l1, u1));
  const Vec6 f2 = big.load(state(l2, u2));
  const Real force = std::pow(l2 / l1, 2) * std::pow(u2 / u1, 2);
  for (int i = 0; i < 6; ++i) {
    const Real expected = f1(i) * force * (i >= 3 ? l2 / l1 : 1.0);
    EXPECT_NEAR(f2(i), expected, 1e-11 * std::abs(expected)) << i;
  }
  // Added mass scales as L³ (forces on translation) to L⁵ (rotation).
  EXPECT_NEAR(big.added_mass()(2, 2) / model.added_mass()(2, 2), std::pow(l2 / l1, 3), 1e-9);
  EXPECT_NEAR(big.added_mass()(4, 4) / model.added_mass()(4, 4), std::pow(l2 / l1, 5), 1e-6);
  std::printf("SUBOFF at 70 m: M_A(w) = %.4e kg, M_A(q) = %.4e kg m2, Z_w U=6: %.4e N s/m\n",
              big.added_mass()(2, 2), big.added_mass()(4, 4),
              big.derivatives(state(l2, u2).velocity).damping(2, 2));
}

TEST(CoefficientHydrodynamics, RollOrientationDerivativeIsTheSailsLinearTerm) {
  // Only K'_v: K' = K'_v u' v' with v' = −sin Θ sin Φ, so ∂K'/∂Φ at Φ = 0 is
  // −K'_v sin Θ cos Θ — positive (destabilising) for the sail's K'_v < 0.
  CoefficientHydrodynamicsOptions o;
  o.length = 70;
  o.coefficients = {{"K_v", -0.000697}};
  const CoefficientHydrodynamics model(o);
  for (const Real theta : {0.0, 0.2, 0.4}) {
    EXPECT_NEAR(model.roll_orientation_derivative(theta),
                0.000697 * std::sin(theta) * std::cos(theta), 1e-11)
        << theta;
  }
  // A rising boat rolled by φ meets the cross-flow at Φ = φ.
  const FlowAngles a = flow_angles(translation_direction(0.3, 0.05));
  EXPECT_NEAR(a.incidence, 0.3, 1e-15);
  EXPECT_NEAR(a.orientation, 0.05, 1e-15);
  Vec6 rising = Vec6::Zero();
  rising << 5, 0, -1, 0, 0, 0;
  EXPECT_EQ(flow_angles(rising).orientation, 0);
  EXPECT_NEAR(flow_angles(rising).incidence, std::atan(0.2), 1e-15);
}

TEST(CoefficientHydrodynamics, RejectsUnknownNamesWithSuggestion) {
  CoefficientHydrodynamicsOptions o = suboff_options();
  o.coefficients["Z_wdott"] = 1;
  try {
    CoefficientHydrodynamics m(o);
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'Z_wdott'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Z_wdot"), std::string::npos) << msg;
  }
  o = suboff_options();
  o.length = -1;
  EXPECT_THROW(CoefficientHydrodynamics{o}, InputError);
}

}  // namespace
}  // namespace oversea
