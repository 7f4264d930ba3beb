#include "sim/FlowRun.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "bodies/BodyTrajectory.hpp"
#include "bodies/FrameRelativeMotion.hpp"
#include "bodies/RigidBody.hpp"
#include "bodies/SubmarineSubsystems.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "flow/PimpleSolver.hpp"
#include "mesh/Partition.hpp"
#include "mesh/SweptVolume.hpp"
#include "sim/BodyContact.hpp"
#include "sim/BodyDrag.hpp"
#include "sim/BodyMassProperties.hpp"
#include "sim/CylinderMetrics.hpp"
#include "sim/FlatPlateMetrics.hpp"
#include "sim/FlowCheckpoint.hpp"
#include "sim/FrictionLine.hpp"
#include "sim/GhiaComparison.hpp"
#include "sim/GridFlow.hpp"
#include "sim/MovingOverset.hpp"
#include "sim/OversetSystem.hpp"
#include "sim/VtkWriter.hpp"
#include "sim/WallYPlus.hpp"

namespace oversea {
namespace {

std::string fixed(double v, int precision = 6) {
  std::ostringstream out;
  out.precision(precision);
  out << v;
  return out.str();
}

// The first-cell y+ range of a wall patch, in summary.json's keys.
void put_wall_y_plus(const WallYPlusRange& y_plus, Json& j) {
  j["y_plus_wall_min"] = y_plus.min;
  j["y_plus_wall_mean"] = y_plus.mean;
  j["y_plus_wall_max"] = y_plus.max;
}

// Writes the flow fields of the owned cells of one grid.
void write_fields(const std::filesystem::path& dir, const std::string& name,
                  const std::vector<Vec3>& points, const LocalMesh& local, const FlowState& state,
                  const OversetRows& overset, const SstModel* turbulence, const Communicator& comm,
                  PvdCollection& series, double time, int index) {
  const MeshTopology& t = local.topology;
  std::vector<Vec3> u(t.n_owned_cells);
  std::vector<double> p(t.n_owned_cells);
  for (Index c = 0; c < t.n_owned_cells; ++c) {
    u[c] = Vec3(state.velocity[0].cells[c], state.velocity[1].cells[c], state.velocity[2].cells[c]);
    p[c] = state.pressure.cells[c];
  }
  CellFields fields(t.n_owned_cells);
  fields.add_vector("velocity", u);
  fields.add_scalar("kinematic_pressure", p);
  if (!overset.role.empty()) {
    fields.add_integer("iblank", iblank_of(overset, t.n_owned_cells));
  }
  if (turbulence) {
    auto owned = [&](const std::vector<Real>& v) {
      return std::vector<double>(v.begin(), v.begin() + t.n_owned_cells);
    };
    fields.add_scalar("k", owned(turbulence->k().cells));
    fields.add_scalar("omega", owned(turbulence->omega().cells));
    fields.add_scalar("nu_t", owned(turbulence->cell_eddy_viscosity()));
    fields.add_scalar("wall_distance", owned(turbulence->wall_distance()));
  }
  const std::string stem = name + "_" + std::to_string(index);
  std::string file;
  if (comm.size() == 1) {
    file = stem + ".vtu";
    write_grid_vtu(dir / file, t, points, fields);
  } else {
    write_grid_vtu(dir / (stem + "_rank" + std::to_string(comm.rank()) + ".vtu"), t, points,
                   fields);
    file = stem + ".pvtu";
    if (comm.rank() == 0) {
      std::vector<std::string> pieces;
      for (int r = 0; r < comm.size(); ++r)
        pieces.push_back(stem + "_rank" + std::to_string(r) + ".vtu");
      write_pvtu(dir / file, pieces, fields);
    }
  }
  series.add(time, file);
  if (comm.rank() == 0)
    series.write(dir / (name + "_flow.pvd"));
}

// The motion part of a checkpoint: each free body's integrator (by name),
// then the moving grids' donor search hints.
std::string motion_state(const std::vector<std::unique_ptr<RigidBody>>& bodies,
                         const std::vector<std::unique_ptr<SubmarineSubsystems>>& subsystems,
                         const MovingOverset* mover) {
  BinaryWriter out;
  out.tag("motion-state");
  out.value(static_cast<std::uint64_t>(bodies.size()));
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    out.tag(bodies[b]->name());
    bodies[b]->write_checkpoint(out);
    out.value(static_cast<std::int8_t>(subsystems[b] != nullptr));
    if (subsystems[b])
      subsystems[b]->write_checkpoint(out);
  }
  out.value(static_cast<std::int8_t>(mover != nullptr));
  if (mover)
    mover->write_checkpoint(out);
  return out.bytes();
}

// Restores what motion_state() wrote into the bodies and grids of this run,
// whose trajectories go on from the checkpoint's time. `source` names the
// checkpoint in errors.
void restore_motion_state(const std::string& bytes, const std::string& source, Real time,
                          const std::vector<std::unique_ptr<RigidBody>>& bodies,
                          const std::vector<std::unique_ptr<SubmarineSubsystems>>& subsystems,
                          const std::vector<std::shared_ptr<BodyTrajectory>>& trajectories,
                          MovingOverset* mover) {
  BinaryReader in(bytes, source);
  in.expect_tag("motion-state");
  const auto n = in.value<std::uint64_t>();
  if (n != bodies.size()) {
    throw InputError(source + ": written by a run with " + std::to_string(n) +
                     " free bodies; this case has " + std::to_string(bodies.size()));
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    in.expect_tag(bodies[b]->name());
    try {
      bodies[b]->read_checkpoint(in);
      const bool written = in.value<std::int8_t>() != 0;
      if (written != (subsystems[b] != nullptr)) {
        throw InputError("body '" + bodies[b]->name() + "' " +
                         (written ? "had subsystems: in the run that wrote it; not in this case"
                                  : "has subsystems: in this case; not in the run that wrote it"));
      }
      if (subsystems[b])
        subsystems[b]->read_checkpoint(in);
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.what());
    }
    trajectories[b]->resume(time, bodies[b]->state());
  }
  const bool moved = in.value<std::int8_t>() != 0;
  if (moved != (mover != nullptr)) {
    throw InputError(source + ": written by a run whose overset grids " +
                     (moved ? "moved" : "stayed") + "; in this case they " +
                     (mover ? "move" : "stay") + " (another case?)");
  }
  if (mover)
    mover->read_checkpoint(in);
  in.expect_end();
}

}  // namespace

Json run_flow(std::vector<ComponentGrid> grids, const FlowCase& flow, const FlowRunOptions& options,
              const OutputDirectory& out, const Communicator& comm, Log& log) {
  const bool write_vtk = options.write_vtk;
  const int vtk_interval = options.vtk_interval;
  if (grids.size() != 1 && !options.assembly)
    throw std::logic_error("run_flow: several grids without their overset assembly");
  if (!options.assembly) {
    for (std::size_t p = 0; p < grids.front().patches.size(); ++p) {
      if (grids.front().patches[p].type == "overset") {
        throw InputError("grid '" + grids.front().name + "', patch '" +
                         grids.front().topology.patches[p].name +
                         "': type overset takes its values from another grid, and the case has "
                         "only this one (add a background grid, or give the patch a flow type)");
      }
    }
  }
  // Free bodies: each one's grids move along its trajectory, which the
  // time loop extends step by step (predictor, correctors).
  std::vector<std::unique_ptr<RigidBody>> bodies;
  std::vector<std::unique_ptr<SubmarineSubsystems>> subsystems;  // null: none
  std::vector<std::shared_ptr<BodyTrajectory>> trajectories;
  std::vector<std::vector<std::size_t>> body_grids;
  for (const FreeBodySpec& spec : flow.bodies) {
    std::vector<std::size_t> mine;
    for (const std::string& name : spec.grids) {
      const auto it = std::find_if(grids.begin(), grids.end(),
                                   [&](const ComponentGrid& g) { return g.name == name; });
      if (it == grids.end()) {
        throw InputError(spec.where + ": body '" + spec.name + "': no grid '" + name +
                         "' in grids:");
      }
      if (it->motion) {
        throw InputError(spec.where + ": body '" + spec.name + "': grid '" + name +
                         "' has a motion: of its own; a grid moves with its body or by its "
                         "motion, not both");
      }
      mine.push_back(static_cast<std::size_t>(it - grids.begin()));
    }
    BodyState start;
    start.position = spec.origin.value_or(grids[mine.front()].transform.translation);
    start.velocity = spec.velocity;
    MotionSchedule schedule;
    if (spec.motion) {
      schedule = std::isfinite(spec.release_time)
                     ? MotionSchedule::hold_then_release(spec.motion->motion, spec.release_time)
                     : MotionSchedule::prescribed(spec.motion->motion);
    }
    // The body axes at t = 0: the held motion's pose then, else the start's.
    const BodyState pose =
        schedule.mode(0.0) == MotionMode::prescribed ? schedule.motion()->state_at(0.0) : start;
    const MassProperties mass =
        body_mass_properties(spec, grids, mine, RigidTransform{pose.attitude, pose.position}, log);
    // A submarine's tanks set its mass as they are blown (seed A.9-A.11).
    subsystems.push_back(spec.subsystems ? std::make_unique<SubmarineSubsystems>(
                                               *spec.subsystems, spec.name, 0.0, start)
                                         : nullptr);
    bodies.push_back(std::make_unique<RigidBody>(
        spec.name, subsystems.back() ? subsystems.back()->mass_schedule() : constant_mass(mass),
        spec.dofs, spec.integrator, schedule));
    bodies.back()->initialise(0.0, start);  // the motion's state, while held
    start = bodies.back()->state();
    trajectories.push_back(std::make_shared<BodyTrajectory>(0.0, start));
    GridMotion free;
    free.type = "free";
    free.centre = start.position;
    // In a translating frame the grids move with the body less the frame
    // (the loads need no correction: the apparent force is a body force,
    // so the frame's pressure is the inertial one).
    if (flow.frame)
      free.motion = std::make_shared<FrameRelativeMotion>(trajectories.back(), flow.frame->motion);
    else
      free.motion = trajectories.back();
    free.rotates = true;
    for (const std::size_t k : mine)
      grids[k].motion = free;
    body_grids.push_back(std::move(mine));
  }
  // Bodies that must not touch (that they start apart, `execute` checks
  // before the first assembly): every grid with a body surface.
  std::vector<RigidTransform> placement_at_start;
  for (const ComponentGrid& g : grids)
    placement_at_start.push_back(g.transform);
  const BodyContact contact(grids, body_labels(grids, flow.bodies));
  const Real contact_limit = options.assembly_options.contact_clearance;
  // Grids moving with a prescribed motion or a body: alone, or in an
  // overset case, assembled again every step.
  bool moving_overset = false;
  for (const ComponentGrid& g : grids) {
    moving_overset = moving_overset || (g.motion && options.assembly);
    for (std::size_t p = 0; p < g.patches.size() && g.motion; ++p) {
      if (g.patches[p].parabolic_span) {
        throw InputError("grid '" + g.name + "', patch '" + g.topology.patches[p].name +
                         "': an inlet profile is a function of position, and the grid moves; "
                         "give a uniform velocity, or keep this grid fixed");
      }
    }
    if (g.motion && flow.pimple.steady)
      throw InputError("grid '" + g.name + "': motion: a moving grid needs time.mode transient");
  }
  const std::optional<GridMotion> motion = options.assembly ? std::nullopt : grids.front().motion;
  const std::optional<GridMotion>& frame = flow.frame;
  if (frame && flow.pimple.steady)
    throw InputError("flow.frame: a translating frame needs time.mode transient");
  // An overset case is solved on the grids joined into one mesh, coupled by
  // the receptor rows.
  std::optional<CompositeGrid> composite;
  // Each grid's motion (or null), and each patch's (the patches of a
  // composite are its grids' in order).
  std::vector<const GridMotion*> grid_motion, patch_motion;
  std::vector<std::size_t> patch_grid, patch_local;
  for (const ComponentGrid& g : grids) {
    grid_motion.push_back(g.motion ? &*g.motion : nullptr);
    for (std::size_t p = 0; p < g.patches.size(); ++p) {
      patch_grid.push_back(grid_motion.size() - 1);
      patch_local.push_back(p);
      patch_motion.push_back(grid_motion.back());
    }
  }
  // Each body's loads: every wall patch of its grids.
  std::vector<std::vector<Index>> body_patches(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    for (std::size_t p = 0; p < patch_grid.size(); ++p) {
      const ComponentGrid& g = grids[patch_grid[p]];
      if (std::count(body_grids[b].begin(), body_grids[b].end(), patch_grid[p]) &&
          g.patches[patch_local[p]].type == "wall")
        body_patches[b].push_back(static_cast<Index>(p));
    }
    if (body_patches[b].empty()) {
      throw InputError(flow.bodies[b].where + ": body '" + flow.bodies[b].name +
                       "': its grids have no wall patch, so the flow puts no load on it");
    }
  }
  std::vector<std::vector<Index>> moving_ghosts;
  // A checkpoint fits only a run whose ghosts were found for the same end
  // of the prescribed motions (free bodies' ghosts do not depend on it).
  Real moving_ghosts_until = -1;
  if (options.assembly) {
    composite = combine_grids(grids);
    // Moving grids are assembled again every step, from their whole meshes.
    if (!moving_overset)
      grids.clear();
    if (moving_overset && comm.size() > 1) {
      moving_ghosts = overlap_ghosts(*composite, composite_cell_ranks(*composite, comm.size()),
                                     comm.size(), grid_motion, flow.dt * flow.steps, flow.dt,
                                     options.assembly_options.interpolation_degree + 1);
      for (const GridMotion* m : grid_motion) {
        if (m && m->type != "free")
          moving_ghosts_until = flow.dt * flow.steps;
      }
    }
  }
  ComponentGrid& grid = composite ? composite->grid : grids.front();
  // From here on the rank's part is all there is: the whole grid (as large
  // again as the part on one rank) is freed before the solver is built.
  LocalMesh part = composite ? partition_composite(*composite, options.assembly->connectivity,
                                                   comm.size(), comm.rank(), moving_ghosts)
                             : partition_grid(grid, comm);
  moving_ghosts.clear();
  OversetRows rows;
  if (composite) {
    rows = overset_rows(options.assembly->connectivity, composite->cell_offset, part);
    log.info(
        "overset: " +
        std::to_string(comm.sum(std::int64_t{static_cast<std::int64_t>(rows.receptors.size())})) +
        " receptor rows in the momentum and pressure systems");
  }
  grid.topology = MeshTopology{};
  grid.geometry = MeshGeometry{};
  // The walls of a moving grid move with it: each face centroid is the
  // material point that was there at t = 0.
  BoundaryOverride moving_walls;
  if (motion || moving_overset) {
    for (std::size_t p = 0; p < grid.patches.size(); ++p) {
      if (patch_motion[p] && grid.patches[p].type == "wall" && grid.patches[p].velocity) {
        throw InputError("grid '" + (composite ? std::string("") : grid.name + "', patch '") +
                         part.topology.patches[p].name +
                         "': a wall of a moving grid moves with it; remove its velocity");
      }
    }
    moving_walls = [&grid, &patch_motion](const LocalMesh& mesh,
                                          Index p) -> std::unique_ptr<FlowBoundary> {
      const GridMotion* m = patch_motion[static_cast<std::size_t>(p)];
      if (!m || grid.patches[p].type != "wall")
        return nullptr;
      return make_prescribed_velocity_boundary(
          mesh, p, [m](const Vec3& x0, Real t) { return m->point_velocity(x0, t); });
    };
  }
  const RigidTransform placement = grid.transform;  // at t = 0
  // In a translating frame the fluid starts with the inertial initial
  // velocity less the frame's.
  FlowCase in_frame = flow;
  if (frame) {
    const Vec3 v0 = frame->motion->state_at(0.0).inertial_velocity();
    in_frame.initial_velocity -= v0;
    if (in_frame.velocity_limit < 0) {
      in_frame.velocity_limit =
          100 * std::max({flow.free_stream.norm(), flow.initial_velocity.norm(), v0.norm(), 1e-3});
    }
  }
  GridFlow flow_solver(grid, std::move(part), in_frame, comm, log, moving_walls, std::move(rows));
  PimpleSolver& solver = flow_solver.solver();
  const LocalMesh& local = flow_solver.local();
  std::optional<MovingOverset> mover;
  if (moving_overset) {
    mover.emplace(options.assembly->descriptors, options.assembly->connectivity,
                  composite->cell_offset, grid_motion, options.assembly_options, local,
                  solver.overset().zone);
  }
  // Each body's load at its current state: pressure and viscous forces on
  // its walls and their moment about its origin, plus any push, in body
  // axes (the dynamics add weight and buoyancy).
  // The flow's load on body b plus its subsystems' at time t (seed 2.4).
  auto body_load = [&](std::size_t b, Real t) -> Vec6 {
    const BodyState& state = bodies[b]->state();
    Vec3 force = flow.bodies[b].external_force, moment = Vec3::Zero();
    for (const Index p : body_patches[b]) {
      Vec3 f, m;
      solver.patch_load(p, state.position, f, m);
      force += f;
      moment += m;
    }
    const Eigen::Quaterniond to_body = state.attitude.normalized().conjugate();
    Vec6 load;
    load << to_body * force, to_body * moment;
    if (subsystems[b])
      load += subsystems[b]->load(t, state);
    return load;
  };
  std::vector<BodyRunRecord> body_records(bodies.size());
  // Where the local mesh's points are at a time, for the VTK files.
  auto points_at = [&](Real t) {
    return mover ? mover->points_at(t) : transform_points(local.topology.points, grid.transform);
  };

  Index force_patch = -1;
  if (options.force_history) {
    force_patch = local.topology.find_patch(options.force_patch);
    if (force_patch < 0) {
      throw InputError("verification.wall: grid '" + grid.name + "' has no patch '" +
                       options.force_patch + "'");
    }
  }
  std::vector<Index> wall_patches;
  for (std::size_t p = 0; p < grid.patches.size(); ++p) {
    if (grid.patches[p].type == "wall")
      wall_patches.push_back(static_cast<Index>(p));
  }
  // A sphere case records its force coefficients every step, in history.csv.
  const bool sphere = flow.verification && flow.verification->type == "sphere";
  BodyReference sphere_ref;
  Index sphere_patch = -1;
  BodyForceCoefficients sphere_last;
  if (sphere) {
    sphere_ref =
        sphere_reference(flow.verification->diameter, flow.verification->speed, flow.fluid.density);
    sphere_patch = local.topology.find_patch(flow.verification->wall_patch);
    if (sphere_patch < 0) {
      throw InputError("verification.wall: grid '" + grid.name + "' has no patch '" +
                       flow.verification->wall_patch + "'");
    }
  }
  std::ostringstream history_header;
  history_header
      << "step,time,residual_ux,residual_uy,residual_uz,residual_p,continuity_error,iterations_"
         "u,iterations_p";
  for (Index p : wall_patches) {
    const std::string& n = local.topology.patches[p].name;
    for (const char* part : {"pressure", "viscous"}) {
      for (const char* axis : {"x", "y", "z"})
        history_header << ",force_" << part << "_" << axis << "_" << n;
    }
  }
  if (sphere)
    history_header << ",cd,cd_pressure,cd_viscous,cy,cz";
  const bool overset = !solver.overset().role.empty();
  if (overset)
    history_header << ",fringe_imbalance";
  if (flow_solver.turbulence())
    history_header << ",residual_k,residual_omega,clipped_k_omega,euler_k_omega";
  if (mover)
    history_header << ",orphans,receptors,revived_cells,assembly_s";
  const bool check_contact = moving_overset && contact.n_pairs() > 0;
  for (std::size_t k = 0; check_contact && k < contact.n_pairs(); ++k)
    history_header << ",clearance_" << contact.pair_name(k);
  std::vector<Real> min_clearance(contact.n_pairs(), std::numeric_limits<Real>::infinity()),
      min_clearance_time(contact.n_pairs(), 0.0);
  for (const FreeBodySpec& spec : flow.bodies) {
    for (const char* q : {"x", "y", "z", "vx", "vy", "vz", "yaw_deg", "pitch_deg", "roll_deg", "X",
                          "Y", "Z", "K", "M", "N", "correctors", "increment"})
      history_header << ',' << spec.name << '_' << q;
    if (spec.subsystems) {
      for (const char* q : {"stern_planes_deg", "rudder_deg", "commanded_speed", "propeller_rps",
                            "X_propeller", "mass"})
        history_header << ',' << spec.name << '_' << q;
    }
  }
  history_header << "\n";

  log.info("flow: " + std::string(flow.pimple.steady ? "steady SIMPLE" : "transient PIMPLE") +
           ", " + std::to_string(comm.sum(std::int64_t{local.topology.n_owned_cells})) +
           " cells, nu " + fixed(flow.fluid.kinematic_viscosity) + " m^2/s");
  {
    // Where the walls' shear is second order: users comparing grids should
    // know which of their wall cells take the two-point difference.
    const std::array<Index, 2> walls = solver.second_order_wall_faces();
    const std::int64_t second = comm.sum(std::int64_t{walls[0]}),
                       all = comm.sum(std::int64_t{walls[1]});
    if (all > 0) {
      log.info("flow: viscous flux second order at " + std::to_string(second) + " of " +
               std::to_string(all) +
               " fixed-velocity faces (the others: sheared wall cells, turbulent runs, or "
               "solver.second_order_wall_gradient false)");
    }
  }
  PvdCollection series;
  const auto start = std::chrono::steady_clock::now();
  double time = 0;
  int step = 0;
  int outer_total = 0;
  long long pressure_iterations = 0;
  std::ostringstream history;
  std::vector<Real> history_t, history_cd, history_cl, history_dp;
  int first_step = 1;
  bool clipping_reported = false;
  Index max_orphans = 0;
  std::int64_t max_revived = 0;
  Real max_continuity = 0, max_fringe = 0, assembly_seconds = 0;
  if (options.restart_from) {
    const FlowRunProgress p =
        read_flow_checkpoint(*options.restart_from, solver, comm, moving_ghosts_until);
    if (p.step >= flow.steps) {
      throw InputError("the checkpoint in " + options.restart_from->string() + " is at step " +
                       std::to_string(p.step) + " and the case ends at step " +
                       std::to_string(flow.steps) + ": raise time.steps to go on");
    }
    first_step = p.step + 1;
    time = p.time;
    outer_total = p.outer_total;
    pressure_iterations = p.pressure_iterations;
    history << p.history_rows;
    history_t = p.sample_time;
    history_cd = p.sample_cd;
    history_cl = p.sample_cl;
    history_dp = p.sample_delta_p;
    max_continuity = p.max_continuity;
    max_fringe = p.max_fringe;
    max_orphans = static_cast<Index>(p.max_orphans);
    max_revived = p.max_revived;
    const std::string source = (*options.restart_from / "checkpoint").string();
    if (p.min_clearance.size() != min_clearance.size() ||
        p.body_records.size() != body_records.size()) {
      throw InputError(source + ": written by a run with " + std::to_string(p.body_records.size()) +
                       " free bodies and " + std::to_string(p.min_clearance.size()) +
                       " body pairs to keep apart; this case has " +
                       std::to_string(body_records.size()) + " and " +
                       std::to_string(min_clearance.size()));
    }
    min_clearance = p.min_clearance;
    min_clearance_time = p.min_clearance_time;
    body_records = p.body_records;
    restore_motion_state(p.motion_state, source, time, bodies, subsystems, trajectories,
                         mover ? &*mover : nullptr);
    if (SstModel* turbulence = flow_solver.turbulence()) {
      if (p.turbulence_state.empty()) {
        throw InputError(source + ": written by a laminar run; this case has turbulence.model " +
                         flow.turbulence.model);
      }
      BinaryReader in(p.turbulence_state, source);
      try {
        turbulence->read_checkpoint(in);
      } catch (const InputError& e) {
        throw InputError(source + ": " + e.what());
      }
      in.expect_end();
      solver.set_eddy_viscosity(turbulence->face_eddy_viscosity());
    } else if (!p.turbulence_state.empty()) {
      throw InputError(source + ": written by a run with a turbulence model; this case is laminar");
    }
    if (mover)
      flow_solver.match_overset_pattern();
    else if (motion)
      grid.transform = motion->displacement(time) * placement;
    // The checkpoint restored where the cells are; the wall distance (not
    // in it) follows from there and from where the walls are now.
    if (mover)
      flow_solver.grids_moved(mover->displacements(time));
    else if (motion)
      flow_solver.grids_moved({motion->displacement(time)});
    log.info("restart from " + options.restart_from->string() + ": step " + std::to_string(p.step) +
             ", t " + fixed(time));
  }
  auto progress_now = [&](int completed) {
    FlowRunProgress p;
    p.step = completed;
    p.time = time;
    p.outer_total = outer_total;
    p.pressure_iterations = pressure_iterations;
    p.history_rows = history.str();
    p.sample_time = history_t;
    p.sample_cd = history_cd;
    p.sample_cl = history_cl;
    p.sample_delta_p = history_dp;
    p.max_continuity = max_continuity;
    p.max_fringe = max_fringe;
    p.max_orphans = max_orphans;
    p.max_revived = max_revived;
    p.min_clearance = min_clearance;
    p.min_clearance_time = min_clearance_time;
    p.body_records = body_records;
    p.motion_state = motion_state(bodies, subsystems, mover ? &*mover : nullptr);
    if (const SstModel* turbulence = flow_solver.turbulence()) {
      BinaryWriter w;
      turbulence->write_checkpoint(w);
      p.turbulence_state = w.bytes();
    }
    p.moving_ghosts_until = moving_ghosts_until;
    return p;
  };
  auto checkpoint = [&](int completed) {
    write_flow_checkpoint(out.checkpoint(), solver, progress_now(completed), comm);
    // A restart builds its preconditioners afresh; so does the run that goes
    // on from here, or the two would part at solver tolerance.
    flow_solver.rebuild_preconditioners();
  };
  OuterIterationReport last;
  bool converged = false;
  bool stopped = false;  // by --stop-after, before the case's last step
  // A cylinder case records its force coefficients every step.
  const bool cylinder = flow.verification && flow.verification->type == "cylinder";
  CylinderReference cylinder_ref;
  Index cylinder_patch = -1;
  if (cylinder) {
    cylinder_ref = {flow.verification->diameter, flow.verification->speed, flow.verification->span,
                    flow.fluid.density, flow.verification->centre};
    cylinder_patch = local.topology.find_patch(flow.verification->wall_patch);
    if (cylinder_patch < 0) {
      throw InputError("verification.wall: grid '" + grid.name + "' has no patch '" +
                       flow.verification->wall_patch + "'");
    }
  }
  FlowState last_good = solver.state();
  double last_good_time = 0;
  // What a moving step costs besides the flow: moving the grids (swept
  // volumes, geometry, new matrices) and the bodies (loads, correctors).
  double motion_seconds = 0, body_seconds = 0;
  // Of which the turbulence model's wall distance (every move of the grids).
  double wall_distance_seconds = 0;
  long long wall_distance_updates = 0;
  auto since = [](std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  try {
    for (step = first_step; step <= flow.steps; ++step) {
      last_good = solver.state();
      last_good_time = time;
      OversetUpdate update;
      std::int64_t revived = 0;
      // The moving grids go from one set of displacements (from t = 0) to
      // another, where the motions (or the bodies' iterates) are at the end
      // of the step; the faces' swept volumes give the mesh-motion fluxes,
      // and an overset case is assembled again there.
      auto move_grids = [&](const std::vector<RigidTransform>& from,
                            const std::vector<RigidTransform>& to) {
        const auto t0 = std::chrono::steady_clock::now();
        if (mover) {
          mover->move_between(solver, from, to);
          try {
            update = mover->reassemble(time + flow.dt, solver.geometry(), solver.overset());
          } catch (const InputError& e) {
            throw NumericalError(std::string("overset assembly where the grids are at t = ") +
                                 fixed(time + flow.dt) + ": " + e.what());
          }
          revived = flow_solver.reconnect(std::move(update.rows), update.uncovered);
          max_orphans = std::max(max_orphans, update.orphans);
          max_revived = std::max(max_revived, revived);
          assembly_seconds += comm.max(update.seconds);
        } else if (motion) {
          const std::vector<Real> swept = swept_volumes(
              local.topology, transform_points(local.topology.points, from[0] * placement),
              transform_points(local.topology.points, to[0] * placement));
          solver.move_rigidly(to[0] * from[0].inverse(), swept);
          grid.transform = to[0] * placement;
        }
        // The walls have moved too: every cell's distance to them.
        const double distance_s = flow_solver.grids_moved(to);
        wall_distance_seconds += distance_s;
        ++wall_distance_updates;
        motion_seconds += since(t0) - update.seconds - distance_s;
      };
      auto displacements_at = [&](Real t) {
        return mover    ? mover->displacements(t)
               : motion ? std::vector<RigidTransform>{grid_motion.front()->displacement(t)}
                        : std::vector<RigidTransform>{};
      };
      const std::vector<RigidTransform> at_start = displacements_at(time);
      const auto predicted = std::chrono::steady_clock::now();
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        if (subsystems[b])
          subsystems[b]->steer(time, bodies[b]->state());
        trajectories[b]->set_iterate(time + flow.dt, bodies[b]->predict(flow.dt));
      }
      body_seconds += since(predicted);
      if (mover || motion)
        move_grids(at_start, displacements_at(time + flow.dt));
      if (frame) {
        // The frame's velocity and apparent force at the end of the step
        // (it does not rotate, so body and inertial axes agree).
        const BodyState f = frame->motion->state_at(time + flow.dt);
        const Vec3 a = f.attitude * Vec3(f.acceleration.head<3>());
        solver.set_frame_velocity(f.inertial_velocity());
        solver.set_body_force([a](const Vec3&) { return Vec3(-a); });
      }
      if (bodies.empty()) {
        last = solver.step(flow.dt);
      } else {
        // Flow outer iterations with the bodies corrected every
        // fluid_iterations of them (their grids moved and re-assembled
        // each time), until every body has converged and the flow has had
        // its outer iterations, the last after the last correction.
        solver.begin_step(flow.dt);
        std::vector<char> more(bodies.size(), 1);
        std::vector<CorrectorReport> reports(bodies.size());
        std::vector<Real> first_increment(bodies.size(), 0);
        int cap = flow.pimple.outer_iterations;
        for (const FreeBodySpec& spec : flow.bodies)
          cap = std::max(cap, spec.fluid_iterations * spec.integrator.max_correctors + 1);
        int velocity_iterations = 0, pressure_iterations = 0;
        for (int k = 0;; ++k) {
          const bool settled = std::none_of(more.begin(), more.end(), [](char m) { return m; });
          const bool final = (settled && k + 1 >= flow.pimple.outer_iterations) || k + 1 >= cap;
          last = solver.iterate(final);
          velocity_iterations += last.velocity_iterations;
          pressure_iterations += last.pressure_iterations;
          if (final)
            break;
          const std::vector<RigidTransform> from = displacements_at(time + flow.dt);
          bool corrected = false;
          for (std::size_t b = 0; b < bodies.size(); ++b) {
            if (!more[b] || (k + 1) % flow.bodies[b].fluid_iterations != 0)
              continue;
            const auto corrected_at = std::chrono::steady_clock::now();
            reports[b] = bodies[b]->correct(body_load(b, time + flow.dt));
            body_seconds += since(corrected_at);
            if (reports[b].iteration == 1)
              first_increment[b] = reports[b].velocity_increment;
            trajectories[b]->set_iterate(time + flow.dt, bodies[b]->state());
            more[b] = bodies[b]->wants_more_correctors(reports[b]);
            corrected = true;
          }
          if (corrected)
            move_grids(from, displacements_at(time + flow.dt));
        }
        last.velocity_iterations = velocity_iterations;
        last.pressure_iterations = pressure_iterations;
        for (std::size_t b = 0; b < bodies.size(); ++b) {
          BodyRunRecord& r = body_records[b];
          r.correctors += reports[b].iteration;
          if (!reports[b].converged) {
            ++r.unconverged_steps;
            // Corrections that grow instead of shrinking: the iteration
            // diverges (plain fixed point on a light body, appendix B).
            if (reports[b].iteration > 1 && reports[b].velocity_increment > first_increment[b])
              ++r.diverging_steps;
          }
          r.last_increment = reports[b].velocity_increment;
          bodies[b]->accept_step();
          if (subsystems[b])
            subsystems[b]->after_step(time + flow.dt, bodies[b]->state());
          r.max_sinking_speed =
              std::max(r.max_sinking_speed, bodies[b]->state().inertial_velocity().z());
          trajectories[b]->set_iterate(time + flow.dt, bodies[b]->state());
          trajectories[b]->accept_iterate();
        }
        solver.end_step();
      }
      time += flow.pimple.steady ? 1.0 : flow.dt;
      outer_total += flow.pimple.steady ? 1 : flow.pimple.outer_iterations;
      history << step << ',' << time << ',' << last.velocity_residual[0] << ','
              << last.velocity_residual[1] << ',' << last.velocity_residual[2] << ','
              << last.pressure_residual << ',' << last.continuity_error << ','
              << last.velocity_iterations << ',' << last.pressure_iterations;
      Vec3 sphere_fp, sphere_fv;
      bool sphere_forces = false;
      for (Index p : wall_patches) {
        Vec3 fp, fv;
        solver.patch_force(p, fp, fv);
        history << ',' << fp.x() << ',' << fp.y() << ',' << fp.z() << ',' << fv.x() << ',' << fv.y()
                << ',' << fv.z();
        if (p == sphere_patch) {
          sphere_fp = fp;
          sphere_fv = fv;
          sphere_forces = true;
        }
      }
      if (options.force_history) {
        Vec3 fp, fv;
        solver.patch_force(force_patch, fp, fv);
        options.force_history->emplace_back(time, fp + fv);
      }
      if (sphere) {
        if (!sphere_forces)  // a body patch of another type than wall
          solver.patch_force(sphere_patch, sphere_fp, sphere_fv);
        sphere_last = body_force_coefficients(sphere_fp, sphere_fv, sphere_ref);
        history << ',' << sphere_last.cd << ',' << sphere_last.cd_pressure << ','
                << sphere_last.cd_viscous << ',' << sphere_last.cy << ',' << sphere_last.cz;
      }
      if (overset)
        history << ',' << last.fringe_imbalance;
      if (flow_solver.turbulence()) {
        // k and ω are floored, never negative; the cells raised to their
        // floor in the step's last outer iteration are reported (issue 6),
        // and those whose time term fell back from BDF2 to Euler.
        const std::int64_t clipped = flow_solver.turbulence()->last_report().clipped;
        history << ',' << last.turbulence_residual[0] << ',' << last.turbulence_residual[1] << ','
                << clipped << ',' << flow_solver.turbulence()->last_report().euler_cells;
        if (clipped > 0 && !clipping_reported) {
          log.warn("turbulence: step " + std::to_string(step) + ": " + std::to_string(clipped) +
                   " cell(s) had k or omega raised to its floor (history.csv clipped_k_omega)");
          clipping_reported = true;
        }
      }
      if (mover) {
        history << ',' << update.orphans << ',' << update.receptors << ',' << revived << ','
                << comm.max(update.seconds);
      }
      // Clearance between the bodies where the step left them.
      std::optional<std::size_t> touching;
      std::vector<Real> gap;
      if (check_contact) {
        std::vector<RigidTransform> placed = placement_at_start;
        const std::vector<RigidTransform> d = mover->displacements(time);
        for (std::size_t g = 0; g < placed.size(); ++g)
          placed[g] = d[g] * placed[g];
        gap = contact.clearances(placed);
        for (std::size_t k = 0; k < gap.size(); ++k) {
          history << ',' << gap[k];
          if (gap[k] < min_clearance[k]) {
            min_clearance[k] = gap[k];
            min_clearance_time[k] = time;
          }
          if (gap[k] <= contact_limit && !touching)
            touching = k;
        }
      }
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        const BodyState& st = bodies[b]->state();
        const Vec3 v = st.inertial_velocity();
        const EulerAngles e = st.euler();
        const Real deg = 180.0 / std::numbers::pi;
        const Vec6 load = body_load(b, time);
        history << ',' << st.position.x() << ',' << st.position.y() << ',' << st.position.z() << ','
                << v.x() << ',' << v.y() << ',' << v.z() << ',' << e.yaw * deg << ','
                << e.pitch * deg << ',' << e.roll * deg;
        for (int k = 0; k < 6; ++k)
          history << ',' << load[k];
        history << ',' << body_records[b].correctors << ',' << body_records[b].last_increment;
        if (subsystems[b]) {
          const SubmarineSubsystems& sub = *subsystems[b];
          history << ',' << sub.deflections(time).stern_planes * deg << ','
                  << sub.deflections(time).rudder * deg << ',' << sub.commanded_speed(time) << ','
                  << sub.propeller_revolutions(time) << ',' << sub.propeller_load(time, st)(0)
                  << ',' << bodies[b]->integrator().mass_properties().mass;
        }
      }
      history << "\n";
      if (touching) {
        const std::size_t k = *touching;
        throw ContactError("bodies '" + contact.first(k) + "' and '" + contact.second(k) +
                           "' are in contact at t = " + fixed(time) + " s (step " +
                           std::to_string(step) + "): their surfaces are " + fixed(gap[k]) +
                           " m apart (assembly.contact_clearance " + fixed(contact_limit) + " m)");
      }
      max_continuity = std::max(max_continuity, last.continuity_error);
      max_fringe = std::max(max_fringe, last.fringe_imbalance);
      const Real worst = std::max({last.velocity_residual[0], last.velocity_residual[1],
                                   last.velocity_residual[2], last.pressure_residual});
      if (step == 1 || step % 10 == 0 || step == flow.steps) {
        log.info("step " + std::to_string(step) + " t " + fixed(time) + ": residuals u " +
                 fixed(last.velocity_residual[0], 3) + " v " + fixed(last.velocity_residual[1], 3) +
                 " w " + fixed(last.velocity_residual[2], 3) + " p " +
                 fixed(last.pressure_residual, 3) + ", continuity " +
                 fixed(last.continuity_error, 3) +
                 (overset ? ", fringe " + fixed(last.fringe_imbalance, 3) : std::string()) +
                 ", iterations u " + std::to_string(last.velocity_iterations) + " p " +
                 std::to_string(last.pressure_iterations));
      }
      pressure_iterations += last.pressure_iterations;
      if (cylinder) {
        Real cd, cl;
        cylinder_force_coefficients(solver, cylinder_patch, cylinder_ref, cd, cl);
        history_t.push_back(time);
        history_cd.push_back(cd);
        history_cl.push_back(cl);
        if (!flow.pimple.steady && flow.verification->pressure_probes.size() == 2) {
          const auto& probes = flow.verification->pressure_probes;
          history_dp.push_back(flow.fluid.density *
                               (wall_pressure_near(solver, cylinder_patch, probes[0], comm) -
                                wall_pressure_near(solver, cylinder_patch, probes[1], comm)));
        }
      }
      if (write_vtk && vtk_interval > 0 && step % vtk_interval == 0) {
        write_fields(out.vtk(), grid.name, points_at(time), local, solver.state(), solver.overset(),
                     flow_solver.turbulence(), comm, series, time, step);
      }
      if (comm.rank() == 0 && (step % 20 == 0))
        write_file_atomically(out.root() / "history.csv", history_header.str() + history.str());
      if (options.checkpoint_interval > 0 && step % options.checkpoint_interval == 0 &&
          step < flow.steps)
        checkpoint(step);
      if (options.stop_after > 0 && step - first_step + 1 >= options.stop_after &&
          step < flow.steps) {
        stopped = true;
        log.info("stopping after step " + std::to_string(step) + " (--stop-after " +
                 std::to_string(options.stop_after) + "); --restart " + out.root().string() +
                 " continues");
        break;
      }
      if (flow.pimple.steady && worst < flow.steady_tolerance) {
        converged = true;
        log.info("converged: every residual below " + fixed(flow.steady_tolerance, 3) + " after " +
                 std::to_string(step) + " iterations");
        break;
      }
    }
  } catch (const ContactError& e) {
    // The state where they touched, for ParaView and the history.
    if (comm.rank() == 0)
      write_file_atomically(out.root() / "history.csv", history_header.str() + history.str());
    PvdCollection contact_series;
    write_fields(out.vtk(), grid.name + "_contact", points_at(time), local, solver.state(),
                 solver.overset(), flow_solver.turbulence(), comm, contact_series, time, step);
    throw ContactError(std::string(e.what()) + "; the fields are in " +
                       (out.vtk() / (grid.name + "_contact_flow.pvd")).string());
  } catch (const NumericalError& e) {
    // Keep the state before the failing step, where ParaView can find it.
    if (comm.rank() == 0)
      write_file_atomically(out.root() / "history.csv", history_header.str() + history.str());
    PvdCollection last_series;
    write_fields(out.vtk(), grid.name + "_last_good", points_at(last_good_time), local, last_good,
                 solver.overset(), flow_solver.turbulence(), comm, last_series, last_good_time,
                 step - 1);
    throw NumericalError(std::string(e.what()) + " at step " + std::to_string(step) + " (t = " +
                         fixed(time) + "); the last good fields (step " + std::to_string(step - 1) +
                         ") are in " + (out.vtk() / (grid.name + "_last_good_flow.pvd")).string());
  }
  const double wall =
      comm.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (comm.rank() == 0)
    write_file_atomically(out.root() / "history.csv", history_header.str() + history.str());
  checkpoint(std::min(step, flow.steps));
  if (write_vtk)
    write_fields(out.vtk(), grid.name, points_at(time), local, solver.state(), solver.overset(),
                 flow_solver.turbulence(), comm, series, time, std::min(step, flow.steps));

  Json j = Json::object();
  j["solver"] = flow.pimple.steady ? "SIMPLE" : "PIMPLE";
  j["steps"] = std::min(step, flow.steps);
  j["time"] = time;
  j["converged"] = converged;
  if (stopped)
    j["stopped_after_step"] = step;
  j["final_residual_u"] = last.velocity_residual[0];
  j["final_residual_v"] = last.velocity_residual[1];
  j["final_residual_p"] = last.pressure_residual;
  if (flow_solver.turbulence())
    j["final_clipped_k_omega"] =
        static_cast<long long>(flow_solver.turbulence()->last_report().clipped);
  j["final_continuity_error"] = last.continuity_error;
  j["max_continuity_error"] = max_continuity;
  if (overset) {
    // Net flux through each grid's fringe over the flux through it: mass the
    // interpolation makes or loses between grids (fv/FringeBalance.hpp).
    Json fringe = Json::array();
    const std::vector<ZoneMassBalance>& zones = solver.fringe_balance();
    for (std::size_t k = 0; k < zones.size(); ++k) {
      const ZoneMassBalance& b = zones[k];
      Json z = Json::object();
      if (options.assembly && k < options.assembly->descriptors.size())
        z["grid"] = options.assembly->descriptors[k].name;
      z["net_flux"] = b.fringe_net;
      z["flux_through"] = b.fringe_total;
      z["relative"] = b.relative_imbalance();
      fringe.push_back(z);
    }
    j["fringe_mass_balance"] = fringe;
    j["max_fringe_imbalance"] = max_fringe;
  }
  if (check_contact) {
    Json list = Json::array();
    for (std::size_t k = 0; k < contact.n_pairs(); ++k) {
      Json o = Json::object();
      Json names = Json::array();
      names.push_back(contact.first(k));
      names.push_back(contact.second(k));
      o["bodies"] = names;
      o["clearance"] = min_clearance[k];
      o["time"] = min_clearance_time[k];
      list.push_back(o);
    }
    j["min_clearance"] = list;
  }
  if (mover) {
    // Re-assembly every step: the worst it met and what it cost.
    const int steps_run = std::max(1, std::min(step, flow.steps) - first_step + 1);
    j["max_orphans"] = static_cast<long long>(max_orphans);
    j["max_revived_cells"] = static_cast<long long>(max_revived);
    j["assembly_s_per_step"] = assembly_seconds / steps_run;
  }
  const GridMotion* first_motion = motion ? &*motion : nullptr;
  std::string moving_grid;
  for (std::size_t g = 0; mover && g < grid_motion.size() && !first_motion; ++g) {
    first_motion = grid_motion[g];
    moving_grid = options.assembly->descriptors[g].name;
  }
  if (first_motion) {
    // Where the motion has taken the (first moving) grid's body at the end:
    // its reference point and attitude (the seed's Euler angles).
    const BodyState body = first_motion->motion->state_at(time);
    const EulerAngles e = body.euler();
    const Real deg = 180.0 / std::numbers::pi;
    Json m = Json::object();
    m["type"] = first_motion->type;
    if (!moving_grid.empty())
      m["grid"] = moving_grid;
    Json position = Json::array();
    for (int k = 0; k < 3; ++k)
      position.push_back(body.position[k]);
    m["position"] = position;
    m["yaw_deg"] = e.yaw * deg;
    m["pitch_deg"] = e.pitch * deg;
    m["roll_deg"] = e.roll * deg;
    j["motion"] = m;
  }
  if (!bodies.empty()) {
    Json list = Json::array();
    // The records span the whole run, restarts included.
    const int steps_taken = std::max(1, std::min(step, flow.steps));
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const BodyState& st = bodies[b]->state();
      const EulerAngles e = st.euler();
      const Real deg = 180.0 / std::numbers::pi;
      Json o = Json::object();
      o["name"] = flow.bodies[b].name;
      Json position = Json::array(), velocity = Json::array();
      const Vec3 v = st.inertial_velocity();
      for (int k = 0; k < 3; ++k) {
        position.push_back(st.position[k]);
        velocity.push_back(v[k]);
      }
      o["position"] = position;
      o["velocity"] = velocity;
      o["yaw_deg"] = e.yaw * deg;
      o["pitch_deg"] = e.pitch * deg;
      o["roll_deg"] = e.roll * deg;
      o["corrector"] = flow.bodies[b].integrator.corrector;
      o["correctors_per_step"] = static_cast<double>(body_records[b].correctors) / steps_taken;
      o["unconverged_steps"] = body_records[b].unconverged_steps;
      o["diverging_steps"] = body_records[b].diverging_steps;
      o["max_sinking_speed"] = body_records[b].max_sinking_speed;
      o["mass_properties"] = mass_properties_json(bodies[b]->integrator().mass_properties());
      list.push_back(o);
    }
    j["bodies"] = list;
  }
  if (mover || motion || !bodies.empty()) {
    // One moving step's cost, split (slowest rank of each part, per step).
    const int steps_run = std::max(1, std::min(step, flow.steps) - first_step + 1);
    const double motion_s = comm.max(motion_seconds), body_s = comm.max(body_seconds),
                 distance_s = comm.max(wall_distance_seconds);
    Json c = Json::object();
    c["total_s"] = wall / steps_run;
    c["assembly_s"] = assembly_seconds / steps_run;
    c["grid_motion_s"] = motion_s / steps_run;
    c["bodies_s"] = body_s / steps_run;
    c["flow_s"] = (wall - assembly_seconds - motion_s - body_s - distance_s) / steps_run;
    if (flow_solver.turbulence()) {
      // The turbulence model's distance to the walls where they moved: the
      // step's share, and one update's (every predictor and corrector move).
      c["wall_distance_s"] = distance_s / steps_run;
      c["wall_distance_s_per_update"] =
          distance_s / static_cast<double>(std::max(1LL, wall_distance_updates));
    }
    c["assembly_fraction"] = wall > 0 ? assembly_seconds / wall : 0.0;
    j["step_cost"] = c;
  }
  j["time_loop_wall_s"] = wall;
  j["pressure_iterations_per_step"] =
      static_cast<double>(pressure_iterations) / std::max(1, std::min(step, flow.steps));
  const double cells = static_cast<double>(comm.sum(std::int64_t{local.topology.n_owned_cells}));
  j["us_per_cell_per_outer_iteration"] = outer_total > 0 ? 1e6 * wall / (cells * outer_total) : 0.0;
  if (cylinder && flow.verification->pressure_probes.size() == 2) {
    const auto& probes = flow.verification->pressure_probes;
    j["delta_p"] =
        flow.fluid.density * (wall_pressure_near(solver, cylinder_patch, probes[0], comm) -
                              wall_pressure_near(solver, cylinder_patch, probes[1], comm));
    log.info("cylinder: pressure difference between the probes " +
             fixed(j.at("delta_p").number(), 5) + " Pa");
  }
  if (cylinder && flow.pimple.steady) {
    j["cd"] = history_cd.back();
    j["cl"] = history_cl.back();
    j["recirculation_length"] = recirculation_length(solver, cylinder_ref, comm);
    log.info("cylinder: Cd " + fixed(history_cd.back(), 4) + ", Cl " + fixed(history_cl.back(), 3) +
             ", recirculation length L/D " + fixed(j.at("recirculation_length").number(), 4));
  } else if (cylinder) {
    SheddingStatistics st;
    if (shedding_statistics(history_t, history_cd, history_cl, flow.verification->analysis_start,
                            cylinder_ref, st, history_dp)) {
      j["cd_mean"] = st.cd_mean;
      j["cd_max"] = st.cd_max;
      j["cl_amplitude"] = st.cl_amplitude;
      j["cl_max"] = st.cl_max;
      j["cl_rms"] = st.cl_rms;
      j["strouhal"] = st.strouhal;
      j["shedding_periods"] = st.periods;
      if (!history_dp.empty()) {
        // Schäfer & Turek's periodic Δp: half a period after a lift maximum.
        j["delta_p_final"] = j.at("delta_p").number();
        j["delta_p"] = st.delta_p_half_period;
        log.info("cylinder: Cd max " + fixed(st.cd_max, 4) + ", Cl max " + fixed(st.cl_max, 4) +
                 ", pressure difference half a period after the lift maximum " +
                 fixed(st.delta_p_half_period, 4) + " Pa");
      }
      log.info("cylinder: mean Cd " + fixed(st.cd_mean, 4) + ", Cl amplitude " +
               fixed(st.cl_amplitude, 4) + ", St " + fixed(st.strouhal, 4) + " over " +
               std::to_string(st.periods) + " periods");
    } else {
      log.warn("cylinder: fewer than two shedding periods after t = " +
               fixed(flow.verification->analysis_start) + "; no Strouhal number");
    }
  }
  if (sphere) {
    // Steady: the last iterate; transient: the last step.
    j["cd"] = sphere_last.cd;
    j["cd_pressure"] = sphere_last.cd_pressure;
    j["cd_viscous"] = sphere_last.cd_viscous;
    j["cy"] = sphere_last.cy;
    j["cz"] = sphere_last.cz;
    const Real reynolds =
        flow.verification->speed * flow.verification->diameter / flow.fluid.kinematic_viscosity;
    j["reynolds"] = reynolds;
    std::string reference;
    if (const auto cd_ref = sphere_drag_correlation(reynolds)) {
      j["cd_correlation"] = *cd_ref;
      reference = " (Clift, Grace & Weber " + fixed(*cd_ref, 4) + ")";
    }
    log.info("sphere: Re " + fixed(reynolds, 5) + ", Cd " + fixed(sphere_last.cd, 4) +
             " = pressure " + fixed(sphere_last.cd_pressure, 4) + " + viscous " +
             fixed(sphere_last.cd_viscous, 4) + reference + ", lateral Cy " +
             fixed(sphere_last.cy, 3) + " Cz " + fixed(sphere_last.cz, 3));
  }
  if (flow.verification && flow.verification->type == "uniform-flow") {
    // A uniform stream is an exact solution: every solved or interpolated cell
    // must keep it (free-stream preservation across the overset coupling).
    const Real speed = flow.free_stream.norm();
    if (!(speed > 0))
      throw InputError("verification.type uniform-flow needs a non-zero flow.free_stream");
    const FlowState& st = solver.state();
    Real worst = 0;
    for (Index c = 0; c < local.topology.n_owned_cells; ++c) {
      if (!solver.overset().role.empty() && solver.overset().role[c] == OversetRole::hole)
        continue;
      const Vec3 u(st.velocity[0].cells[c], st.velocity[1].cells[c], st.velocity[2].cells[c]);
      worst = std::max(worst, (u - flow.free_stream).norm());
    }
    j["max_velocity_deviation"] = comm.max(worst) / speed;
    log.info("uniform flow: max |u - U| / |U| = " +
             fixed(j.at("max_velocity_deviation").number(), 3));
  }
  if (flow.verification && flow.verification->type == "settling-sphere") {
    // ten Cate et al.'s u_inf: the largest settling speed, reached before
    // the bottom slows the sphere.
    const auto it =
        std::find_if(flow.bodies.begin(), flow.bodies.end(),
                     [&](const FreeBodySpec& b) { return b.name == flow.verification->body; });
    if (it == flow.bodies.end()) {
      throw InputError("verification.body: no free body '" + flow.verification->body +
                       "' in bodies:");
    }
    const Real u =
        body_records[static_cast<std::size_t>(it - flow.bodies.begin())].max_sinking_speed;
    const Real ref = flow.verification->reference_velocity;
    j["terminal_velocity"] = u;
    j["reference_velocity"] = ref;
    j["terminal_velocity_error"] = (u - ref) / ref;
    log.info("settling sphere: terminal velocity " + fixed(u, 5) + " m/s, measured " +
             fixed(ref, 5) + " m/s (" + fixed(100 * (u - ref) / ref, 3) + " %)");
  }
  if (flow.verification && flow.verification->type == "flat-plate") {
    const VerificationSpec& v = *flow.verification;
    const Index plate = local.topology.find_patch(v.wall_patch);
    if (plate < 0)
      throw InputError("verification.wall: the grids have no patch '" + v.wall_patch + "'");
    const Real cf =
        skin_friction_at(solver, plate, v.station, flow.fluid.kinematic_viscosity, v.speed, comm);
    const Real cd =
        plate_drag_coefficient(solver, plate, flow.fluid.density, v.speed, v.length, v.span);
    j["cf_station"] = v.station;
    j["y_plus_at_station"] =
        wall_y_plus_at(solver, plate, v.station, flow.fluid.kinematic_viscosity, comm);
    j["cf_at_0p97"] = cf;
    j["cd_plate"] = cd;
    put_wall_y_plus(wall_y_plus_range(solver, plate, flow.fluid.kinematic_viscosity, comm), j);
    std::string compared;
    if (v.reference_cf > 0) {
      j["reference_cf"] = v.reference_cf;
      j["cf_error"] = (cf - v.reference_cf) / v.reference_cf;
      compared += " (reference " + fixed(v.reference_cf, 6) + ", " +
                  fixed(100 * (cf - v.reference_cf) / v.reference_cf, 3) + " %)";
    }
    if (v.reference_cd > 0) {
      j["reference_cd"] = v.reference_cd;
      j["cd_error"] = (cd - v.reference_cd) / v.reference_cd;
    }
    log.info("flat plate: Cf at x = " + fixed(v.station, 5) + " is " + fixed(cf, 6) + compared +
             ", first-cell y+ there " + fixed(j.at("y_plus_at_station").number(), 3) +
             ", plate Cd " + fixed(cd, 6) +
             (v.reference_cd > 0
                  ? " (reference " + fixed(v.reference_cd, 6) + ", " +
                        fixed(100 * (cd - v.reference_cd) / v.reference_cd, 3) + " %)"
                  : std::string()));
  }
  if (flow.verification && flow.verification->type == "resistance") {
    // C_T = drag / (½ ρ U² S), the drag along the free stream.
    const VerificationSpec& v = *flow.verification;
    const Index hull = local.topology.find_patch(v.wall_patch);
    if (hull < 0)
      throw InputError("verification.wall: the grids have no patch '" + v.wall_patch + "'");
    if (!(flow.free_stream.norm() > 0))
      throw InputError("verification.type resistance needs a non-zero flow.free_stream");
    const Vec3 along = flow.free_stream.normalized();
    Vec3 fp, fv;
    solver.patch_force(hull, fp, fv);
    const Real q = 0.5 * flow.fluid.density * v.speed * v.speed * v.area;
    const Real ct = (fp + fv).dot(along) / q;
    j["ct"] = ct;
    j["ct_friction"] = fv.dot(along) / q;
    j["ct_pressure"] = fp.dot(along) / q;
    j["resistance_n"] = (fp + fv).dot(along);
    const WallYPlusRange y_plus =
        wall_y_plus_range(solver, hull, flow.fluid.kinematic_viscosity, comm);
    put_wall_y_plus(y_plus, j);
    auto percent = [&](const char* key) { return fixed(100 * j.at(key).number(), 3) + " %"; };
    std::string line = "resistance: Ct " + fixed(ct, 5) + " = friction " +
                       fixed(j.at("ct_friction").number(), 5) + " + pressure " +
                       fixed(j.at("ct_pressure").number(), 5);
    if (v.reference_ct > 0) {
      j["ct_reference"] = v.reference_ct;
      j["ct_error"] = (ct - v.reference_ct) / v.reference_ct;
      line += " (measured " + fixed(v.reference_ct, 5) + ", " + percent("ct_error") + ")";
    }
    if (v.length > 0) {
      const Real reynolds = v.speed * v.length / flow.fluid.kinematic_viscosity;
      const Real cf = ittc1957_friction(reynolds);
      j["reynolds"] = reynolds;
      j["cf_ittc57"] = cf;
      j["ct_over_cf_ittc57"] = ct / cf;
      line += "; Re " + fixed(reynolds, 4) + ", ITTC-1957 C_F " + fixed(cf, 6) + ", C_T / C_F " +
              fixed(j.at("ct_over_cf_ittc57").number(), 4);
      if (v.form_factor > 0) {
        const Real predicted = v.form_factor * cf;
        j["form_factor"] = v.form_factor;
        j["ct_ittc57"] = predicted;
        j["ct_ittc57_error"] = (ct - predicted) / predicted;
        line += ", (1 + k) C_F " + fixed(predicted, 6) + " (" + percent("ct_ittc57_error") + ")";
      }
    }
    log.info(line + "; first-cell y+ " + fixed(y_plus.min, 3) + " to " + fixed(y_plus.max, 3) +
             ", mean " + fixed(y_plus.mean, 3));
  }
  if (flow.verification && flow.verification->type == "ghia-cavity") {
    const GhiaComparison g =
        compare_with_ghia(solver, options.case_directory / flow.verification->data_file,
                          flow.verification->reynolds, comm);
    j["ghia_max_abs_error_u"] = g.max_abs_error_u;
    j["ghia_max_abs_error_v"] = g.max_abs_error_v;
    log.info("Ghia et al. (1982) Re " + std::to_string(flow.verification->reynolds) +
             ": max |u - u_ref| " + fixed(g.max_abs_error_u, 3) + ", max |v - v_ref| " +
             fixed(g.max_abs_error_v, 3));
  }
  return j;
}

}  // namespace oversea
