#include "sim/FreeBody.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "core/Error.hpp"
#include "sim/BodySectionReading.hpp"
#include "sim/SubsystemSectionReading.hpp"

namespace oversea {
namespace {

// A body without mass: and inertia: (its other mass keys are overrides).
UniformSolidSpec read_uniform_solid(const CaseSection& b, Real density) {
  UniformSolidSpec u;
  u.density = b.optional<double>("solid_density", density, Range::positive());
  if (b.has("volume"))
    u.volume = b.required<double>("volume", Range::non_negative());
  if (b.has("centre_of_gravity"))
    u.centre_of_gravity = b.required<Vec3>("centre_of_gravity");
  if (b.has("centre_of_buoyancy"))
    u.centre_of_buoyancy = b.required<Vec3>("centre_of_buoyancy");
  return u;
}

}  // namespace

std::vector<FreeBodySpec> read_free_bodies(const CaseSection& root, Real density) {
  std::vector<FreeBodySpec> out;
  std::set<std::string> names, grids;
  for (const CaseSection& b : root.optional_sections("bodies")) {
    FreeBodySpec spec;
    spec.where = b.where();
    spec.name = b.required<std::string>("name");
    if (!names.insert(spec.name).second)
      throw InputError(b.where("name") + ": " + b.path() + ".name: a second body '" + spec.name +
                       "'");
    spec.grids = b.required<std::vector<std::string>>("grids");
    if (spec.grids.empty())
      throw InputError(b.where("grids") + ": " + b.path() + ".grids: a body carries a grid");
    for (const std::string& g : spec.grids) {
      if (!grids.insert(g).second) {
        throw InputError(b.where("grids") + ": " + b.path() + ".grids: grid '" + g +
                         "' already moves with another body");
      }
    }
    if (b.has("origin"))
      spec.origin = b.required<Vec3>("origin");
    MassProperties& m = spec.mass;
    if (b.has("mass") != b.has("inertia")) {
      const std::string given = b.has("mass") ? "mass" : "inertia";
      throw InputError(b.where(given) + ": " + b.path() + "." + given +
                       ": give both mass: and inertia:, or neither (the body is then a uniform "
                       "solid of solid_density filling its body surfaces)");
    }
    if (b.has("mass")) {
      if (b.has("solid_density")) {
        throw InputError(b.where("solid_density") + ": " + b.path() +
                         ".solid_density: makes a uniform solid of a body without mass: and "
                         "inertia:; this one gives them (drop one or the other)");
      }
      m = read_mass_properties(b, density);
      spec.volume_given = b.has("volume");
      try {
        m.validate(spec.name);
      } catch (const InputError& e) {
        throw InputError(spec.where + ": " + b.path() + ": " + e.what());
      }
    } else {
      spec.uniform_solid = read_uniform_solid(b, density);
      m.density = density;
      m.gravity = b.optional<double>("gravity", m.gravity, Range::non_negative());
    }
    spec.velocity = read_six(b, "velocity", Vec6::Zero());
    spec.dofs = read_free_dofs(b);
    spec.external_force = b.optional<Vec3>("external_force", Vec3::Zero());
    if (auto motion = b.optional_section("motion")) {
      spec.motion = read_grid_motion(*motion, spec.origin.value_or(Vec3::Zero()));
      spec.release_time = b.optional<double>("release_time", std::numeric_limits<Real>::infinity(),
                                             Range::non_negative());
    } else if (b.has("release_time")) {
      throw InputError(b.where("release_time") + ": " + b.path() +
                       ".release_time: a body is released from a motion; give it motion:");
    }
    read_integrator_options(b, density, spec.name, spec.integrator, &spec.fluid_iterations);
    if (auto sub = b.optional_section("subsystems")) {
      // The subsystems (ballast) need the dry body's mass while the case is
      // read; a uniform solid's is known only with the grids.
      if (spec.uniform_solid) {
        throw InputError(sub->where() + ": " + b.path() +
                         ".subsystems: need the dry body's mass: and inertia:; give them (a "
                         "uniform solid is not there for a body with subsystems yet)");
      }
      spec.subsystems = read_subsystems(
          *sub, sub->optional_section("commands"), sub->optional_section("autopilot"),
          sub->optional_section("zig_zag"), sub->required<double>("length", Range::positive()),
          density, spec.mass, spec.velocity(0));
      sub->finish();
    }
    b.finish();
    out.push_back(std::move(spec));
  }
  return out;
}

}  // namespace oversea
