#include "linalg/LinearSolver.hpp"

#include <petscpc.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/Error.hpp"
#include "linalg/PetscSession.hpp"
#include "mesh/HaloExchange.hpp"

namespace oversea {
namespace {

// While alive, PETSc errors are returned without the traceback on stderr and
// the first (most specific) message is kept: configuration errors become
// InputErrors with PETSc's own explanation.
class CapturedPetscError {
 public:
  CapturedPetscError() { PetscPushErrorHandler(&CapturedPetscError::handler, &m_message); }
  ~CapturedPetscError() { PetscPopErrorHandler(); }
  CapturedPetscError(const CapturedPetscError&) = delete;
  CapturedPetscError& operator=(const CapturedPetscError&) = delete;
  const std::string& message() const { return m_message; }

 private:
  static PetscErrorCode handler(MPI_Comm, int, const char*, const char*, PetscErrorCode code,
                                PetscErrorType type, const char* message, void* context) {
    auto* out = static_cast<std::string*>(context);
    if (type == PETSC_ERROR_INITIAL && message && out->empty())
      *out = message;
    return code;
  }
  std::string m_message;
};

// The solver's extra options live in PETSc's options database only while
// PETSc may read them (configuration, setup, solve) and are removed after, so
// solvers never see each other's settings and nothing outlives the solver. A
// value that was there before (an option given to PetscSession) is restored.
// Why not a private PetscOptions per KSP: PETSc 3.18 does not hand it to the
// block solvers bjacobi creates, so their sub_* options would be lost.
class ScopedOptions {
 public:
  ScopedOptions(const std::vector<std::string>& names, const std::vector<std::string>& values,
                std::vector<char>& used)
      : m_names(names), m_used(used) {
    m_previous.resize(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      const char* previous = nullptr;
      PetscBool found = PETSC_FALSE;
      petsc_check(PetscOptionsFindPair(nullptr, nullptr, names[i].c_str(), &previous, &found),
                  "PetscOptionsFindPair");
      if (found)
        m_previous[i] = std::string("=") + (previous ? previous : "");
      petsc_check(PetscOptionsSetValue(nullptr, names[i].c_str(),
                                       values[i].empty() ? nullptr : values[i].c_str()),
                  "PetscOptionsSetValue");
      m_inserted = i + 1;
    }
  }
  ~ScopedOptions() {
    // No throw from here: a failure can only leave an option behind.
    for (std::size_t i = 0; i < m_inserted; ++i) {
      PetscBool used = PETSC_FALSE;
      PetscOptionsUsed(nullptr, m_names[i].c_str() + 1, &used);  // name without '-'
      if (used)
        m_used[i] = 1;
      if (m_previous[i].empty())
        PetscOptionsClearValue(nullptr, m_names[i].c_str());
      else
        PetscOptionsSetValue(nullptr, m_names[i].c_str(),
                             m_previous[i].size() > 1 ? m_previous[i].c_str() + 1 : nullptr);
    }
  }
  ScopedOptions(const ScopedOptions&) = delete;
  ScopedOptions& operator=(const ScopedOptions&) = delete;

 private:
  const std::vector<std::string>& m_names;
  std::vector<char>& m_used;
  std::vector<std::string> m_previous;  // "" none, else "=" + value
  std::size_t m_inserted = 0;
};

// The registered names of a PETSc type registry, sorted, comma separated.
std::string registered_names(PetscFunctionList list) {
  const char** names = nullptr;
  int n = 0;
  petsc_check(PetscFunctionListGet(list, &names, &n), "PetscFunctionListGet");
  std::vector<std::string> sorted;
  for (int i = 0; i < n; ++i) {
    // PETSc 3.18 counts one entry past the last name (a null pointer).
    if (names[i])
      sorted.emplace_back(names[i]);
  }
  PetscFree(names);
  std::sort(sorted.begin(), sorted.end());
  std::string out;
  for (const std::string& name : sorted)
    out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

bool is_registered(PetscFunctionList list, const std::string& name) {
  void (*function)(void) = nullptr;
  petsc_check(PetscFunctionListFind(list, name.c_str(), &function), "PetscFunctionListFind");
  return function != nullptr;
}

// PETSc's reason name without the "KSP_" prefix, e.g. "DIVERGED_ITS".
std::string reason_text(KSPConvergedReason reason) {
  // KSPConvergedReasons is indexed by the reason itself (negative included)
  // over the range the enum spans in PETSc 3.18.
  if (reason >= KSP_DIVERGED_PC_FAILED && reason <= KSP_CONVERGED_ATOL_NORMAL)
    return KSPConvergedReasons[reason];
  return "reason " + std::to_string(static_cast<int>(reason));
}

}  // namespace

LinearSolverOptions pressure_defaults() {
  LinearSolverOptions o;
  o.ksp_type = "gmres";
  o.pc_type = "hypre";
  o.hypre_type = "boomeramg";
  o.relative_tolerance = 1e-6;
  o.max_iterations = 200;
  o.reuse_preconditioner = true;
  o.m_matrix_preconditioner = true;
  o.extra_options = {{"pc_hypre_boomeramg_coarsen_type", "HMIS"},
                     {"pc_hypre_boomeramg_interp_type", "ext+i"},
                     {"pc_hypre_boomeramg_P_max", "4"},
                     {"pc_hypre_boomeramg_agg_nl", "1"},
                     {"pc_hypre_boomeramg_strong_threshold", "0.5"},
                     {"ksp_gmres_restart", "100"}};
  return o;
}

LinearSolverOptions momentum_defaults() {
  LinearSolverOptions o;
  o.ksp_type = "bcgs";
  o.pc_type = "bjacobi";
  o.relative_tolerance = 1e-5;
  o.max_iterations = 200;
  o.reuse_preconditioner = false;
  o.extra_options = {{"sub_pc_type", "ilu"}};
  return o;
}

LinearSolver::LinearSolver(const Communicator& comm, const std::string& name,
                           const LinearSolverOptions& options, const std::string& context)
    : m_comm(comm), m_name(name), m_context(context), m_options(options) {
  try {
    configure();
  } catch (...) {
    // The destructor does not run for a half-built object.
    if (m_ksp)
      KSPDestroy(&m_ksp);
    throw;
  }
}

LinearSolver::~LinearSolver() {
  m_residual.reset();
  m_rhs.reset();
  m_solution.reset();
  if (m_ksp)
    KSPDestroy(&m_ksp);
  if (m_pc_matrix)
    MatDestroy(&m_pc_matrix);
}

void LinearSolver::configure() {
  const LinearSolverOptions& o = m_options;
  const std::string where = m_context.empty() ? m_name : m_context;
  auto fail = [&](const std::string& key, const std::string& what) {
    auto origin = o.origins.find(key);
    if (origin == o.origins.end())
      origin = o.origins.find("");
    const std::string at = origin == o.origins.end() ? "" : origin->second + ": ";
    throw InputError(at + where + "." + key + ": " + what);
  };

  const bool name_ok = !m_name.empty() && !std::isdigit(static_cast<unsigned char>(m_name[0])) &&
                       std::all_of(m_name.begin(), m_name.end(), [](char c) {
                         return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                       });
  if (!name_ok)
    throw InputError(where + ": solver name '" + m_name +
                     "' must be letters, digits and '_' (it is the PETSc options prefix)");
  if (!(o.relative_tolerance >= 0 && o.relative_tolerance < 1))
    fail("relative_tolerance", "must be in [0, 1), got " + format(o.relative_tolerance));
  if (!(o.absolute_tolerance >= 0))
    fail("absolute_tolerance", "must be >= 0, got " + format(o.absolute_tolerance));
  if (o.max_iterations < 1)
    fail("max_iterations", "must be >= 1, got " + std::to_string(o.max_iterations));

  // The registries are filled when the packages initialise, not at PetscInitialize.
  petsc_check(KSPInitializePackage(), "KSPInitializePackage");
  petsc_check(PCInitializePackage(), "PCInitializePackage");
  if (!is_registered(KSPList, o.ksp_type))
    fail("ksp_type",
         "unknown Krylov method '" + o.ksp_type + "'; valid: " + registered_names(KSPList));
  if (!is_registered(PCList, o.pc_type))
    fail("pc_type",
         "unknown preconditioner '" + o.pc_type + "'; valid: " + registered_names(PCList));
  if (!o.hypre_type.empty() && o.pc_type != PCHYPRE)
    fail("hypre_type", "is only used with pc_type hypre (pc_type is '" + o.pc_type + "')");

  const std::string prefix = m_name + "_";
  for (const auto& [key, value] : o.extra_options) {
    const std::size_t start = key.find_first_not_of('-');
    const std::string bare = start == std::string::npos ? "" : key.substr(start);
    const std::string option = "-" + prefix + bare;
    PetscBool valid = PETSC_FALSE;
    petsc_check(PetscOptionsValidKey(option.c_str(), &valid), "PetscOptionsValidKey");
    if (bare.empty() || !valid)
      fail("extra_options", "'" + key + "' is not a PETSc option name");
    m_option_names.push_back(option);
    m_option_values.push_back(value);
  }
  m_option_used.assign(m_option_names.size(), 0);

  petsc_check(KSPCreate(m_comm.raw(), &m_ksp), "KSPCreate");
  petsc_check(KSPSetOptionsPrefix(m_ksp, prefix.c_str()), "KSPSetOptionsPrefix");
  petsc_check(KSPSetType(m_ksp, o.ksp_type.c_str()), "KSPSetType");
  PC pc = nullptr;
  petsc_check(KSPGetPC(m_ksp, &pc), "KSPGetPC");
  petsc_check(PCSetType(pc, o.pc_type.c_str()), "PCSetType");
  if (!o.hypre_type.empty()) {
    CapturedPetscError captured;
    if (PCHYPRESetType(pc, o.hypre_type.c_str()))
      fail("hypre_type",
           "unknown hypre preconditioner '" + o.hypre_type + "': " + captured.message());
  }
  petsc_check(KSPSetTolerances(m_ksp, o.relative_tolerance, o.absolute_tolerance, PETSC_DEFAULT,
                               o.max_iterations),
              "KSPSetTolerances");
  // Outer iterations start every solve from the previous solution.
  petsc_check(KSPSetInitialGuessNonzero(m_ksp, PETSC_TRUE), "KSPSetInitialGuessNonzero");
  petsc_check(KSPSetReusePreconditioner(m_ksp, o.reuse_preconditioner ? PETSC_TRUE : PETSC_FALSE),
              "KSPSetReusePreconditioner");
  {
    const ScopedOptions scoped(m_option_names, m_option_values, m_option_used);
    CapturedPetscError captured;
    if (KSPSetFromOptions(m_ksp)) {
      std::string given;
      for (const auto& [key, value] : o.extra_options)
        given += (given.empty() ? "" : ", ") + key + (value.empty() ? "" : " " + value);
      fail("extra_options", "PETSc rejects them (" + given + "): " + captured.message());
    }
  }
  // Relative to the initial residual, not to ‖b‖: with a good initial guess
  // (outer iterations) a tolerance on ‖b‖ would end the solve before it starts.
  PetscErrorCode (*test)(KSP, PetscInt, PetscReal, KSPConvergedReason*, void*) = nullptr;
  petsc_check(KSPGetConvergenceTest(m_ksp, &test, nullptr, nullptr), "KSPGetConvergenceTest");
  if (test == KSPConvergedDefault)
    petsc_check(KSPConvergedDefaultSetUIRNorm(m_ksp), "KSPConvergedDefaultSetUIRNorm");
}

void LinearSolver::check_options_used() {
  // Some options (block Jacobi's sub_*, for one) are read only when the
  // preconditioner is first built, so this runs after the first solve.
  m_checked_options = true;
  std::string unused;
  const std::size_t skip = 1 + m_name.size() + 1;  // "-" + name + "_"
  for (std::size_t i = 0; i < m_option_names.size(); ++i) {
    if (!m_option_used[i])
      unused += (unused.empty() ? "" : ", ") + m_option_names[i].substr(skip);
  }
  if (!unused.empty()) {
    const std::string where = m_context.empty() ? m_name : m_context;
    const auto origin = m_options.origins.find("extra_options");
    const std::string at = origin == m_options.origins.end() ? "" : origin->second + ": ";
    throw InputError(at + where +
                     ".extra_options: not used by PETSc (misspelt, or not an option of " +
                     m_options.ksp_type + "/" + m_options.pc_type + "): " + unused);
  }
}

Mat LinearSolver::preconditioning_matrix(Mat a, bool new_pattern) {
  // Scan first and copy only when some row has positive off-diagonals, so a
  // matrix that is already an M-matrix (every single-grid case) costs one
  // pass over its rows and no copy.
  PetscInt first = 0, end = 0;
  petsc_check(MatGetOwnershipRange(a, &first, &end), "MatGetOwnershipRange");
  std::vector<PetscInt> rows, row_start{0}, columns;
  std::vector<PetscScalar> values;
  for (PetscInt row = first; row < end; ++row) {
    PetscInt n = 0;
    const PetscInt* cols = nullptr;
    const PetscScalar* vals = nullptr;
    petsc_check(MatGetRow(a, row, &n, &cols, &vals), "MatGetRow");
    Real positive = 0, negative = 0;
    for (PetscInt k = 0; k < n; ++k) {
      if (cols[k] == row)
        continue;
      (vals[k] > 0 ? positive : negative) += vals[k];
    }
    if (positive > 0 && negative < 0) {
      // Σ off-diagonals stays negative + positive; the diagonal is untouched.
      const Real scale = (negative + positive) / negative;
      rows.push_back(row);
      for (PetscInt k = 0; k < n; ++k) {
        columns.push_back(cols[k]);
        values.push_back(cols[k] == row ? vals[k] : vals[k] > 0 ? 0.0 : scale * vals[k]);
      }
      row_start.push_back(static_cast<PetscInt>(columns.size()));
    }
    petsc_check(MatRestoreRow(a, row, &n, &cols, &vals), "MatRestoreRow");
  }
  m_pc_matrix_differs = m_comm.max(rows.empty() ? 0.0 : 1.0) > 0;
  if (m_pc_matrix && (new_pattern || !m_pc_matrix_differs))
    petsc_check(MatDestroy(&m_pc_matrix), "MatDestroy");
  if (!m_pc_matrix_differs)
    return a;
  if (!m_pc_matrix)
    petsc_check(MatDuplicate(a, MAT_COPY_VALUES, &m_pc_matrix), "MatDuplicate");
  else
    petsc_check(MatCopy(a, m_pc_matrix, SAME_NONZERO_PATTERN), "MatCopy");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const PetscInt n = row_start[r + 1] - row_start[r];
    petsc_check(MatSetValues(m_pc_matrix, 1, &rows[r], n, columns.data() + row_start[r],
                             values.data() + row_start[r], INSERT_VALUES),
                "MatSetValues");
  }
  petsc_check(MatAssemblyBegin(m_pc_matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  petsc_check(MatAssemblyEnd(m_pc_matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  return m_pc_matrix;
}

PetscVector& LinearSolver::work_vector(std::optional<PetscVector>& v, const PetscMatrix& a) {
  if (!v || !a.fits(*v))
    v.emplace(a.create_vector());
  return *v;
}

LinearSolveResult LinearSolver::solve(const PetscMatrix& a, const PetscVector& b, PetscVector& x) {
  if (!a.fits(b) || !a.fits(x))
    throw std::logic_error("LinearSolver::solve (" + m_name + "): vectors of another layout");
  PetscVector& r = work_vector(m_residual, a);

  PetscObjectId id = 0;
  PetscObjectState nonzero_state = 0;
  petsc_check(PetscObjectGetId(reinterpret_cast<PetscObject>(a.raw()), &id), "PetscObjectGetId");
  petsc_check(MatGetNonzeroState(a.raw(), &nonzero_state), "MatGetNonzeroState");
  // A reused preconditioner belongs to one matrix and pattern, but PETSc
  // would keep it even for a new matrix. So reuse is off for the whole first
  // solve after a change of matrix or pattern (or a rebuild request): setting
  // it off only around KSPSetUp is not enough, because block Jacobi's
  // sub-solvers take the flag when applied and rebuild then.
  const bool new_operator = id != m_matrix_id;
  const bool new_pattern = new_operator || nonzero_state != m_matrix_nonzero_state;
  const bool fresh = new_pattern || m_rebuild;
  if (m_options.m_matrix_preconditioner && (fresh || !m_options.reuse_preconditioner)) {
    petsc_check(KSPSetOperators(m_ksp, a.raw(), preconditioning_matrix(a.raw(), new_pattern)),
                "KSPSetOperators");
  } else if (new_operator) {
    petsc_check(KSPSetOperators(m_ksp, a.raw(), a.raw()), "KSPSetOperators");
  }
  petsc_check(KSPSetReusePreconditioner(
                  m_ksp, m_options.reuse_preconditioner && !fresh ? PETSC_TRUE : PETSC_FALSE),
              "KSPSetReusePreconditioner");
  m_matrix_id = id;
  m_matrix_nonzero_state = nonzero_state;
  m_rebuild = false;

  LinearSolveResult result;
  a.residual(b, x, r);
  result.initial_residual = r.norm();
  {
    // The solve may build the preconditioner, which reads options.
    const ScopedOptions scoped(m_option_names, m_option_values, m_option_used);
    petsc_check(KSPSolve(m_ksp, b.raw(), x.raw()), ("KSPSolve (" + m_name + ")").c_str());
  }
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  petsc_check(KSPGetConvergedReason(m_ksp, &reason), "KSPGetConvergedReason");
  petsc_check(KSPGetIterationNumber(m_ksp, &result.iterations), "KSPGetIterationNumber");
  a.residual(b, x, r);
  result.final_residual = r.norm();
  result.reason = reason_text(reason);
  result.converged = reason > 0;

  if (!m_checked_options)
    check_options_used();
  const bool capped = reason == KSP_DIVERGED_ITS && m_options.allow_max_iterations;
  if ((reason < 0 && !capped) || !std::isfinite(result.final_residual)) {
    std::ostringstream out;
    out << "linear solver '" << m_name << "'";
    if (!m_context.empty())
      out << " (" << m_context << ")";
    out << " failed: " << result.reason << " after " << result.iterations
        << " iterations, residual " << result.initial_residual << " -> " << result.final_residual
        << " (" << m_options.ksp_type << "/" << m_options.pc_type << ")";
    throw NumericalError(out.str());
  }
  return result;
}

LinearSolveResult LinearSolver::solve_into_cells(PetscMatrix& matrix, const FaceMatrix& system,
                                                 const LocalMesh& mesh, std::span<Real> field) {
  const LocalMesh* const meshes[] = {&mesh};
  const std::span<Real> fields[] = {field};
  return solve_into_cells(matrix, std::span<const FaceMatrix>(&system, 1), meshes, fields);
}

LinearSolveResult LinearSolver::solve_into_cells(PetscMatrix& matrix,
                                                 std::span<const FaceMatrix> systems,
                                                 std::span<const LocalMesh* const> meshes,
                                                 std::span<const std::span<Real>> fields) {
  const std::size_t n = static_cast<std::size_t>(matrix.n_grids());
  if (systems.size() != n || meshes.size() != n || fields.size() != n)
    throw std::logic_error("LinearSolver::solve_into_cells (" + m_name +
                           "): one system, mesh and field per grid needed");
  for (std::size_t g = 0; g < n; ++g) {
    if (fields[g].size() != static_cast<std::size_t>(meshes[g]->topology.n_cells()))
      throw std::logic_error("LinearSolver::solve_into_cells (" + m_name + "): field of grid " +
                             std::to_string(g) + " is not sized for its owned and ghost cells");
  }
  matrix.assemble(systems);
  PetscVector& rhs = work_vector(m_rhs, matrix);
  PetscVector& x = work_vector(m_solution, matrix);
  for (std::size_t g = 0; g < n; ++g) {
    rhs.from_cells(static_cast<int>(g), systems[g].source);
    x.from_cells(static_cast<int>(g), fields[g]);
  }
  const LinearSolveResult result = solve(matrix, rhs, x);
  for (std::size_t g = 0; g < n; ++g) {
    x.to_cells(static_cast<int>(g), fields[g]);
    exchange_halo(matrix.communicator(), meshes[g]->halo, fields[g]);
  }
  return result;
}

}  // namespace oversea
