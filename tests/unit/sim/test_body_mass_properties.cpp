// A free body's mass properties from its body surfaces (issue 7): a uniform
// prolate spheroid (triangulated here, and from the body-of-revolution
// generator, pitched) against its analytic mass and inertia, a hull with a sail
// counting their overlap once, the frames (grid transform, body origin and
// attitude), the checks of given mass properties, and the case contract.
#include "sim/BodyMassProperties.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <sstream>

#include "core/CaseFile.hpp"
#include "core/Error.hpp"
#include "support/TestSolids.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

ComponentGrid grid_with_surface(const std::string& name, const SurfaceMesh& surface,
                                const RigidTransform& transform = {}) {
  ComponentGrid g;
  g.name = name;
  g.body_surface = surface;
  g.transform = transform;
  return g;
}

FreeBodySpec uniform_body(Real solid_density, Real fluid_density = 1025) {
  FreeBodySpec spec;
  spec.name = "sub";
  spec.where = "case.yaml:3";
  spec.mass.density = fluid_density;
  spec.uniform_solid = UniformSolidSpec{solid_density, {}, {}, {}};
  return spec;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Prolate spheroid of semi-axes a (axis) and b: V = 4/3 π a b², about its
// centre I_axial = 2/5 m b², I_transverse = m (a² + b²) / 5.
struct Spheroid {
  Real a = 2.0, b = 0.5;
  Real volume() const { return 4.0 / 3.0 * pi * a * b * b; }
  Vec3 inertia(Real m) const {
    return Vec3(0.4 * m * b * b, m * (a * a + b * b) / 5, m * (a * a + b * b) / 5);
  }
};

TEST(BodyMassProperties, UniformSpheroidConvergesToTheAnalyticMassAndInertia) {
  // The grid's spheroid has its axis along the grid's z, turned onto the
  // inertial x by the grid's transform (pitch 90°) and placed at (10, 0, 3);
  // the body origin is 0.5 m behind the centre, so the inertia about the
  // origin carries m·0.5² on the transverse axes.
  const Spheroid s;
  const Real rho = 1025;
  const Vec3 centre(10, 0, 3), origin(9.5, 0, 3);
  const RigidTransform placement = RigidTransform::from_euler(0, pi / 2, 0, centre);
  std::vector<Real> mass_error, inertia_error;
  for (const int n : {16, 32, 64, 128}) {
    const SurfaceMesh surface = test::ellipsoid_surface(Vec3(s.b, s.b, s.a), n, 2 * n);
    const std::vector<ComponentGrid> grids{grid_with_surface("hull", surface, placement)};
    std::ostringstream console;
    Log log(console);
    const MassProperties m = body_mass_properties(
        uniform_body(rho), grids, {0}, RigidTransform{Eigen::Quaterniond::Identity(), origin}, log);
    // Exactly ρ times the polyhedron's volume, neutrally buoyant.
    EXPECT_NEAR(m.mass, rho * surface.enclosed_volume(), 1e-9 * m.mass);
    EXPECT_NEAR(m.volume, surface.enclosed_volume(), 1e-12);
    EXPECT_NEAR((m.centre_of_gravity - Vec3(0.5, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((m.centre_of_buoyancy - m.centre_of_gravity).norm(), 0.0, 1e-15);
    const Mat3 about_cg = m.inertia_about_cg();
    EXPECT_NEAR((about_cg - Mat3(about_cg.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0,
                1e-9 * about_cg.norm());
    EXPECT_NEAR(m.inertia(1, 1) - about_cg(1, 1), m.mass * 0.25, 1e-9 * m.mass);
    mass_error.push_back(m.mass / (rho * s.volume()) - 1);
    const Vec3 exact = s.inertia(rho * s.volume());
    inertia_error.push_back(
        (about_cg.diagonal().cwiseQuotient(exact) - Vec3::Ones()).cwiseAbs().maxCoeff());
    EXPECT_TRUE(contains(console.str(), "body 'sub': mass ")) << console.str();
  }
  // Second order in the ring spacing (inscribed facets), and at 128 rings
  // (32 512 triangles) measured −0.025 % of the mass and 0.045 % at most of
  // a principal moment.
  for (std::size_t k = 1; k < mass_error.size(); ++k) {
    EXPECT_NEAR(std::log2(mass_error[k - 1] / mass_error[k]), 2.0, 0.1) << k;
    EXPECT_NEAR(std::log2(inertia_error[k - 1] / inertia_error[k]), 2.0, 0.1) << k;
  }
  EXPECT_LT(std::abs(mass_error.back()), 2.6e-4);
  EXPECT_LT(inertia_error.back(), 4.6e-4);
}

TEST(BodyMassProperties, InertiaIsInTheBodyAxesOfItsAttitudeAtStart) {
  // A 4 × 2 × 1 box of density 500 along the inertial axes, the body yawed by
  // 90° at t = 0: its body x is the inertial y, so Ixx (body) is the box's
  // moment about the inertial y axis.
  const Vec3 size(4, 2, 1);
  const SurfaceMesh box = test::box_surface(size, Mat3::Identity(), -size / 2);
  const std::vector<ComponentGrid> grids{grid_with_surface("hull", box)};
  std::ostringstream console;
  Log log(console);
  const RigidTransform yawed = RigidTransform::from_euler(pi / 2, 0, 0, Vec3(0, -1, 0));
  const MassProperties m = body_mass_properties(uniform_body(500), grids, {0}, yawed, log);
  const Real mass = 500 * 8;
  EXPECT_NEAR(m.mass, mass, 1e-9);
  EXPECT_NEAR((m.centre_of_gravity - Vec3(1, 0, 0)).norm(), 0.0, 1e-12);  // origin 1 m behind
  const Vec3 about_cg(mass * (4 + 1) / 12, mass * (16 + 1) / 12, mass * (16 + 4) / 12);
  EXPECT_NEAR(m.inertia_about_cg()(0, 0), about_cg.y(), 1e-9);
  EXPECT_NEAR(m.inertia_about_cg()(1, 1), about_cg.x(), 1e-9);
  EXPECT_NEAR(m.inertia_about_cg()(2, 2), about_cg.z(), 1e-9);
  EXPECT_NEAR(m.inertia(2, 2), about_cg.z() + mass * 1.0, 1e-9);  // parallel axis, 1 m
}

TEST(BodyMassProperties, HullAndSailCountTheirOverlapOnce) {
  // A 10 × 2 × 2 hull and a 2 × 1 × 3 sail whose lower metre is inside it,
  // in grids of their own (the sail's placed by its transform), a solid of
  // the fluid's density: mass ρ (40 + 6 − 2) m³.
  const std::vector<ComponentGrid> grids{
      grid_with_surface("hull", test::box_surface(Vec3(10, 2, 2))),
      grid_with_surface("sail", test::box_surface(Vec3(2, 1, 3)),
                        RigidTransform{Eigen::Quaterniond::Identity(), Vec3(4, 0.5, -2)})};
  std::ostringstream console;
  Log log(console);
  const MassProperties m =
      body_mass_properties(uniform_body(1025), grids, {0, 1}, RigidTransform{}, log);
  EXPECT_NEAR(m.volume, 44.0, 1e-10);
  EXPECT_NEAR(m.mass, 1025 * 44.0, 1e-7);
  // Centroid: (40·(5, 1, 1) + 4·(5, 1, −1)) / 44 (the sail's 4 m³ above the
  // hull, z down).
  EXPECT_NEAR((m.centre_of_gravity - Vec3(5, 1, (40 - 4) / 44.0)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(contains(console.str(), "union of the body surfaces of grids hull, sail"))
      << console.str();
}

TEST(BodyMassProperties, CentreOfGravityOverrideCarriesTheSolidsInertia) {
  // A solid ballasted low: CG given 0.2 m below the centroid; the inertia
  // about the CG stays the solid's about its centroid.
  FreeBodySpec spec = uniform_body(1000);
  spec.uniform_solid->centre_of_gravity = Vec3(0, 0, 0.2);
  const std::vector<ComponentGrid> grids{
      grid_with_surface("hull", test::box_surface(Vec3(2, 2, 2), Mat3::Identity(), -Vec3::Ones()))};
  std::ostringstream console;
  Log log(console);
  const MassProperties m = body_mass_properties(spec, grids, {0}, RigidTransform{}, log);
  EXPECT_NEAR((m.inertia_about_cg() - Mat3::Identity() * 8000 * 8 / 12).cwiseAbs().maxCoeff(), 0.0,
              1e-9);
  EXPECT_NEAR(m.centre_of_buoyancy.norm(), 0.0, 1e-15);
}

TEST(BodyMassProperties, UniformSolidNeedsClosedSurfaces) {
  std::ostringstream console;
  Log log(console);
  ComponentGrid bare;
  bare.name = "refinement";
  try {
    body_mass_properties(uniform_body(1025), {bare}, {0}, RigidTransform{}, log);
    ADD_FAILURE() << "a uniform solid without surfaces";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "body 'sub'")) << e.what();
    EXPECT_TRUE(contains(e.what(), "give mass: and inertia:")) << e.what();
  }
  SurfaceMesh open = test::box_surface(Vec3(1, 1, 1));
  open.triangles.pop_back();
  try {
    body_mass_properties(uniform_body(1025), {grid_with_surface("sail", open)}, {0},
                         RigidTransform{}, log);
    ADD_FAILURE() << "an open surface";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "body 'sub', grid 'sail'")) << e.what();
    EXPECT_TRUE(contains(e.what(), "not closed")) << e.what();
  }
  // Given mass properties need no surface: they are only left unchecked.
  FreeBodySpec given;
  given.name = "sub";
  given.mass.mass = 1;
  given.mass.inertia = Mat3::Identity();
  const MassProperties m =
      body_mass_properties(given, {grid_with_surface("sail", open)}, {0}, RigidTransform{}, log);
  EXPECT_EQ(m.mass, 1);
  EXPECT_TRUE(contains(console.str(),
                       "warning: body 'sub', grid 'sail': its body surface is not "
                       "closed"))
      << console.str();
}

TEST(BodyMassProperties, GivenMassPropertiesAreCheckedAgainstTheSurfaces) {
  MassProperties given;
  given.density = 1000;
  given.mass = 1000 * 2.0;
  given.volume = 2.0;
  EXPECT_TRUE(mass_property_warnings(given, true, 2.05).empty());  // within 10 % and 5 %
  given.mass = 1000 * 2.5;                                         // 25 % heavy
  const auto heavy = mass_property_warnings(given, true, 2.0);
  ASSERT_EQ(heavy.size(), 1u);
  EXPECT_TRUE(contains(heavy[0], "25 % from the displaced fluid's 2000 kg")) << heavy[0];
  EXPECT_TRUE(contains(heavy[0], "sink")) << heavy[0];
  given.mass = 2000;
  given.volume = 2.3;
  const auto volume = mass_property_warnings(given, true, 2.0);
  ASSERT_EQ(volume.size(), 1u);
  EXPECT_TRUE(contains(volume[0], "volume 2.3 m^3 is 15 % from the 2 m^3")) << volume[0];
  given.volume = 0;
  const auto none = mass_property_warnings(given, false, 2.0);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_TRUE(contains(none[0], "no volume: given")) << none[0];

  // Through body_mass_properties: logged as warnings, the given values kept.
  FreeBodySpec spec;
  spec.name = "sub";
  spec.mass = given;
  spec.mass.mass = 1000 * 4.0;
  spec.mass.volume = 8.0;
  spec.mass.inertia = Mat3::Identity() * 10;
  spec.volume_given = true;
  std::ostringstream console;
  Log log(console);
  const std::vector<ComponentGrid> grids{
      grid_with_surface("hull", test::box_surface(Vec3(2, 2, 2)))};
  const MassProperties m = body_mass_properties(spec, grids, {0}, RigidTransform{}, log);
  EXPECT_EQ(m.mass, 4000);
  EXPECT_TRUE(contains(console.str(), "warning: body 'sub': mass 4000 kg is -50 %"))
      << console.str();
}

TEST(BodyMassProperties, JsonHasTheTensorAboutTheOrigin) {
  MassProperties m;
  m.mass = 3;
  m.inertia << 1, -0.1, 0, -0.1, 2, 0, 0, 0, 3;
  m.centre_of_gravity = Vec3(0.5, 0, 0);
  const Json j = mass_properties_json(m);
  EXPECT_EQ(j.at("mass").number(), 3);
  EXPECT_EQ(j.at("inertia").array_items()[0].array_items()[1].number(), -0.1);
  EXPECT_EQ(j.at("centre_of_gravity").array_items()[0].number(), 0.5);
}

// The case contract: both of mass and inertia or neither.
std::vector<FreeBodySpec> bodies_of(const std::string& keys) {
  const CaseDocument doc =
      CaseDocument::parse("bodies:\n  - name: sub\n    grids: [hull]\n" + keys, "case.yaml");
  return read_free_bodies(doc.root(), 998);
}

TEST(FreeBodyMass, NeitherMassNorInertiaMakesAUniformSolidOfTheFluidsDensity) {
  const auto neutral = bodies_of("");
  ASSERT_TRUE(neutral.front().uniform_solid);
  EXPECT_EQ(neutral.front().uniform_solid->density, 998);
  const auto dense = bodies_of("    solid_density: 1100\n    centre_of_gravity: [0, 0, 0.1]\n");
  EXPECT_EQ(dense.front().uniform_solid->density, 1100);
  EXPECT_EQ(*dense.front().uniform_solid->centre_of_gravity, Vec3(0, 0, 0.1));
  EXPECT_FALSE(bodies_of("    mass: 1\n    inertia: [1, 1, 1]\n").front().uniform_solid);
}

TEST(FreeBodyMass, OneOfMassAndInertiaIsAnError) {
  for (const char* keys : {"    mass: 1\n", "    inertia: [1, 1, 1]\n"}) {
    try {
      bodies_of(keys);
      ADD_FAILURE() << keys;
    } catch (const InputError& e) {
      EXPECT_TRUE(contains(e.what(), "case.yaml:")) << e.what();
      EXPECT_TRUE(contains(e.what(), "give both mass: and inertia:, or neither")) << e.what();
    }
  }
  try {
    bodies_of("    mass: 1\n    inertia: [1, 1, 1]\n    solid_density: 1000\n");
    ADD_FAILURE() << "solid_density with mass";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "solid_density")) << e.what();
  }
}

TEST(BodyMassProperties, GeneratedSpheroidHullPitchedByItsTransform) {
  // The body-of-revolution generator's 6:1 spheroid (a = 3 m, b = 0.5 m),
  // pitched 5° by its grid's transform, a body without mass: and inertia:
  // of the fluid's density: ρV and the analytic tensor turned by the pitch
  // (body axes = inertial axes at t = 0), within the facets' error.
  const Spheroid s{3.0, 0.5};
  const Real rho = 1025, pitch = 5 * pi / 180;
  const Mat3 r = Eigen::AngleAxisd(pitch, Vec3::UnitY()).toRotationMatrix();
  const Mat3 exact = r * Mat3(s.inertia(rho * s.volume()).asDiagonal()) * r.transpose();
  std::vector<Real> mass_error, inertia_error;
  for (const int n : {24, 48, 96}) {
    const std::string yaml =
        "grids:\n  - name: hull\n    generator:\n"
        "      type: body-of-revolution\n"
        "      profile: {type: spheroid, semi_axis_x: 3.0, semi_axis_r: 0.5}\n"
        "      n_axial: " +
        std::to_string(2 * n) + "\n      n_around: " + std::to_string(n) +
        "\n      end_spacing: 0.01\n      outer_distance: 0.1\n"
        "      first_cell_height: 0.05\n      growth_ratio: 1.2\n"
        "    transform: {pitch_deg: 5.0}\n"
        "    patches:\n      outer: {type: far-field}\n";
    const std::vector<ComponentGrid> grids =
        read_component_grids(CaseDocument::parse(yaml, "case.yaml").root());
    std::ostringstream console;
    Log log(console);
    const MassProperties m =
        body_mass_properties(uniform_body(rho), grids, {0}, RigidTransform{}, log);
    EXPECT_NEAR(m.mass, rho * grids[0].body_surface->enclosed_volume(), 1e-9 * m.mass);
    EXPECT_NEAR(m.centre_of_gravity.norm(), 0.0, 1e-12);  // the spheroid's centre, the origin
    mass_error.push_back(m.mass / (rho * s.volume()) - 1);
    inertia_error.push_back((m.inertia_about_cg() - exact).cwiseAbs().maxCoeff() /
                            exact.maxCoeff());
  }
  // 2 256, 9 120 and 36 672 triangles: measured mass −1.35 %, −0.323 %,
  // −0.078 % and tensor 1.41 %, 0.340 %, 0.084 % of Iyy, second order.
  for (std::size_t k = 1; k < mass_error.size(); ++k) {
    EXPECT_NEAR(std::log2(mass_error[k - 1] / mass_error[k]), 2.0, 0.15) << k;
    EXPECT_NEAR(std::log2(inertia_error[k - 1] / inertia_error[k]), 2.0, 0.15) << k;
  }
  EXPECT_LT(std::abs(mass_error.back()), 8.2e-4);
  EXPECT_LT(inertia_error.back(), 8.8e-4);
}

}  // namespace
}  // namespace oversea
