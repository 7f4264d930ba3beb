#include "sim/BodySectionReading.hpp"

#include <algorithm>
#include <array>

#include "bodies/CoefficientTable.hpp"
#include "bodies/SpheroidAddedMass.hpp"
#include "core/Error.hpp"

namespace oversea {

Vec6 read_six(const CaseSection& s, const std::string& key, const Vec6& fallback) {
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

MassProperties read_mass_properties(const CaseSection& b, Real density) {
  MassProperties m;
  m.mass = b.required<double>("mass");
  m.centre_of_gravity = b.optional<Vec3>("centre_of_gravity", Vec3::Zero());
  const Vec3 inertia = b.required<Vec3>("inertia");
  m.inertia = inertia.asDiagonal();
  m.volume = b.optional<double>("volume", 0.0, Range::non_negative());
  m.centre_of_buoyancy = b.optional<Vec3>("centre_of_buoyancy", m.centre_of_gravity);
  m.gravity = b.optional<double>("gravity", 9.80665, Range::non_negative());
  m.density = density;
  return m;
}

DofMask read_free_dofs(const CaseSection& b) {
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
  return DofMask(mask);
}

CoefficientHydrodynamicsOptions read_coefficient_model(const CaseSection& c, Real length,
                                                       Real density,
                                                       const std::filesystem::path& directory) {
  CoefficientHydrodynamicsOptions h;
  h.length = length;
  h.density = density;
  const std::vector<std::string> names = coefficient_names();
  if (c.has("table")) {
    const std::filesystem::path table = directory / c.required<std::string>("table");
    const std::string vertical = c.required<std::string>("configuration");
    const std::string horizontal = c.optional<std::string>("horizontal_configuration", vertical);
    try {
      const std::vector<std::string> configurations =
          horizontal == vertical ? std::vector<std::string>{vertical}
                                 : std::vector<std::string>{vertical, horizontal};
      for (const std::string& configuration : configurations) {
        const CoefficientTable t = CoefficientTable::read_file(table.string(), configuration);
        for (const auto& [name, value] : t.subset(names))
          h.coefficients.emplace(name, value);  // the vertical plane's first
      }
    } catch (const InputError& e) {
      throw InputError(c.where("table") + ": " + c.path() + ".table: " + e.what());
    }
  } else if (c.has("configuration")) {
    throw InputError(c.where("configuration") + ": " + c.path() +
                     ".configuration: names rows of a coefficient table; give table: too");
  }
  if (c.optional<bool>("mirror_horizontal_plane", false))
    h.coefficients = with_mirrored_horizontal_plane(h.coefficients);
  if (auto values = c.optional_section("values")) {
    for (const std::string& name : names) {
      if (values->has(name))
        h.coefficients[name] = values->required<double>(name);
    }
    values->finish();
  }
  c.finish();
  validated(c, [&] { h.validate(); });
  return h;
}

void read_integrator_options(const CaseSection& b, Real density, const std::string& body,
                             IntegratorOptions& o, int* fluid_iterations) {
  if (auto s = b.optional_section("integrator")) {
    o.corrector = s->choice("corrector", corrector_names(), o.corrector);
    const Real gamma =
        s->optional<double>("relaxation", o.fixed_point.relaxation, Range::between(0.0, 1.0));
    o.fixed_point.relaxation = o.fixed_point.initial_relaxation = gamma;
    o.min_correctors = s->optional<int>("min_correctors", o.min_correctors, Range::at_least(1));
    o.max_correctors = s->optional<int>("max_correctors", o.max_correctors, Range::at_least(1));
    if (fluid_iterations) {
      *fluid_iterations =
          s->optional<int>("fluid_iterations", *fluid_iterations, Range::at_least(1));
    }
    o.position_tolerance =
        s->optional<double>("position_tolerance", o.position_tolerance, Range::positive());
    o.angle_tolerance =
        s->optional<double>("angle_tolerance", o.angle_tolerance, Range::positive());
    if (s->has("added_mass") + s->has("equivalent_spheroid") + s->has("coefficient_jacobian") > 1) {
      throw InputError(s->where() + ": " + s->path() +
                       ": give one of added_mass, equivalent_spheroid or coefficient_jacobian "
                       "for Newton's Jacobian");
    }
    if (s->has("added_mass"))
      o.newton_derivatives.added_mass = read_six(*s, "added_mass", Vec6::Zero()).asDiagonal();
    if (auto j = s->optional_section("coefficient_jacobian")) {
      // The coefficient model's added mass and its damping at straight-ahead
      // motion at `speed` (seed 3.1.3.2: the CFD runs' Jacobian).
      const Real length = j->required<double>("length", Range::positive());
      const Real speed = j->required<double>("speed", Range::non_negative());
      const CoefficientHydrodynamics model(
          read_coefficient_model(j->section("coefficients"), length, density,
                                 std::filesystem::path(b.file()).parent_path()));
      Vec6 ahead = Vec6::Zero();
      ahead(0) = speed;
      o.newton_derivatives = model.derivatives(ahead);
      j->finish();
    }
    if (auto e = s->optional_section("equivalent_spheroid")) {
      o.newton_derivatives = equivalent_spheroid_derivatives(
          e->required<double>("length", Range::positive()),
          e->required<double>("diameter", Range::positive()), density);
      e->finish();
    }
    s->finish();
  }
  try {
    o.validate(body);
  } catch (const InputError& e) {
    throw InputError(b.where() + ": " + b.path() + ".integrator: " + e.what());
  }
}

}  // namespace oversea
