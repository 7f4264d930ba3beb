#include "sim/ManoeuvreCase.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "bodies/Attitude.hpp"
#include "core/Error.hpp"
#include "sim/BodySectionReading.hpp"
#include "sim/SubsystemSectionReading.hpp"

namespace oversea {
namespace {

constexpr Real degree = std::numbers::pi / 180;

}  // namespace

bool is_fast_mode(const CaseSection& root) {
  return root.choice("hydrodynamics", {"cfd", "coefficients"}, "cfd") == "coefficients";
}

ManoeuvreCase read_manoeuvre_case(const CaseSection& root,
                                  const std::filesystem::path& case_directory) {
  ManoeuvreCase mc;
  FastManoeuvreOptions& o = mc.options;
  for (const char* key : {"grids", "flow", "bodies", "assembly", "turbulence", "solver"}) {
    if (root.has(key)) {
      throw InputError(root.where(key) + ": " + key +
                       ": a fast-mode case (hydrodynamics: coefficients) solves no flow; remove "
                       "this section or set hydrodynamics: cfd");
    }
  }
  const CaseSection time = root.section("time");
  mc.dt = time.required<double>("dt", Range::positive());
  mc.steps = time.required<int>("steps", Range::at_least(1));
  time.finish();

  const CaseSection sub = root.section("submarine");
  o.name = sub.optional<std::string>("name", "submarine");
  const Real length = sub.required<double>("length", Range::positive());
  const Real density = sub.optional<double>("density", 1025.0, Range::positive());
  o.hydrodynamics =
      read_coefficient_model(sub.section("coefficients"), length, density, case_directory);
  o.dof_mask = read_free_dofs(sub);
  read_integrator_options(sub, density, o.name, o.integrator, nullptr);
  o.jacobian_scale = sub.optional<double>("jacobian_scale", 1.0, Range::positive());

  const CaseSection initial = root.section("initial");
  mc.initial.position = initial.required<Vec3>("position");
  EulerAngles e;
  e.yaw = degree * initial.optional<double>("yaw", 0.0);
  e.pitch = degree * initial.optional<double>("pitch", 0.0);
  if (initial.has("roll")) {
    const std::string text = initial.required<std::string>("roll");
    if (text == "equilibrium") {
      mc.initial_roll_at_equilibrium = true;
    } else {
      e.roll = degree * initial.required<double>("roll");
    }
  }
  mc.initial.attitude = quaternion_from_euler(e);
  mc.initial.velocity = read_six(initial, "velocity", Vec6::Zero());
  initial.finish();

  const CaseSection dry = sub.section("dry");
  MassProperties dry_mass = read_mass_properties(dry, density);
  dry.finish();
  validated(dry, [&] { dry_mass.validate(o.name + " (dry)"); });
  o.subsystems = read_subsystems(
      sub, root.optional_section("commands"), root.optional_section("autopilot"),
      root.optional_section("zig_zag"), length, density, dry_mass, mc.initial.velocity(0));
  sub.finish();
  if (auto m = root.optional_section("manoeuvre")) {
    const std::string type =
        m->choice("type", {"free", "rising", "turning-circle", "zig-zag"}, "free");
    mc.kind = type == "rising"           ? ManoeuvreKind::rising
              : type == "turning-circle" ? ManoeuvreKind::turning_circle
              : type == "zig-zag"        ? ManoeuvreKind::zig_zag
                                         : ManoeuvreKind::free;
    mc.emergence_depth = m->optional<double>("emergence_depth", 0.0);
    m->finish();
    if (mc.kind == ManoeuvreKind::zig_zag && !o.subsystems.zig_zag) {
      throw InputError(m->where("type") +
                       ": manoeuvre.type: a zig-zag needs the zig_zag: "
                       "section");
    }
  }
  return mc;
}

}  // namespace oversea
