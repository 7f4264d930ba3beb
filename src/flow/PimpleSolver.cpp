#include "flow/PimpleSolver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/Error.hpp"
#include "mesh/HaloExchange.hpp"

namespace oversea {
namespace {

// OpenFOAM's scale-free residual: Σ|b − Ax| / Σ(|Ax − Ax̄| + |b − Ax̄|), with x̄ the
// mean of x; 1 at a start from nothing, 0 at convergence.
Real normalised_residual(const Communicator& comm, const FvGeometry& g, const FaceMatrix& m,
                         const std::vector<Real>& x) {
  const std::vector<Real> offdiag = off_diagonal_product(g, m, x);
  std::vector<Real> row_sum(m.diagonal);
  for (Index f = 0; f < g.n_internal_faces; ++f) {
    row_sum[g.owner[f]] += m.upper[f];
    if (g.neighbour[f] < g.n_owned_cells)
      row_sum[g.neighbour[f]] += m.lower[f];
  }
  Real sum_x = 0;
  for (Index c = 0; c < g.n_owned_cells; ++c)
    sum_x += x[c];
  const Real mean =
      comm.sum(sum_x) / static_cast<Real>(comm.sum(static_cast<std::int64_t>(g.n_owned_cells)));
  Real res = 0, norm = 0;
  for (Index c = 0; c < g.n_owned_cells; ++c) {
    const Real ax = m.diagonal[c] * x[c] + offdiag[c];
    const Real ax_mean = row_sum[c] * mean;
    res += std::abs(m.source[c] - ax);
    norm += std::abs(ax - ax_mean) + std::abs(m.source[c] - ax_mean);
  }
  return comm.sum(res) / (comm.sum(norm) + 1e-20);
}

// Whether face k of patch p has a prescribed pressure (fixed value, or a
// linear condition without dependence on the cell value).
bool pressure_fixed_at(const ScalarField& p, Index patch, Index k) {
  const PatchBc& bc = p.bcs[patch];
  if (bc.kind == BcKind::fixed_value)
    return true;
  return bc.kind == BcKind::linear && bc.internal[k] == 0.0;
}

Real face_interpolate(const FvGeometry& g, const std::vector<Real>& v, Index f) {
  return g.weight[f] * v[g.owner[f]] + (1 - g.weight[f]) * v[g.neighbour[f]];
}

}  // namespace

PimpleSolver::PimpleSolver(const Communicator& comm, const LocalMesh& mesh,
                           const PimpleOptions& options, const FluidProperties& fluid,
                           std::vector<std::unique_ptr<FlowBoundary>> boundaries,
                           ScalarSolver momentum_solver, ScalarSolver pressure_solver)
    : m_comm(comm),
      m_mesh(mesh),
      m_geometry(make_fv_geometry(mesh)),
      m_options(options),
      m_fluid(fluid),
      m_boundaries(std::move(boundaries)),
      m_momentum_solver(std::move(momentum_solver)),
      m_pressure_solver(std::move(pressure_solver)),
      m_ls(make_least_squares_weights(m_geometry)) {
  // The pressure's stencil leaves out walls and inlets (see pressure_gradient).
  std::vector<bool> use_patch;
  for (const auto& b : m_boundaries)
    use_patch.push_back(!b->fixes_flux() || !b->extrapolates_pressure());
  m_pressure_ls = make_least_squares_weights(m_geometry, use_patch);
  if (m_boundaries.size() != m_geometry.patches.size()) {
    throw std::logic_error("PimpleSolver: one boundary condition per patch is required");
  }
  bool fixed = false;
  for (const auto& b : m_boundaries)
    fixed = fixed || b->fixes_pressure();
  // Every rank must agree, or the reference would be set on some ranks only.
  m_needs_reference = m_comm.max(fixed ? 1.0 : 0.0) == 0.0;
  for (Index c = 0; c < mesh.topology.n_owned_cells; ++c) {
    if (mesh.topology.cell_global_ids[c] == 0)
      m_reference_cell = c;
  }
  initialise(Vec3::Zero(), 0.0);
}

void PimpleSolver::set_overset(OversetRows rows) {
  if (!rows.role.empty() && rows.role.size() != static_cast<std::size_t>(m_geometry.n_cells))
    throw std::logic_error("PimpleSolver::set_overset: roles for another mesh");
  m_overset = std::move(rows);
  if (m_overset.role.empty())
    return;
  choose_reference_cell();
  for (int i = 0; i < 3; ++i) {
    interpolate_receptors(m_overset, m_state.velocity[i].cells);
    m_old[i] = m_old_old[i] = m_state.velocity[i].cells;
  }
}

void PimpleSolver::choose_reference_cell() {
  // The reference cell must be solved by the flow equations.
  GlobalIndex mine = std::numeric_limits<GlobalIndex>::max();
  for (Index c = 0; c < m_geometry.n_owned_cells; ++c) {
    if (m_overset.is_field(c))
      mine = std::min(mine, m_mesh.topology.cell_global_ids[c]);
  }
  const double lowest = m_comm.min(static_cast<double>(mine));
  m_reference_cell = -1;
  for (Index c = 0; c < m_geometry.n_owned_cells; ++c) {
    if (static_cast<double>(m_mesh.topology.cell_global_ids[c]) == lowest)
      m_reference_cell = c;
  }
}

Index PimpleSolver::reconnect(OversetRows rows, const OversetRows& uncovered) {
  const FvGeometry& g = m_geometry;
  if (rows.role.size() != static_cast<std::size_t>(g.n_cells) ||
      m_overset.role.size() != rows.role.size())
    throw std::logic_error("PimpleSolver::reconnect: roles for another mesh, or no overset yet");
  std::vector<char> revived(static_cast<std::size_t>(g.n_cells), 0);
  for (Index c = 0; c < g.n_cells; ++c)
    revived[c] = m_overset.role[c] == OversetRole::hole && rows.role[c] != OversetRole::hole;
  m_overset = std::move(rows);
  choose_reference_cell();
  Index n_revived = 0;
  for (Index c = 0; c < g.n_owned_cells; ++c)
    n_revived += revived[c];
  // Uncovered field cells first: receptors may take them as donors.
  auto fill = [&](std::vector<Real>& x) {
    interpolate_selected(uncovered, revived, x);
    exchange(x);
    interpolate_selected(m_overset, revived, x);
    exchange(x);
  };
  // Every level (inside a step, after a body's correction, the step reads
  // all three).
  for (int i = 0; i < 3; ++i) {
    fill(m_state.velocity[i].cells);
    fill(m_old[i]);
    fill(m_old_old[i]);
    interpolate_receptors(m_overset, m_state.velocity[i].cells);
    exchange(m_state.velocity[i].cells);
  }
  fill(m_state.pressure.cells);
  // A revived cell's faces carried fluxes of no flow; both levels the next
  // step's time correction reads (the current one becomes the old one) are
  // set to the face velocity's flux.
  auto face_flux = [&](const std::array<std::vector<Real>, 3>& u, Index f) {
    Vec3 uf;
    for (int i = 0; i < 3; ++i) {
      uf[i] = f < g.n_internal_faces ? face_interpolate(g, u[i], f) : u[i][g.owner[f]];
    }
    return uf.dot(g.area[f]);
  };
  std::array<std::vector<Real>, 3> current;
  for (int i = 0; i < 3; ++i)
    current[i] = m_state.velocity[i].cells;
  for (Index f = 0; f < g.n_faces; ++f) {
    const bool touched = revived[g.owner[f]] || (f < g.n_internal_faces && revived[g.neighbour[f]]);
    if (!touched)
      continue;
    m_state.flux[f] = face_flux(current, f);
    m_old_flux[f] = face_flux(m_old, f);
    if (!m_old_old_flux.empty())
      m_old_old_flux[f] = face_flux(m_old_old, f);
  }
  return n_revived;
}

void PimpleSolver::impose_overset(const std::vector<Real>& x, FaceMatrix& m) const {
  impose_overset_rows(m_overset, x, m_geometry.n_owned_cells, m_geometry.n_internal_faces,
                      m_geometry.owner, m_geometry.neighbour, m);
}

void PimpleSolver::initialise(const Vec3& velocity, Real pressure) {
  initialise([&](const Vec3&) { return velocity; }, [&](const Vec3&) { return pressure; });
}

void PimpleSolver::initialise(const std::function<Vec3(const Vec3&)>& velocity,
                              const std::function<Real(const Vec3&)>& pressure) {
  const FvGeometry& g = m_geometry;
  for (int i = 0; i < 3; ++i)
    m_state.velocity[i] = ScalarField::uniform(g, 0.0);
  m_state.pressure = ScalarField::uniform(g, 0.0);
  for (Index c = 0; c < g.n_cells; ++c) {
    const Vec3 u = velocity(g.cell_centre[c]);
    for (int i = 0; i < 3; ++i)
      m_state.velocity[i].cells[c] = u[i];
    m_state.pressure.cells[c] = pressure(g.cell_centre[c]);
  }
  update_boundaries();
  m_state.flux.assign(g.n_faces, 0.0);
  for (Index f = 0; f < g.n_faces; ++f) {
    Vec3 uf;
    for (int i = 0; i < 3; ++i) {
      uf[i] = f < g.n_internal_faces ? face_interpolate(g, m_state.velocity[i].cells, f)
                                     : m_state.velocity[i].boundary[g.boundary_index(f)];
    }
    m_state.flux[f] = uf.dot(g.area[f]);
  }
  for (int i = 0; i < 3; ++i)
    m_old[i] = m_old_old[i] = m_state.velocity[i].cells;
  m_old_flux = m_old_old_flux = m_state.flux;
  m_steps_taken = 0;
  m_time = 0;
  m_state.time = 0;
}

namespace {

void write_field(BinaryWriter& out, const ScalarField& phi) {
  out.vector(phi.cells);
  out.vector(phi.boundary);
  for (const PatchBc& bc : phi.bcs)
    out.vector(bc.value);
}

void read_field(BinaryReader& in, ScalarField& phi, const std::string& name) {
  in.vector_into(phi.cells, name + " (cells)");
  in.vector_into(phi.boundary, name + " (boundary faces)");
  for (std::size_t p = 0; p < phi.bcs.size(); ++p)
    in.vector_into(phi.bcs[p].value, name + " (patch " + std::to_string(p) + ")");
}

// Eigen's vectors are not trivially copyable: written as their components.
void write_vectors(BinaryWriter& out, const std::vector<Vec3>& v) {
  std::vector<Real> flat(3 * v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    for (int i = 0; i < 3; ++i)
      flat[3 * k + i] = v[k][i];
  out.vector(flat);
}

void read_vectors(BinaryReader& in, std::vector<Vec3>& v, const std::string& name) {
  std::vector<Real> flat(3 * v.size());
  in.vector_into(flat, name + " (components)");
  for (std::size_t k = 0; k < v.size(); ++k)
    v[k] = Vec3(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);
}

}  // namespace

void PimpleSolver::write_checkpoint(BinaryWriter& out) const {
  out.tag("pimple-state-v3");
  out.value(static_cast<std::int64_t>(m_mesh.topology.n_cells()));
  out.value(static_cast<std::int64_t>(m_mesh.topology.n_faces()));
  out.value(static_cast<std::int64_t>(m_steps_taken));
  out.value(m_time);
  out.value(m_state.time);
  for (int i = 0; i < 3; ++i)
    write_field(out, m_state.velocity[i]);
  write_field(out, m_state.pressure);
  out.vector(m_state.flux);
  for (int i = 0; i < 3; ++i) {
    out.vector(m_old[i]);
    out.vector(m_old_old[i]);
  }
  out.vector(m_old_flux);
  out.vector(m_old_old_flux);
  // Moved grids: where the cells are now (the geometry, moved step by step,
  // is not recomputed, so a restart gets the very same bits), the last
  // step's swept volumes (BDF2 mesh fluxes) and the coupling of the last
  // re-assembly.
  out.value(static_cast<std::int8_t>(m_moved));
  if (!m_moved)
    return;
  const FvGeometry& g = m_geometry;
  write_vectors(out, g.cell_centre);
  write_vectors(out, g.area);
  write_vectors(out, g.face_centre);
  write_vectors(out, g.delta);
  write_vectors(out, g.non_orthogonal);
  out.vector(m_swept_old);
  out.vector(m_overset.role);
  out.vector(m_overset.receptors);
  out.vector(m_overset.donor_offsets);
  out.vector(m_overset.donors);
  out.vector(m_overset.weights);
  out.vector(m_overset.outranked);
}

void PimpleSolver::read_checkpoint(BinaryReader& in) {
  in.expect_tag("pimple-state-v3");
  const auto cells = in.value<std::int64_t>();
  const auto faces = in.value<std::int64_t>();
  if (cells != m_mesh.topology.n_cells() || faces != m_mesh.topology.n_faces()) {
    throw InputError("checkpoint of a grid part with " + std::to_string(cells) + " cells and " +
                     std::to_string(faces) + " faces; this rank has " +
                     std::to_string(m_mesh.topology.n_cells()) + " and " +
                     std::to_string(m_mesh.topology.n_faces()) +
                     " (another grid, resolution or partition)");
  }
  m_steps_taken = static_cast<int>(in.value<std::int64_t>());
  m_time = in.value<Real>();
  m_state.time = in.value<Real>();
  static const char* names[3] = {"velocity x", "velocity y", "velocity z"};
  for (int i = 0; i < 3; ++i)
    read_field(in, m_state.velocity[i], names[i]);
  read_field(in, m_state.pressure, "pressure");
  in.vector_into(m_state.flux, "face flux");
  for (int i = 0; i < 3; ++i) {
    m_old[i].resize(m_state.velocity[i].cells.size());
    m_old_old[i].resize(m_state.velocity[i].cells.size());
    in.vector_into(m_old[i], std::string(names[i]) + " (previous step)");
    in.vector_into(m_old_old[i], std::string(names[i]) + " (step before)");
  }
  m_old_flux.resize(m_state.flux.size());
  m_old_old_flux.resize(m_state.flux.size());
  in.vector_into(m_old_flux, "face flux (previous step)");
  in.vector_into(m_old_old_flux, "face flux (step before)");
  m_moved = in.value<std::int8_t>() != 0;
  if (!m_moved)
    return;
  FvGeometry& g = m_geometry;
  read_vectors(in, g.cell_centre, "cell centres");
  read_vectors(in, g.area, "face areas");
  read_vectors(in, g.face_centre, "face centres");
  read_vectors(in, g.delta, "cell-to-cell vectors");
  read_vectors(in, g.non_orthogonal, "non-orthogonal corrections");
  m_ls = make_least_squares_weights(g);
  m_pressure_ls = make_least_squares_weights(g, m_pressure_ls.use_patch);
  m_swept_old = in.vector<Real>();
  if (!m_swept_old.empty() && m_swept_old.size() != static_cast<std::size_t>(g.n_faces))
    throw InputError("swept volumes for " + std::to_string(m_swept_old.size()) +
                     " faces; this rank has " + std::to_string(g.n_faces));
  m_swept.clear();
  if (m_overset.role.empty()) {
    if (!in.vector<OversetRole>().empty())
      throw InputError("the checkpoint holds overset roles, and this run has one grid");
    in.vector<Index>();
    in.vector<Index>();
    in.vector<Index>();
    in.vector<Real>();
    in.vector<char>();
    return;
  }
  in.vector_into(m_overset.role, "overset roles");
  m_overset.receptors = in.vector<Index>();
  m_overset.donor_offsets = in.vector<Index>();
  m_overset.donors = in.vector<Index>();
  m_overset.weights = in.vector<Real>();
  m_overset.outranked = in.vector<char>();
  const auto n = static_cast<Index>(g.n_cells);
  bool consistent = m_overset.donor_offsets.size() == m_overset.receptors.size() + 1 &&
                    m_overset.donor_offsets.front() == 0 &&
                    m_overset.donor_offsets.back() == static_cast<Index>(m_overset.donors.size()) &&
                    m_overset.weights.size() == m_overset.donors.size() &&
                    (m_overset.outranked.empty() ||
                     m_overset.outranked.size() == static_cast<std::size_t>(g.n_cells));
  for (const Index c : m_overset.receptors)
    consistent = consistent && c >= 0 && c < g.n_owned_cells;
  for (const Index c : m_overset.donors)
    consistent = consistent && c >= 0 && c < n;
  if (!consistent)
    throw InputError("the checkpoint's overset rows do not fit this rank's cells");
  choose_reference_cell();
}

Vec3 PimpleSolver::velocity(Index c) const {
  return {m_state.velocity[0].cells[c], m_state.velocity[1].cells[c], m_state.velocity[2].cells[c]};
}

void PimpleSolver::update_boundaries() {
  for (Index p = 0; p < static_cast<Index>(m_boundaries.size()); ++p) {
    m_boundaries[p]->update(m_geometry, p, m_state);
  }
  for (int i = 0; i < 3; ++i)
    update_boundary_values(m_geometry, m_state.velocity[i]);
  update_boundary_values(m_geometry, m_state.pressure);
}

void PimpleSolver::exchange(std::vector<Real>& v) const {
  exchange_halo(m_comm, m_mesh.halo, v, 1);
}

void PimpleSolver::exchange(std::vector<Vec3>& v) const {
  // Vec3 is three contiguous doubles (Eigen, no padding for fixed size 3).
  exchange_halo(m_comm, m_mesh.halo, std::span<Real>(v.data()->data(), 3 * v.size()), 3);
}

std::vector<Vec3> PimpleSolver::pressure_gradient() {
  update_boundary_values(m_geometry, m_state.pressure);
  std::vector<Vec3> grad =
      gradient(m_geometry, m_state.pressure, m_options.gradient, m_pressure_ls);
  exchange(grad);
  // A receptor's own stencil reaches holes and the overset boundary's
  // closure values; its donors' gradients are those of the solved field.
  if (!m_overset.role.empty()) {
    interpolate_receptors(m_overset, grad);
    exchange(grad);
  }
  // Where the velocity fixes the flux the pressure condition is only a
  // zero-gradient closure of the pressure equation: its face value for forces
  // and Green–Gauss is the second-order extrapolation p_P + ∇p_P·d instead.
  const FvGeometry& g = m_geometry;
  for (Index p = 0; p < static_cast<Index>(g.patches.size()); ++p) {
    if (m_pressure_ls.use_patch[p])
      continue;
    const Patch& patch = g.patches[p];
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      const Index o = g.owner[f];
      m_state.pressure.boundary[g.boundary_index(f)] =
          m_state.pressure.cells[o] + grad[o].dot(g.delta[f]);
    }
  }
  return grad;
}

OuterIterationReport PimpleSolver::step(Real dt) {
  if (m_options.steady) {
    const OuterIterationReport report = outer_iteration(dt, false, true);
    ++m_steps_taken;
    return report;
  }
  begin_step(dt);
  OuterIterationReport report;
  int velocity_iterations = 0, pressure_iterations = 0;
  for (int k = 0; k < m_options.outer_iterations; ++k) {
    report = iterate(k + 1 == m_options.outer_iterations);
    velocity_iterations += report.velocity_iterations;
    pressure_iterations += report.pressure_iterations;
    report.velocity_iterations = velocity_iterations;
    report.pressure_iterations = pressure_iterations;
    const Real worst = std::max({report.velocity_residual[0], report.velocity_residual[1],
                                 report.velocity_residual[2], report.pressure_residual});
    if (k > 0 && worst < m_options.outer_tolerance)
      break;
  }
  end_step();
  return report;
}

void PimpleSolver::begin_step(Real dt) {
  if (m_options.steady)
    throw std::logic_error("PimpleSolver::begin_step: a steady run takes step()");
  if (m_step_pending)
    throw std::logic_error("PimpleSolver::begin_step: the last step was not ended");
  if (!(dt > 0))
    throw InputError("time step must be > 0, got " + std::to_string(dt));
  m_old_old = m_old;
  m_old_old_flux = m_old_flux;
  for (int i = 0; i < 3; ++i)
    m_old[i] = m_state.velocity[i].cells;
  m_old_flux = m_state.flux;
  m_state.time = m_time + dt;
  m_dt = dt;
  m_step_pending = true;
  update_mesh_flux();
}

void PimpleSolver::update_mesh_flux() {
  if (m_swept.empty() && m_swept_old.empty())
    return;
  // BDF2 takes the face's swept rate at t^{n+1}, extrapolated from the last
  // two steps' mean rates; Euler (and BDF2's first step) the mean.
  const bool bdf2 =
      m_options.time_scheme == TimeScheme::bdf2 && m_steps_taken > 0 && !m_swept_old.empty();
  m_state.mesh_flux.assign(m_geometry.n_faces, 0.0);
  for (Index f = 0; f < m_geometry.n_faces; ++f) {
    const Real now = m_swept.empty() ? 0.0 : m_swept[f];
    m_state.mesh_flux[f] = bdf2 ? (1.5 * now - 0.5 * m_swept_old[f]) / m_dt : now / m_dt;
  }
}

OuterIterationReport PimpleSolver::iterate(bool last_outer) {
  if (!m_step_pending)
    throw std::logic_error("PimpleSolver::iterate: no step begun");
  return outer_iteration(m_dt, true, last_outer);
}

void PimpleSolver::end_step() {
  if (!m_step_pending)
    throw std::logic_error("PimpleSolver::end_step: no step begun");
  ++m_steps_taken;
  m_time += m_dt;
  m_step_pending = false;
  // What swept now is the previous step's motion for the next one.
  m_swept_old = std::move(m_swept);
  m_swept.clear();
}

OuterIterationReport PimpleSolver::outer_iteration(Real dt, bool transient, bool last_outer) {
  const FvGeometry& g = m_geometry;
  const Index n = g.n_owned_cells;
  OuterIterationReport report;
  // BDF2 needs two old levels: the first step is Euler.
  const TimeScheme scheme = (m_options.time_scheme == TimeScheme::bdf2 && m_steps_taken == 0)
                                ? TimeScheme::euler
                                : m_options.time_scheme;
  const Real alpha_u = m_options.velocity_relaxation;
  update_boundaries();
  std::vector<Vec3> grad_p = pressure_gradient();

  std::vector<Real> nu(g.n_faces, m_fluid.kinematic_viscosity);
  for (std::size_t f = 0; f < m_face_eddy_viscosity.size(); ++f)
    nu[f] += m_face_eddy_viscosity[f];
  // Momentum is carried through the faces relative to their motion.
  std::vector<Real> moving_flux;
  if (!m_state.mesh_flux.empty()) {
    moving_flux = m_state.flux;
    for (Index f = 0; f < g.n_faces; ++f)
      moving_flux[f] -= m_state.mesh_flux[f];
  }
  const std::vector<Real>& relative_flux = m_state.mesh_flux.empty() ? m_state.flux : moving_flux;
  std::array<FaceMatrix, 3> momentum;
  std::array<std::vector<Real>, 3> previous;  // velocity before this iteration
  for (int i = 0; i < 3; ++i) {
    ScalarField& u = m_state.velocity[i];
    previous[i] = u.cells;
    std::vector<Vec3> grad_u = gradient(g, u, m_options.gradient, m_ls);
    if (m_options.convection == ConvectionScheme::high_resolution)
      limit_gradient(g, u, grad_u);
    exchange(grad_u);
    FaceMatrix m(n, g.n_internal_faces);
    if (transient)
      add_time_derivative(g, dt, scheme, m_old[i], m_old_old[i], m);
    add_convection(g, relative_flux, m_options.convection, u, grad_u, m);
    if (m_options.bounded_convection)
      subtract_net_outflow(g, relative_flux, m);
    add_diffusion(g, nu, u, grad_u, m);
    if (second_order_walls())
      add_second_order_wall_flux(g, nu, u, m);
    if (m_body_force) {
      for (Index c = 0; c < n; ++c)
        m.source[c] += g.volume[c] * m_body_force(g.cell_centre[c])[i];
    }
    // Implicit under-relaxation (Patankar): A/α, with the difference moved to b.
    if (alpha_u < 1.0) {
      for (Index c = 0; c < n; ++c) {
        const Real a = m.diagonal[c] / alpha_u;
        m.source[c] += (a - m.diagonal[c]) * u.cells[c];
        m.diagonal[c] = a;
      }
    }
    momentum[i] = std::move(m);
  }
  for (int i = 0; i < 3; ++i) {
    FaceMatrix with_pressure = momentum[i];
    for (Index c = 0; c < n; ++c)
      with_pressure.source[c] -= g.volume[c] * grad_p[c][i];
    if (!m_options.solve_component[i])
      continue;
    impose_overset(m_state.velocity[i].cells, with_pressure);
    report.velocity_residual[i] =
        normalised_residual(m_comm, g, with_pressure, m_state.velocity[i].cells);
    if (m_options.momentum_predictor) {
      report.velocity_iterations +=
          m_momentum_solver(with_pressure, m_state.velocity[i].cells, last_outer);
    }
  }

  // V/A per cell: the same for all components (their diagonals differ only in
  // boundary terms that are identical for every component here). The
  // consistent variant (SIMPLEC, Van Doormaal & Raithby 1984) uses
  // V/(A + Σ_N a_N) instead, since SIMPLE's neglect of the neighbours'
  // corrections diverges in outer iterations once they outweigh the time term.
  std::vector<Real> r_a(g.n_cells, 0.0), r_a_simple(g.n_cells, 0.0);
  if (m_options.consistent) {
    std::vector<Real> row_sum(momentum[0].diagonal);
    for (Index f = 0; f < g.n_internal_faces; ++f) {
      row_sum[g.owner[f]] += momentum[0].upper[f];
      if (g.neighbour[f] < n)
        row_sum[g.neighbour[f]] += momentum[0].lower[f];
    }
    // Less the cell's net outflow: the convection's share of the row sum is
    // the flux's continuity error, which vanishes once the step converges
    // but not before. Where a flux that does not yet conserve mass pours
    // into a cell (an impulsive start against a wall: a uniform stream at a
    // hull's nose), it exceeded the time term V/Δt at larger steps, and
    // V/(A + Σ a_N) turned negative: the pressure equation lost its sign
    // and no solver converged (a submarine's cold start failed above
    // Δt = 0.01 s, and ran at 0.2 s once warm).
    // (Bounded convection has taken it off the diagonal already.)
    if (!m_options.bounded_convection)
      subtract_net_outflow(g, relative_flux, row_sum);
    for (Index c = 0; c < n; ++c) {
      r_a_simple[c] = g.volume[c] / momentum[0].diagonal[c];
      // Without a time term or relaxation the sum can still vanish: SIMPLE.
      r_a[c] = row_sum[c] > 0 ? g.volume[c] / row_sum[c] : r_a_simple[c];
    }
  } else {
    for (Index c = 0; c < n; ++c)
      r_a[c] = r_a_simple[c] = g.volume[c] / momentum[0].diagonal[c];
  }
  exchange(r_a);
  exchange(r_a_simple);
  for (int i = 0; i < 3; ++i)
    update_boundary_values(g, m_state.velocity[i]);

  // H/A from the current velocity and the predicted face flux
  // φ* = (H/A)_f·S_f + corrections that keep it independent of Δt and of the
  // relaxation factor at convergence; redone before every pressure corrector
  // (PISO), since H depends on the corrected velocity.
  std::array<std::vector<Real>, 3> h_by_a;
  std::vector<Real> flux_star(g.n_faces, 0.0);
  const std::vector<Real> previous_flux = m_state.flux;
  auto predict = [&]() {
    for (int i = 0; i < 3; ++i) {
      const std::vector<Real> offdiag =
          off_diagonal_product(g, momentum[i], m_state.velocity[i].cells);
      h_by_a[i].assign(g.n_cells, 0.0);
      for (Index c = 0; c < n; ++c) {
        h_by_a[i][c] = (momentum[i].source[c] - offdiag[c]) / momentum[i].diagonal[c];
        if (m_options.consistent)
          h_by_a[i][c] -= (r_a_simple[c] - r_a[c]) * grad_p[c][i];
      }
      // A receptor's velocity is interpolated, not solved: its H/A is the one
      // that gives that velocity back under the cell correction
      // u = H/A − r_A ∇p. Its own momentum row, which the interpolation row
      // replaced, would otherwise put that row's residual into the fringe
      // faces' Rhie–Chow fluxes: mass made or lost between the grids (a
      // body's hole swallowed 1.7 % of the flux through the fringe at Re 40).
      for (const Index c : m_overset.receptors)
        h_by_a[i][c] = m_state.velocity[i].cells[c] + r_a[c] * grad_p[c][i];
      exchange(h_by_a[i]);
    }
    for (Index f = 0; f < g.n_internal_faces; ++f) {
      Vec3 hf;
      for (int i = 0; i < 3; ++i)
        hf[i] = face_interpolate(g, h_by_a[i], f);
      Real phi = hf.dot(g.area[f]);
      const Index o = g.owner[f], nb = g.neighbour[f];
      if (m_options.consistent) {
        // Face form of the cell term above, compact like the pressure equation.
        const Real dr = face_interpolate(g, r_a, f) - face_interpolate(g, r_a_simple, f);
        const Vec3 face_grad = g.weight[f] * grad_p[o] + (1 - g.weight[f]) * grad_p[nb];
        const Vec3 interpolated = g.weight[f] * (r_a_simple[o] - r_a[o]) * grad_p[o] +
                                  (1 - g.weight[f]) * (r_a_simple[nb] - r_a[nb]) * grad_p[nb];
        phi += interpolated.dot(g.area[f]);
        phi += dr * (g.diffusion_coefficient[f] *
                         (m_state.pressure.cells[nb] - m_state.pressure.cells[o]) +
                     g.non_orthogonal[f].dot(face_grad));
      }
      const Real raf = face_interpolate(g, r_a_simple, f);
      if (transient) {
        auto face_velocity_flux = [&](const std::array<std::vector<Real>, 3>& u) {
          Vec3 uf;
          for (int i = 0; i < 3; ++i)
            uf[i] = face_interpolate(g, u[i], f);
          return uf.dot(g.area[f]);
        };
        const Real correction0 = m_old_flux[f] - face_velocity_flux(m_old);
        Real ddt = correction0 / dt;
        if (scheme == TimeScheme::bdf2) {
          ddt =
              (2.0 * correction0 - 0.5 * (m_old_old_flux[f] - face_velocity_flux(m_old_old))) / dt;
        }
        phi += raf * ddt;
      }
      if (alpha_u < 1.0) {
        Vec3 uf;
        for (int i = 0; i < 3; ++i)
          uf[i] = face_interpolate(g, previous[i], f);
        phi += (1.0 - alpha_u) * (previous_flux[f] - uf.dot(g.area[f]));
      }
      flux_star[f] = phi;
    }
    for (Index p = 0; p < static_cast<Index>(g.patches.size()); ++p) {
      const Patch& patch = g.patches[p];
      for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
        const Index b = g.boundary_index(f);
        Vec3 uf;
        // Where the pressure is fixed the flux follows from momentum (H/A) and
        // the pressure correction; elsewhere the velocity condition sets it.
        if (!pressure_fixed_at(m_state.pressure, p, f - patch.first_face)) {
          for (int i = 0; i < 3; ++i)
            uf[i] = m_state.velocity[i].boundary[b];
        } else {
          for (int i = 0; i < 3; ++i)
            uf[i] = h_by_a[i][g.owner[f]];
        }
        flux_star[f] = uf.dot(g.area[f]);
      }
    }
  };

  std::vector<Real> r_a_face(g.n_faces);
  for (Index f = 0; f < g.n_faces; ++f) {
    r_a_face[f] = f < g.n_internal_faces ? face_interpolate(g, r_a, f) : r_a[g.owner[f]];
  }
  ScalarField& p = m_state.pressure;
  const std::vector<Real> p_before = p.cells;
  for (int corrector = 0; corrector < m_options.pressure_correctors; ++corrector) {
    predict();
    if (m_options.overset_mass_correction && !m_overset.role.empty())
      balance_fringe_fluxes(m_comm, g, m_overset, flux_star);
    for (int nonorth = 0; nonorth <= m_options.non_orthogonal_correctors; ++nonorth) {
      FaceMatrix pm(n, g.n_internal_faces);
      add_diffusion(g, r_a_face, p, grad_p, pm);
      for (Index f = 0; f < g.n_internal_faces; ++f) {
        pm.source[g.owner[f]] -= flux_star[f];
        if (g.neighbour[f] < n)
          pm.source[g.neighbour[f]] += flux_star[f];
      }
      for (Index f = g.n_internal_faces; f < g.n_faces; ++f)
        pm.source[g.owner[f]] -= flux_star[f];
      impose_overset(p.cells, pm);
      if (m_needs_reference && m_reference_cell >= 0) {
        // Fix the pressure level near zero at the reference cell (OpenFOAM's
        // setReference with p_ref = 0: the source term p_ref·a_P vanishes).
        pm.diagonal[m_reference_cell] *= 2.0;
      }
      if (corrector == 0 && nonorth == 0) {
        report.pressure_residual = normalised_residual(m_comm, g, pm, p.cells);
      }
      const bool final = last_outer && corrector + 1 == m_options.pressure_correctors &&
                         nonorth == m_options.non_orthogonal_correctors;
      report.pressure_iterations += m_pressure_solver(pm, p.cells, final);
      update_boundary_values(g, p);
      grad_p = pressure_gradient();
      // Conservative flux from the pressure solution: Σ_f φ_f = 0 per cell to
      // solver tolerance.
      for (Index f = 0; f < g.n_internal_faces; ++f) {
        const Index o = g.owner[f], nb = g.neighbour[f];
        const Vec3 face_grad = g.weight[f] * grad_p[o] + (1 - g.weight[f]) * grad_p[nb];
        m_state.flux[f] =
            flux_star[f] - r_a_face[f] * (g.diffusion_coefficient[f] * (p.cells[nb] - p.cells[o]) +
                                          g.non_orthogonal[f].dot(face_grad));
      }
      for (Index pi = 0; pi < static_cast<Index>(g.patches.size()); ++pi) {
        const Patch& patch = g.patches[pi];
        for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
          m_state.flux[f] = flux_star[f];
          if (pressure_fixed_at(p, pi, f - patch.first_face)) {
            m_state.flux[f] -= r_a_face[f] * g.diffusion_coefficient[f] *
                               (p.boundary[g.boundary_index(f)] - p.cells[g.owner[f]]);
          }
        }
      }
    }
    // Velocity from the corrected pressure.
    correct_velocity(h_by_a, r_a, grad_p);
  }
  if (m_options.pressure_relaxation < 1.0) {
    const Real a = m_options.pressure_relaxation;
    for (Index c = 0; c < g.n_cells; ++c)
      p.cells[c] = p_before[c] + a * (p.cells[c] - p_before[c]);
    grad_p = pressure_gradient();
    correct_velocity(h_by_a, r_a, grad_p);
  }
  update_boundaries();
  if (m_turbulence) {
    std::vector<Real> relative = m_state.flux;
    for (std::size_t f = 0; f < m_state.mesh_flux.size(); ++f)
      relative[f] -= m_state.mesh_flux[f];
    report.turbulence_residual = m_turbulence(relative, dt, scheme, transient, last_outer);
  }

  Real imbalance = 0, total = 0;
  std::vector<Real> net(n, 0.0);
  for (Index f = 0; f < g.n_faces; ++f) {
    net[g.owner[f]] += m_state.flux[f];
    if (f < g.n_internal_faces && g.neighbour[f] < n)
      net[g.neighbour[f]] -= m_state.flux[f];
    if (g.owner[f] < n)
      total += std::abs(m_state.flux[f]);
  }
  for (Index c = 0; c < n; ++c) {
    if (m_overset.is_field(c))
      imbalance += std::abs(net[c]);
  }
  report.continuity_error = m_comm.sum(imbalance) / (m_comm.sum(total) + 1e-300);
  if (!m_overset.role.empty()) {
    m_fringe_balance = fringe_mass_balance(m_comm, g, m_overset, m_state.flux);
    for (const ZoneMassBalance& b : m_fringe_balance)
      report.fringe_imbalance = std::max(report.fringe_imbalance, b.relative_imbalance());
  }

  check_divergence();
  return report;
}

void PimpleSolver::check_divergence() const {
  // Every rank must stop together, or the others wait for ever in the next
  // collective: the worst cell is found on each rank, then agreed on.
  const FvGeometry& g = m_geometry;
  const Index n = g.n_owned_cells;
  const ScalarField& p = m_state.pressure;
  int worst_kind = 0;  // 2 non-finite, 1 speed above the limit
  Index worst_cell = -1;
  Real worst_speed = 0;
  for (Index c = 0; c < n && worst_kind < 2; ++c) {
    if (!m_overset.role.empty() && m_overset.role[c] == OversetRole::hole)
      continue;
    const Real ux = m_state.velocity[0].cells[c], uy = m_state.velocity[1].cells[c],
               uz = m_state.velocity[2].cells[c];
    const Real speed = std::sqrt(ux * ux + uy * uy + uz * uz);
    if (!std::isfinite(speed) || !std::isfinite(p.cells[c])) {
      worst_kind = 2;
      worst_cell = c;
    } else if (m_options.velocity_limit > 0 && speed > m_options.velocity_limit &&
               speed > worst_speed) {
      worst_kind = 1;
      worst_cell = c;
      worst_speed = speed;
    }
  }
  const int global_kind = static_cast<int>(m_comm.max(static_cast<double>(worst_kind)));
  if (global_kind == 0)
    return;
  // The lowest rank with the worst kind names the cell.
  const int teller = static_cast<int>(
      m_comm.min(worst_kind == global_kind ? static_cast<double>(m_comm.rank()) : 1e9));
  std::string message;
  if (m_comm.rank() == teller) {
    const Vec3& x = g.cell_centre[worst_cell];
    std::ostringstream out;
    out.precision(4);
    if (worst_kind == 2) {
      out << "non-finite " << (std::isfinite(p.cells[worst_cell]) ? "velocity" : "pressure");
    } else {
      out << "velocity diverged: |u| = " << worst_speed << " m/s, above solver.velocity_limit "
          << m_options.velocity_limit << " m/s,";
    }
    out << " in cell " << m_mesh.topology.cell_global_ids[worst_cell];
    // Whether it is interpolated tells a bad donor stencil from a bad cell.
    if (!m_overset.role.empty() && m_overset.role[worst_cell] == OversetRole::receptor)
      out << " (an overset receptor)";
    out << " at (" << x.x() << ", " << x.y() << ", " << x.z() << ")";
    message = out.str();
  }
  throw NumericalError(m_comm.broadcast(message, teller));
}

void PimpleSolver::correct_velocity(const std::array<std::vector<Real>, 3>& h_by_a,
                                    const std::vector<Real>& r_a, const std::vector<Vec3>& grad_p) {
  for (int i = 0; i < 3; ++i) {
    std::vector<Real>& u = m_state.velocity[i].cells;
    if (!m_options.solve_component[i]) {
      std::fill(u.begin(), u.end(), 0.0);
      continue;
    }
    for (Index c = 0; c < m_geometry.n_owned_cells; ++c) {
      if (m_overset.is_field(c))
        u[c] = h_by_a[i][c] - r_a[c] * grad_p[c][i];
    }
    // Receptors follow their donors: the interpolation row holds again for
    // the corrected velocity (holes keep their values).
    if (!m_overset.role.empty()) {
      exchange(u);
      interpolate_receptors(m_overset, u);
    }
    exchange(u);
  }
}

void PimpleSolver::move_rigidly(const RigidTransform& step, const std::vector<Real>& swept_volume,
                                std::int32_t zone) {
  FvGeometry& g = m_geometry;
  if (m_options.steady)
    throw InputError("a grid can move only in a transient run (time.mode: transient)");
  if (swept_volume.size() != static_cast<std::size_t>(g.n_faces)) {
    throw std::logic_error("PimpleSolver::move_rigidly: " + std::to_string(swept_volume.size()) +
                           " swept volumes for " + std::to_string(g.n_faces) + " faces");
  }
  std::vector<std::int32_t> all;
  const std::vector<std::int32_t>* zones = &m_overset.zone;
  if (zone < 0 || m_overset.zone.empty()) {
    all.assign(static_cast<std::size_t>(g.n_cells), 0);
    zones = &all;
    zone = 0;
  }
  const std::vector<Vec3> area_before = g.area;
  move_zone_rigidly(g, *zones, zone, step);
  m_moved = true;
  // Earlier fluxes went through the faces as they were: carry each to the
  // turned face by the change of u_f·S_f with the velocity of its own time
  // level, so φ − u_f·S_f (the Rhie–Chow time correction) is unchanged.
  auto face_velocity = [&](const std::array<std::vector<Real>, 3>& u, Index f) {
    Vec3 uf;
    for (int i = 0; i < 3; ++i)
      uf[i] = face_interpolate(g, u[i], f);
    return uf;
  };
  std::array<std::vector<Real>, 3> current;
  for (int i = 0; i < 3; ++i)
    current[i] = m_state.velocity[i].cells;
  for (Index f = 0; f < g.n_faces; ++f) {
    if ((*zones)[g.owner[f]] != zone)
      continue;
    const Vec3 change = g.area[f] - area_before[f];
    // Inside a step (a body corrected) the level before the last is read
    // too; between steps it is about to be dropped, and carrying it is
    // harmless.
    if (f < g.n_internal_faces) {
      m_state.flux[f] += face_velocity(current, f).dot(change);
      m_old_flux[f] += face_velocity(m_old, f).dot(change);
      if (!m_old_old_flux.empty())
        m_old_old_flux[f] += face_velocity(m_old_old, f).dot(change);
    } else {
      Vec3 ub;
      for (int i = 0; i < 3; ++i)
        ub[i] = m_state.velocity[i].boundary[g.boundary_index(f)];
      m_state.flux[f] += ub.dot(change);
      m_old_flux[f] += ub.dot(change);
      if (!m_old_old_flux.empty())
        m_old_old_flux[f] += ub.dot(change);
    }
  }
  // The least-squares matrices turn with the cells (they are built from the
  // d_f vectors, which a translation leaves exactly as they were).
  if (step.rotation.coeffs() != Eigen::Quaterniond::Identity().coeffs()) {
    m_ls = make_least_squares_weights(g);
    m_pressure_ls = make_least_squares_weights(g, m_pressure_ls.use_patch);
  }
  if (m_swept.empty())
    m_swept.assign(static_cast<std::size_t>(g.n_faces), 0.0);
  for (Index f = 0; f < g.n_faces; ++f)
    m_swept[f] += swept_volume[f];
  if (m_step_pending)
    update_mesh_flux();
}

std::array<Index, 2> PimpleSolver::second_order_wall_faces() const {
  std::array<Index, 2> count{0, 0};
  const FvGeometry& g = m_geometry;
  for (std::size_t p = 0; p < g.patches.size(); ++p) {
    if (m_state.velocity[0].bcs[p].kind != BcKind::fixed_value)
      continue;
    const Patch& patch = g.patches[p];
    count[1] += patch.n_faces;
    for (Index f = patch.first_face; second_order_walls() && f < patch.first_face + patch.n_faces;
         ++f)
      count[0] += g.wall_second_face[g.boundary_index(f)] >= 0 ? 1 : 0;
  }
  return count;
}

void PimpleSolver::set_eddy_viscosity(const std::vector<Real>& face_nu_t) {
  if (!face_nu_t.empty() && face_nu_t.size() != static_cast<std::size_t>(m_geometry.n_faces)) {
    throw std::logic_error("PimpleSolver::set_eddy_viscosity: " + std::to_string(face_nu_t.size()) +
                           " values for " + std::to_string(m_geometry.n_faces) + " faces");
  }
  m_face_eddy_viscosity = face_nu_t;
}

void PimpleSolver::patch_force(Index p, Vec3& pressure_force, Vec3& viscous_force) const {
  Vec3 moment;
  integrate_patch(p, Vec3::Zero(), pressure_force, viscous_force, moment);
}

void PimpleSolver::patch_load(Index p, const Vec3& about, Vec3& force, Vec3& moment) const {
  Vec3 fp, fv;
  integrate_patch(p, about, fp, fv, moment);
  force = fp + fv;
}

void PimpleSolver::integrate_patch(Index p, const Vec3& about, Vec3& pressure_force,
                                   Vec3& viscous_force, Vec3& moment) const {
  const FvGeometry& g = m_geometry;
  const Patch& patch = g.patches[p];
  Vec3 fp = Vec3::Zero(), fv = Vec3::Zero(), mo = Vec3::Zero();
  // The wall-normal velocity difference is taken at the foot of the normal
  // through the face centre, not at the (possibly offset) cell centre: on a
  // sheared wall cell the offset would add the tangential change of u.
  // Forces are taken every step: the field gradients are computed only when
  // some wall cell here is offset from its face normal at all.
  bool offset_cells = false;
  for (Index f = patch.first_face; f < patch.first_face + patch.n_faces && !offset_cells; ++f) {
    const Vec3 n = g.area[f] / g.area_magnitude[f];
    offset_cells = (g.delta[f] - g.delta[f].dot(n) * n).norm() > 1e-9 * g.delta[f].norm();
  }
  std::array<std::vector<Vec3>, 3> grad;
  for (int i = 0; i < 3 && offset_cells; ++i)
    grad[i] = gradient(g, m_state.velocity[i], m_options.gradient, m_ls);
  for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
    const Index o = g.owner[f];
    // A wall under another grid's region is that grid's to integrate: only
    // faces of field cells no other grid outranks count, so a surface
    // covered by two grids (a hull under a sail grid) is counted once, also
    // where a wide overlap leaves both grids' cells field, and never from a
    // hole's values.
    if (!m_overset.is_best_field(o))
      continue;
    const Index b = g.boundary_index(f);
    // S_f points out of the fluid, into the body: the pressure pushes along it.
    const Vec3 dfp = m_state.pressure.boundary[b] * g.area[f];
    fp += dfp;
    const Vec3 n = g.area[f] / g.area_magnitude[f];
    const Vec3 offset = g.delta[f] - g.delta[f].dot(n) * n;
    Vec3 du;
    for (int i = 0; i < 3; ++i) {
      // −d·∇u at the face, as the momentum equations take it.
      du[i] = second_order_walls() ? -wall_difference(g, m_state.velocity[i], f)
                                   : m_state.velocity[i].cells[o] - m_state.velocity[i].boundary[b];
      if (offset_cells)
        du[i] += grad[i][o].dot(offset);
    }
    du -= du.dot(n) * n;
    const Real dn = std::abs(g.delta[f].dot(n));
    // Wall functions put their shear into the face eddy viscosity.
    const Real nu_wall = m_fluid.kinematic_viscosity +
                         (m_face_eddy_viscosity.empty() ? 0.0 : m_face_eddy_viscosity[f]);
    const Vec3 dfv = nu_wall * du / dn * g.area_magnitude[f];
    fv += dfv;
    mo += (g.face_centre[f] - about).cross(dfp + dfv);
  }
  for (int i = 0; i < 3; ++i) {
    fp[i] = m_comm.sum(fp[i]);
    fv[i] = m_comm.sum(fv[i]);
    mo[i] = m_comm.sum(mo[i]);
  }
  pressure_force = m_fluid.density * fp;
  viscous_force = m_fluid.density * fv;
  moment = m_fluid.density * mo;
}

}  // namespace oversea
