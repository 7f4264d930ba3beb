#include "sim/BodyMassProperties.hpp"

#include <cmath>
#include <cstdio>

#include "assembly/SolidUnion.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

std::string number(Real x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

std::string vector(const Vec3& v) {
  return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ")";
}

Json json_vector(const Vec3& v) {
  Json a = Json::array();
  for (int k = 0; k < 3; ++k)
    a.push_back(v[k]);
  return a;
}

// Tolerances of the checks: beyond the facets' error on volume (well under
// 1 % on the generators' surfaces), short of deliberate differences (a light
// body, floodwater).
constexpr Real mass_tolerance = 0.10;
constexpr Real volume_tolerance = 0.05;

}  // namespace

MassProperties uniform_solid_mass(const VolumeMoments& displaced, const UniformSolidSpec& solid,
                                  const RigidTransform& body_frame, const MassProperties& base) {
  MassProperties m = base;
  const RigidTransform to_body = body_frame.inverse();
  const Mat3 r = body_frame.rotation.toRotationMatrix();  // body → inertial axes
  const Vec3 centroid = to_body.apply_to_point(displaced.centroid());
  m.mass = solid.density * displaced.volume();
  m.centre_of_gravity = solid.centre_of_gravity.value_or(centroid);
  m.volume = solid.volume.value_or(displaced.volume());
  m.centre_of_buoyancy = solid.centre_of_buoyancy.value_or(centroid);
  // About the CG in body axes, then to the origin (parallel axis).
  const Mat3 about_cg = solid.density * r.transpose() * displaced.inertia_about_centroid() * r;
  const Vec3& g = m.centre_of_gravity;
  m.inertia = about_cg + m.mass * (g.squaredNorm() * Mat3::Identity() - g * g.transpose());
  m.inertia = 0.5 * (m.inertia + m.inertia.transpose());  // exactly symmetric (validate)
  return m;
}

std::vector<std::string> mass_property_warnings(const MassProperties& given, bool volume_given,
                                                Real displaced_volume) {
  std::vector<std::string> out;
  const Real displaced_mass = given.density * displaced_volume;
  if (displaced_mass > 0 && std::abs(given.mass / displaced_mass - 1) > mass_tolerance) {
    out.push_back("mass " + number(given.mass) + " kg is " +
                  number(100 * (given.mass / displaced_mass - 1)) +
                  " % from the displaced fluid's " + number(displaced_mass) + " kg (" +
                  number(given.density) + " kg/m^3 x " + number(displaced_volume) +
                  " m^3 inside its body surfaces): it will " +
                  (given.mass > displaced_mass ? "sink" : "rise") +
                  " unless that is meant (omit mass: and inertia: for a uniform solid)");
  }
  if (!volume_given && displaced_volume > 0) {
    out.push_back("no volume: given, so no buoyancy, while its body surfaces enclose " +
                  number(displaced_volume) + " m^3");
  } else if (volume_given && displaced_volume > 0 &&
             std::abs(given.volume / displaced_volume - 1) > volume_tolerance) {
    out.push_back("volume " + number(given.volume) + " m^3 is " +
                  number(100 * (given.volume / displaced_volume - 1)) + " % from the " +
                  number(displaced_volume) + " m^3 inside its body surfaces");
  }
  return out;
}

MassProperties body_mass_properties(const FreeBodySpec& spec,
                                    const std::vector<ComponentGrid>& grids,
                                    const std::vector<std::size_t>& mine,
                                    const RigidTransform& body_frame, Log& log) {
  const std::string body = "body '" + spec.name + "'";
  // A uniform solid needs its surfaces; given mass properties only lose
  // their checks when a surface cannot be used.
  bool usable = true;
  const auto unusable = [&](const std::string& why) {
    if (spec.uniform_solid)
      throw InputError(spec.where + ": " + body + why + "; give the body mass: and inertia:");
    log.warn(body + why + "; its mass properties are not checked against the surfaces");
    usable = false;
  };
  std::vector<SurfaceMesh> surfaces;
  std::string names;
  for (const std::size_t k : mine) {
    const ComponentGrid& g = grids[k];
    if (!g.body_surface)
      continue;
    if (!g.body_surface->is_closed_and_oriented()) {
      unusable(", grid '" + g.name +
               "': its body surface is not closed and consistently oriented, so the volume it "
               "encloses is undefined");
      break;
    }
    SurfaceMesh s = *g.body_surface;
    s.name = g.name;  // errors name the grid
    s.points = transform_points(s.points, g.transform);
    surfaces.push_back(std::move(s));
    names += (names.empty() ? "" : ", ") + g.name;
  }
  if (spec.uniform_solid && surfaces.empty()) {
    throw InputError(spec.where + ": " + body +
                     ": without mass: and inertia: it is a uniform solid filling its body "
                     "surfaces, and none of its grids has one; give mass: and inertia:");
  }
  VolumeMoments displaced;
  if (usable && !surfaces.empty()) {
    try {
      displaced = union_moments(surfaces, body_frame.translation);
    } catch (const InputError& e) {
      unusable(std::string(": ") + e.what());  // surfaces are named after their grids
    }
  }
  MassProperties m = spec.mass;
  if (usable && !surfaces.empty()) {
    const std::string source = surfaces.size() == 1
                                   ? "the body surface of grid " + names
                                   : "the union of the body surfaces of grids " + names;
    if (spec.uniform_solid) {
      m = uniform_solid_mass(displaced, *spec.uniform_solid, body_frame, spec.mass);
      log.info(body + ": a uniform solid of " + number(spec.uniform_solid->density) +
               " kg/m^3 filling " + source + " (" + number(displaced.volume()) + " m^3)");
    } else if (!spec.subsystems) {  // a body with ballast gives its dry mass
      for (const std::string& w :
           mass_property_warnings(spec.mass, spec.volume_given, displaced.volume()))
        log.warn(body + ": " + w);
    }
  }
  try {
    m.validate(spec.name);
  } catch (const InputError& e) {
    throw InputError(spec.where + ": " + e.what());
  }
  const Mat3& i = m.inertia;  // products as 0 − x: no "-0" in the log
  log.info(body + ": mass " + number(m.mass) + " kg, centre of gravity " +
           vector(m.centre_of_gravity) + " m, inertia about the origin (Ixx, Iyy, Izz) " +
           vector(i.diagonal()) + ", (Ixy, Iyz, Izx) " +
           vector(Vec3(0.0 - i(0, 1), 0.0 - i(1, 2), 0.0 - i(2, 0))) + " kg m^2, volume " +
           number(m.volume) + " m^3, centre of buoyancy " + vector(m.centre_of_buoyancy) +
           " m (from the origin, body axes)");
  return m;
}

Json mass_properties_json(const MassProperties& m) {
  Json j = Json::object();
  j["mass"] = m.mass;
  j["centre_of_gravity"] = json_vector(m.centre_of_gravity);
  Json inertia = Json::array();
  for (int r = 0; r < 3; ++r)
    inertia.push_back(json_vector(m.inertia.row(r).transpose()));
  j["inertia"] = inertia;
  j["volume"] = m.volume;
  j["centre_of_buoyancy"] = json_vector(m.centre_of_buoyancy);
  return j;
}

}  // namespace oversea
