// The body-section readers that CFD bodies and fast-mode submarines share:
// Newton's Jacobian from the coefficient model (the CFD runs' Jacobian, seed
// 3.1.3.2) read from a SUBOFF table, and one Jacobian source at a time.
#include "sim/BodySectionReading.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/CaseFile.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

const std::string table =
    (std::filesystem::path(OVERSEA_SOURCE_DIR) / "cases/submarine/suboff-coefficients.csv")
        .string();

IntegratorOptions integrator_of(const std::string& yaml) {
  const CaseDocument doc = CaseDocument::parse(yaml, "case.yaml");
  IntegratorOptions o;
  read_integrator_options(doc.root().section("body"), 1025, "sub", o, nullptr);
  return o;
}

TEST(BodySectionReading, CoefficientJacobianIsTheModelsAddedMassAndDamping) {
  const IntegratorOptions o = integrator_of(
      "body:\n"
      "  integrator:\n"
      "    coefficient_jacobian:\n"
      "      length: 70\n"
      "      speed: 3\n"
      "      coefficients:\n"
      "        table: " +
      table +
      "\n"
      "        configuration: 'Config 1: fully appended WITH ring wing 1'\n"
      "        values: {K_pdot: -1.0e-5}\n");
  const Real half_rho = 0.5 * 1025, l = 70;
  // Heave added mass −½ρL³Z'_ẇ, roll −½ρL⁵K'_ṗ, heave damping ½ρL²Z'_w U.
  EXPECT_NEAR(o.newton_derivatives.added_mass(2, 2), half_rho * l * l * l * 0.014529, 1e-3);
  EXPECT_NEAR(o.newton_derivatives.added_mass(3, 3), half_rho * std::pow(l, 5) * 1e-5, 1e-3);
  EXPECT_NEAR(o.newton_derivatives.damping(2, 2), half_rho * l * l * -0.01391 * 3, 1e-6);
}

TEST(BodySectionReading, OneJacobianSourceAtATime) {
  try {
    integrator_of(
        "body:\n"
        "  integrator:\n"
        "    added_mass: [1, 1, 1, 1, 1, 1]\n"
        "    equivalent_spheroid: {length: 70, diameter: 8}\n");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("give one of added_mass, equivalent_spheroid or "
                                         "coefficient_jacobian"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace oversea
