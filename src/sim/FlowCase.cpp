#include "sim/FlowCase.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "core/Error.hpp"

namespace oversea {
namespace {

LinearSolverOptions read_linear_solver(const std::optional<CaseSection>& s, LinearSolverOptions o) {
  if (!s)
    return o;
  o.origins[""] = s->where();
  for (const std::string& key : s->keys())
    o.origins[key] = s->where(key);
  const std::string default_ksp = o.ksp_type;
  o.ksp_type = s->optional<std::string>("ksp_type", o.ksp_type);
  if (o.ksp_type != default_ksp) {
    // The defaults' GMRES restart belongs to GMRES.
    std::erase_if(o.extra_options,
                  [](const auto& option) { return option.first.starts_with("ksp_gmres_"); });
  }
  const std::string default_pc = o.pc_type;
  o.pc_type = s->optional<std::string>("pc_type", o.pc_type);
  if (o.pc_type != default_pc) {
    // The defaults' tuning belongs to the default preconditioner.
    o.hypre_type.clear();
    o.extra_options.clear();
  }
  o.hypre_type = s->optional<std::string>("hypre_type", o.hypre_type);
  o.relative_tolerance =
      s->optional<double>("relative_tolerance", o.relative_tolerance, Range::between(0, 1));
  o.absolute_tolerance =
      s->optional<double>("absolute_tolerance", o.absolute_tolerance, Range::non_negative());
  o.intermediate_relative_tolerance = s->optional<double>(
      "intermediate_relative_tolerance", o.intermediate_relative_tolerance, Range::between(0, 1));
  o.max_iterations = s->optional<int>("max_iterations", o.max_iterations, Range::at_least(1));
  o.reuse_preconditioner = s->optional<bool>("reuse_preconditioner", o.reuse_preconditioner);
  o.m_matrix_preconditioner =
      s->optional<bool>("m_matrix_preconditioner", o.m_matrix_preconditioner);
  // PETSc's own options, by name without '-' and the solver's prefix; PETSc
  // checks them when the solver is built and after its first solve.
  if (auto extra = s->optional_section("extra_options")) {
    for (const std::string& key : extra->keys())
      o.extra_options.emplace_back(key, extra->required<std::string>(key));
    extra->finish();
  }
  s->finish();
  return o;
}

}  // namespace

Vec3 InitialVortex::velocity(const Vec3& x) const {
  const Real dx = x.x() - centre.x(), dy = x.y() - centre.y();
  const Real r2 = dx * dx + dy * dy;
  if (r2 < 1e-300)
    return Vec3::Zero();
  // u_θ / r, so that (−dy, dx)·(u_θ/r) is the tangential velocity.
  const Real u_over_r =
      circulation / (2 * std::numbers::pi * r2) * (1 - std::exp(-r2 / (core_radius * core_radius)));
  return Vec3(-dy * u_over_r, dx * u_over_r, 0.0);
}

bool has_flow(const CaseSection& root) {
  return root.has("flow");
}

FlowCase read_flow_case(const CaseSection& root) {
  FlowCase c;
  const CaseSection flow = root.section("flow");
  c.fluid.density = flow.optional<double>("density", 1.0, Range::positive());
  // No default: viscosity changes every answer (STYLE.md §8).
  c.fluid.kinematic_viscosity = flow.required<double>("kinematic_viscosity", Range::positive());
  c.initial_velocity = flow.optional<Vec3>("initial_velocity", Vec3::Zero());
  c.free_stream = flow.optional<Vec3>("free_stream", Vec3::Zero());
  if (auto v = flow.optional_section("initial_vortex")) {
    InitialVortex vortex;
    vortex.centre = v->required<Vec3>("centre");
    vortex.circulation = v->required<double>("circulation");
    vortex.core_radius = v->required<double>("core_radius", Range::positive());
    v->finish();
    c.initial_vortex = vortex;
  }
  if (auto f = flow.optional_section("frame")) {
    for (const char* key : {"rotation_amplitude_deg", "rotation_axis", "rotation_phase_deg",
                            "angular_velocity_deg"}) {
      if (f->has(key)) {
        throw InputError(f->where(key) + ": " + f->path() + "." + key +
                         ": a frame of reference only translates; rotation is done by moving "
                         "grids (DESIGN.md, frames of reference)");
      }
    }
    c.frame = read_grid_motion(*f, Vec3::Zero());
  }
  flow.finish();

  const CaseSection time = root.section("time");
  const std::string mode = time.choice("mode", {"steady", "transient"});
  c.pimple.steady = mode == "steady";
  c.steps = time.required<int>("steps", Range::at_least(1));
  if (!c.pimple.steady) {
    c.dt = time.required<double>("dt", Range::positive());
    c.pimple.time_scheme = time_scheme_from_name(time.choice("scheme", {"bdf2", "euler"}, "bdf2"),
                                                 time.where("scheme"));
  } else {
    c.steady_tolerance = time.optional<double>("tolerance", c.steady_tolerance, Range::positive());
  }
  time.finish();

  if (auto s = root.optional_section("solver")) {
    PimpleOptions& p = c.pimple;
    p.outer_iterations =
        s->optional<int>("outer_iterations", p.outer_iterations, Range::at_least(1));
    p.pressure_correctors =
        s->optional<int>("pressure_correctors", p.pressure_correctors, Range::at_least(1));
    p.non_orthogonal_correctors = s->optional<int>(
        "non_orthogonal_correctors", p.non_orthogonal_correctors, Range::non_negative());
    p.momentum_predictor = s->optional<bool>("momentum_predictor", p.momentum_predictor);
    p.consistent = s->optional<bool>("consistent", !p.steady);
    p.bounded_convection = s->optional<bool>("bounded_convection", p.bounded_convection);
    p.second_order_wall_gradient =
        s->optional<bool>("second_order_wall_gradient", p.second_order_wall_gradient);
    p.overset_mass_correction =
        s->optional<bool>("overset_mass_correction", p.overset_mass_correction);
    const Real default_u = p.steady ? 0.7 : 1.0;
    const Real default_p = p.steady ? 0.3 : 1.0;
    p.velocity_relaxation =
        s->optional<double>("velocity_relaxation", default_u, Range::between(0.01, 1));
    p.pressure_relaxation =
        s->optional<double>("pressure_relaxation", default_p, Range::between(0.01, 1));
    p.outer_tolerance =
        s->optional<double>("outer_tolerance", p.outer_tolerance, Range::positive());
    c.velocity_limit = s->optional<double>("velocity_limit", -1.0, Range::positive());
    p.convection = convection_scheme_from_name(
        s->choice("convection", {"upwind", "linear-upwind", "high-resolution"}, "linear-upwind"),
        s->where("convection"));
    p.gradient = gradient_scheme_from_name(
        s->choice("gradient", {"least-squares", "green-gauss"}, "least-squares"),
        s->where("gradient"));
    c.pressure_solver = read_linear_solver(s->optional_section("pressure"), pressure_defaults());
    c.momentum_solver = read_linear_solver(s->optional_section("momentum"), momentum_defaults());
    s->finish();
  } else {
    c.pimple.consistent = !c.pimple.steady;
    c.pimple.velocity_relaxation = c.pimple.steady ? 0.7 : 1.0;
    c.pimple.pressure_relaxation = c.pimple.steady ? 0.3 : 1.0;
    c.pressure_solver = pressure_defaults();
    c.momentum_solver = momentum_defaults();
  }

  if (auto t = root.optional_section("turbulence")) {
    TurbulenceSpec& spec = c.turbulence;
    spec.model = t->choice("model", {"laminar", "sst"});
    if (spec.model == "sst") {
      // The free stream's k and ω, given directly or (as the reference
      // study did) from an intensity and a viscosity ratio at |free_stream|.
      const bool direct = t->has("k") || t->has("omega");
      const bool from_intensity = t->has("intensity") || t->has("viscosity_ratio");
      if (direct && from_intensity) {
        throw InputError(t->where(t->has("intensity") ? "intensity" : "viscosity_ratio") +
                         ": turbulence: give the free stream either as k and omega or as "
                         "intensity and viscosity_ratio, not both");
      }
      if (direct) {
        spec.k = t->required<double>("k", Range::positive());
        spec.omega = t->required<double>("omega", Range::positive());
      } else {
        const Real intensity = t->required<double>("intensity", Range::positive());
        const Real ratio = t->required<double>("viscosity_ratio", Range::positive());
        const Real speed = c.free_stream.norm();
        if (!(speed > 0)) {
          throw InputError(t->where("intensity") +
                           ": turbulence.intensity needs a reference speed, and "
                           "flow.free_stream is zero; give turbulence.k and turbulence.omega");
        }
        spec.k = 1.5 * (intensity * speed) * (intensity * speed);
        spec.omega = spec.k / (ratio * c.fluid.kinematic_viscosity);
      }
      spec.convection = convection_scheme_from_name(
          t->choice("convection", {"upwind", "linear-upwind", "high-resolution"}, "upwind"),
          t->where("convection"));
      spec.relaxation =
          t->optional<double>("relaxation", c.pimple.steady ? 0.7 : 1.0, Range::between(0.01, 1));
      spec.automatic_walls =
          t->choice("wall_treatment", {"resolved", "automatic"}, "resolved") == "automatic";
      spec.sustain = t->optional<bool>("sustain", spec.sustain);
    }
    t->finish();
  }

  if (auto v = root.optional_section("verification")) {
    VerificationSpec spec;
    spec.type = v->choice("type", {"ghia-cavity", "manufactured-solution", "cylinder", "sphere",
                                   "taylor-green", "uniform-flow", "frame-comparison", "light-body",
                                   "settling-sphere", "flat-plate", "resistance"});
    if (spec.type == "ghia-cavity") {
      spec.reynolds = v->required<int>("reynolds");
      if (spec.reynolds != 100 && spec.reynolds != 400 && spec.reynolds != 1000) {
        throw InputError(v->where("reynolds") + ": " + v->path() +
                         ".reynolds: Ghia et al. tabulate Re = 100, 400 and 1000; got " +
                         std::to_string(spec.reynolds));
      }
      spec.data_file = v->required<std::string>("data");
    } else if (spec.type == "flat-plate") {
      spec.wall_patch = v->optional<std::string>("wall", "plate");
      spec.speed = v->required<double>("speed", Range::positive());
      spec.length = v->optional<double>("length", spec.length, Range::positive());
      spec.span = v->optional<double>("span", 1.0, Range::positive());
      spec.station = v->optional<double>("station", spec.station);
      spec.reference_cf = v->optional<double>("reference_cf", 0.0, Range::non_negative());
      spec.reference_cd = v->optional<double>("reference_cd", 0.0, Range::non_negative());
    } else if (spec.type == "resistance") {
      spec.wall_patch = v->optional<std::string>("wall", "wall");
      spec.speed = v->required<double>("speed", Range::positive());
      spec.area = v->required<double>("area", Range::positive());
      spec.reference_ct = v->optional<double>("reference_ct", 0.0, Range::non_negative());
      // The hull's length gives Re and the ITTC-1957 line; a form factor
      // (1 + k) turns the line into a prediction of C_T.
      spec.length = v->optional<double>("length", 0.0, Range::non_negative());
      spec.form_factor = v->optional<double>("form_factor", 0.0, Range::non_negative());
      if (spec.form_factor > 0 && !(spec.length > 0)) {
        throw InputError(v->where("form_factor") + ": " + v->path() +
                         ".form_factor needs the hull's length (" + v->path() +
                         ".length) for the Reynolds number of the ITTC-1957 line");
      }
    } else if (spec.type == "cylinder") {
      spec.diameter = v->required<double>("diameter", Range::positive());
      spec.speed = v->required<double>("speed", Range::positive());
      spec.span = v->required<double>("span", Range::positive());
      spec.wall_patch = v->optional<std::string>("wall", "wall");
      spec.analysis_start = v->optional<double>("analysis_start", 0.0, Range::non_negative());
      spec.centre = v->optional<Vec3>("centre", Vec3::Zero());
      if (v->has("pressure_probes")) {
        const auto xs = v->required<std::vector<double>>("pressure_probes");
        if (xs.size() != 6) {
          throw InputError(v->where("pressure_probes") + ": " + v->path() +
                           ".pressure_probes: expected two points [x0, y0, z0, x1, y1, z1], got " +
                           std::to_string(xs.size()) + " numbers");
        }
        spec.pressure_probes = {Vec3(xs[0], xs[1], xs[2]), Vec3(xs[3], xs[4], xs[5])};
      }
    } else if (spec.type == "sphere") {
      // Drag of a sphere in a stream along +x: C = F / (½ρU²·πD²/4).
      spec.diameter = v->required<double>("diameter", Range::positive());
      spec.speed = v->required<double>("speed", Range::positive());
      spec.wall_patch = v->optional<std::string>("wall", "wall");
    } else if (spec.type == "frame-comparison") {
      spec.wall_patch = v->optional<std::string>("wall", "wall");
      spec.analysis_start = v->optional<double>("analysis_start", 0.0, Range::non_negative());
      if (c.pimple.steady) {
        throw InputError(v->where("type") + ": " + v->path() +
                         ": a moving grid needs time.mode: transient");
      }
    } else if (spec.type == "light-body") {
      if (c.pimple.steady || !root.has("bodies")) {
        throw InputError(v->where("type") + ": " + v->path() +
                         ": the light-body comparison integrates a free body (bodies:) in "
                         "time.mode: transient");
      }
    } else if (spec.type == "settling-sphere") {
      spec.body = v->required<std::string>("body");
      spec.reference_velocity = v->required<double>("reference_velocity", Range::positive());
      if (c.pimple.steady || !root.has("bodies")) {
        throw InputError(v->where("type") + ": " + v->path() +
                         ": a settling sphere is a free body (bodies:) in time.mode: transient");
      }
    } else if (spec.type == "taylor-green") {
      spec.levels = v->optional<int>("levels", 3, Range::between(3, 6));
      if (c.pimple.steady) {
        throw InputError(v->where("type") + ": " + v->path() +
                         ": the Taylor-Green vortex decays in time; set time.mode: transient");
      }
    } else if (spec.type == "manufactured-solution") {
      spec.levels = v->optional<int>("levels", 3, Range::between(3, 6));
      if (!c.pimple.steady) {
        throw InputError(v->where("type") + ": " + v->path() +
                         ": the manufactured solution is steady; set time.mode: steady");
      }
    }
    v->finish();
    c.verification = spec;
  }
  c.bodies = read_free_bodies(root, c.fluid.density);
  return c;
}

}  // namespace oversea
