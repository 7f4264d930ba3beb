#include "sim/FreeBody.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "bodies/SpheroidAddedMass.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

Vec6 six(const CaseSection& s, const std::string& key, const Vec6& fallback) {
  if (!s.has(key))
    return fallback;
  const auto v = s.required<std::vector<double>>(key);
  if (v.size() != 6) {
    throw InputError(s.where(key) + ": " + s.path() + "." + key + ": expected six numbers, got " +
                     std::to_string(v.size()));
  }
  Vec6 out;
  for (int k = 0; k < 6; ++k)
    out[k] = v[static_cast<std::size_t>(k)];
  return out;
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
    m.mass = b.required<double>("mass");
    m.centre_of_gravity = b.optional<Vec3>("centre_of_gravity", Vec3::Zero());
    const Vec3 inertia = b.required<Vec3>("inertia");
    m.inertia = inertia.asDiagonal();
    m.volume = b.optional<double>("volume", 0.0, Range::non_negative());
    m.centre_of_buoyancy = b.optional<Vec3>("centre_of_buoyancy", m.centre_of_gravity);
    m.gravity = b.optional<double>("gravity", 9.80665, Range::non_negative());
    m.density = density;
    try {
      m.validate(spec.name);
    } catch (const InputError& e) {
      throw InputError(spec.where + ": " + b.path() + ": " + e.what());
    }
    spec.velocity = six(b, "velocity", Vec6::Zero());
    const auto free = b.optional<std::vector<std::string>>(
        "free", {"surge", "sway", "heave", "roll", "pitch", "yaw"});
    std::array<bool, 6> mask{};
    for (const std::string& d : free) {
      const auto& all = dof_names();
      const auto it = std::find(all.begin(), all.end(), d);
      if (it == all.end()) {
        throw InputError(b.where("free") + ": " + b.path() + ".free: unknown degree of freedom '" +
                         d + "'; valid: surge, sway, heave, roll, pitch, yaw");
      }
      mask[static_cast<std::size_t>(it - all.begin())] = true;
    }
    spec.dofs = DofMask(mask);
    spec.external_force = b.optional<Vec3>("external_force", Vec3::Zero());
    if (auto motion = b.optional_section("motion")) {
      spec.motion = read_grid_motion(*motion, spec.origin.value_or(Vec3::Zero()));
      spec.release_time = b.optional<double>("release_time", std::numeric_limits<Real>::infinity(),
                                             Range::non_negative());
    } else if (b.has("release_time")) {
      throw InputError(b.where("release_time") + ": " + b.path() +
                       ".release_time: a body is released from a motion; give it motion:");
    }
    IntegratorOptions& o = spec.integrator;
    if (auto s = b.optional_section("integrator")) {
      o.corrector = s->choice("corrector", corrector_names(), o.corrector);
      const Real gamma =
          s->optional<double>("relaxation", o.fixed_point.relaxation, Range::between(0.0, 1.0));
      o.fixed_point.relaxation = o.fixed_point.initial_relaxation = gamma;
      o.min_correctors = s->optional<int>("min_correctors", o.min_correctors, Range::at_least(1));
      o.max_correctors = s->optional<int>("max_correctors", o.max_correctors, Range::at_least(1));
      spec.fluid_iterations =
          s->optional<int>("fluid_iterations", spec.fluid_iterations, Range::at_least(1));
      o.position_tolerance =
          s->optional<double>("position_tolerance", o.position_tolerance, Range::positive());
      o.angle_tolerance =
          s->optional<double>("angle_tolerance", o.angle_tolerance, Range::positive());
      if (s->has("added_mass"))
        o.newton_derivatives.added_mass = six(*s, "added_mass", Vec6::Zero()).asDiagonal();
      if (auto e = s->optional_section("equivalent_spheroid")) {
        o.newton_derivatives = equivalent_spheroid_derivatives(
            e->required<double>("length", Range::positive()),
            e->required<double>("diameter", Range::positive()), density);
        e->finish();
      }
      s->finish();
    }
    try {
      o.validate(spec.name);
    } catch (const InputError& e) {
      throw InputError(spec.where + ": " + b.path() + ".integrator: " + e.what());
    }
    b.finish();
    out.push_back(std::move(spec));
  }
  return out;
}

}  // namespace oversea
