#include "linalg/PetscMatrix.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "linalg/PetscSession.hpp"

namespace oversea {
namespace {

// Collective input checks: PETSc's COO calls are collective, so a rank that
// found an error must not leave the others waiting inside one. Every rank
// throws, with its own message or a pointer to the rank that failed.
void throw_if_any_rank_failed(const Communicator& comm, const std::string& local_error) {
  int failed = local_error.empty() ? 0 : 1;
  int any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, comm.raw());
  if (any == 0)
    return;
  if (failed)
    throw std::logic_error(local_error);
  throw std::logic_error("PetscMatrix: inconsistent input on another rank");
}

}  // namespace

PetscMatrix::PetscMatrix(const Communicator& comm, const DofNumbering& dofs,
                         const std::vector<const LocalMesh*>& grids,
                         const std::vector<std::vector<ExtraCoupling>>& pattern_extras)
    : m_comm(comm) {
  build(dofs, grids, pattern_extras);
}

PetscMatrix::PetscMatrix(const Communicator& comm, const DofNumbering& dofs, const LocalMesh& grid,
                         const std::vector<ExtraCoupling>& pattern_extras)
    : m_comm(comm) {
  build(dofs, {&grid}, {pattern_extras});
}

void PetscMatrix::build(const DofNumbering& dofs, const std::vector<const LocalMesh*>& grids,
                        const std::vector<std::vector<ExtraCoupling>>& pattern_extras) {
  std::string error;
  if (static_cast<int>(grids.size()) != dofs.n_grids()) {
    error = "PetscMatrix: " + std::to_string(grids.size()) + " grids for a numbering of " +
            std::to_string(dofs.n_grids());
  } else if (!pattern_extras.empty() && pattern_extras.size() != grids.size()) {
    error = "PetscMatrix: extra couplings for " + std::to_string(pattern_extras.size()) +
            " grids, system of " + std::to_string(grids.size());
  }
  for (std::size_t g = 0; error.empty() && g < grids.size(); ++g) {
    const MeshTopology& t = grids[g]->topology;
    if (t.n_cells() != dofs.n_cells(static_cast<int>(g)) ||
        t.n_owned_cells != dofs.n_owned(static_cast<int>(g)))
      error = "PetscMatrix: grid " + std::to_string(g) + " is not the mesh that was numbered";
  }
  throw_if_any_rank_failed(m_comm, error);

  m_row_offset = dofs.row_offsets();
  std::size_t n_entries = 0;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const MeshTopology& t = grids[g]->topology;
    const std::size_t n_extra = pattern_extras.empty() ? 0 : pattern_extras[g].size();
    n_entries += static_cast<std::size_t>(t.n_owned_cells) +
                 2 * static_cast<std::size_t>(t.n_internal_faces()) + n_extra;
  }
  // Built once per pattern; the index arrays are dropped once PETSc has them.
  std::vector<PetscInt> rows, cols;
  rows.reserve(n_entries);
  cols.reserve(n_entries);
  for (std::size_t g = 0; g < grids.size() && error.empty(); ++g) {
    const int grid = static_cast<int>(g);
    const MeshTopology& t = grids[g]->topology;
    GridBlock block;
    block.n_owned = t.n_owned_cells;
    block.n_internal = t.n_internal_faces();
    block.first_value = rows.size();
    for (Index c = 0; c < t.n_owned_cells; ++c) {
      rows.push_back(dofs.global(grid, c));
      cols.push_back(dofs.global(grid, c));
    }
    for (Index f = 0; f < t.n_internal_faces(); ++f) {
      rows.push_back(dofs.global(grid, t.owner[f]));
      cols.push_back(dofs.global(grid, t.neighbour[f]));
    }
    for (Index f = 0; f < t.n_internal_faces(); ++f) {
      // A ghost neighbour's row belongs to another rank, which has the same
      // face with the roles swapped: the entry is skipped here (negative row).
      const bool owned = t.neighbour[f] < t.n_owned_cells;
      rows.push_back(owned ? dofs.global(grid, t.neighbour[f]) : -1);
      cols.push_back(dofs.global(grid, t.owner[f]));
    }
    if (!pattern_extras.empty()) {
      for (const ExtraCoupling& e : pattern_extras[g]) {
        if (e.row < 0 || e.row >= t.n_owned_cells || e.column < 0 || e.column >= dofs.n_stacked()) {
          error = "PetscMatrix: extra coupling (row " + std::to_string(e.row) + ", column " +
                  std::to_string(e.column) + ") of grid " + std::to_string(g) +
                  " is outside the owned rows or the stacked local cells";
          break;
        }
        rows.push_back(dofs.global(grid, e.row));
        cols.push_back(dofs.global_of_stacked(e.column));
        block.extras.push_back({e.row, e.column, 0.0});
      }
    }
    m_grids.push_back(std::move(block));
  }
  throw_if_any_rank_failed(m_comm, error);

  petsc_check(MatCreate(m_comm.raw(), &m_mat), "MatCreate");
  petsc_check(MatSetSizes(m_mat, dofs.n_owned(), dofs.n_owned(), dofs.n_global(), dofs.n_global()),
              "MatSetSizes");
  // AIJ: SeqAIJ on one rank, MPIAIJ on several.
  petsc_check(MatSetType(m_mat, MATAIJ), "MatSetType");
  petsc_check(
      MatSetPreallocationCOO(m_mat, static_cast<PetscCount>(rows.size()), rows.data(), cols.data()),
      "MatSetPreallocationCOO");
  m_values.assign(rows.size(), 0.0);
}

PetscMatrix::~PetscMatrix() {
  if (m_mat)
    MatDestroy(&m_mat);
}

PetscMatrix::PetscMatrix(PetscMatrix&& other) noexcept
    : m_comm(other.m_comm),
      m_mat(std::exchange(other.m_mat, nullptr)),
      m_grids(std::move(other.m_grids)),
      m_row_offset(std::move(other.m_row_offset)),
      m_values(std::move(other.m_values)) {}

PetscMatrix& PetscMatrix::operator=(PetscMatrix&& other) noexcept {
  if (this != &other) {
    if (m_mat)
      MatDestroy(&m_mat);
    m_comm = other.m_comm;
    m_mat = std::exchange(other.m_mat, nullptr);
    m_grids = std::move(other.m_grids);
    m_row_offset = std::move(other.m_row_offset);
    m_values = std::move(other.m_values);
  }
  return *this;
}

bool PetscMatrix::matches_pattern(std::span<const FaceMatrix> systems) const {
  if (systems.size() != m_grids.size())
    return false;
  for (std::size_t g = 0; g < m_grids.size(); ++g) {
    const auto& mine = m_grids[g].extras;
    const auto& theirs = systems[g].extra;
    if (!std::equal(mine.begin(), mine.end(), theirs.begin(), theirs.end(),
                    [](const ExtraCoupling& a, const ExtraCoupling& b) {
                      return a.row == b.row && a.column == b.column;
                    }))
      return false;
  }
  return true;
}

void PetscMatrix::assemble(std::span<const FaceMatrix> systems) {
  std::string error;
  if (systems.size() != m_grids.size()) {
    error = "PetscMatrix::assemble: " + std::to_string(systems.size()) +
            " FaceMatrices for a system of " + std::to_string(m_grids.size()) + " grids";
  }
  for (std::size_t g = 0; error.empty() && g < m_grids.size(); ++g) {
    const GridBlock& b = m_grids[g];
    const FaceMatrix& s = systems[g];
    if (s.diagonal.size() != static_cast<std::size_t>(b.n_owned) ||
        s.upper.size() != static_cast<std::size_t>(b.n_internal) ||
        s.lower.size() != static_cast<std::size_t>(b.n_internal)) {
      error = "PetscMatrix::assemble: FaceMatrix of grid " + std::to_string(g) +
              " is sized for another mesh";
    }
  }
  if (error.empty() && !matches_pattern(systems)) {
    error =
        "PetscMatrix::assemble: the extra couplings differ in structure from the matrix's "
        "pattern (overset connectivity changed): build a new PetscMatrix";
  }
  throw_if_any_rank_failed(m_comm, error);

  for (std::size_t g = 0; g < m_grids.size(); ++g) {
    const GridBlock& b = m_grids[g];
    const FaceMatrix& s = systems[g];
    PetscScalar* v = m_values.data() + b.first_value;
    v = std::copy(s.diagonal.begin(), s.diagonal.end(), v);
    v = std::copy(s.upper.begin(), s.upper.end(), v);
    v = std::copy(s.lower.begin(), s.lower.end(), v);
    for (const ExtraCoupling& e : s.extra)
      *v++ = e.value;
  }
  petsc_check(MatSetValuesCOO(m_mat, m_values.data(), INSERT_VALUES), "MatSetValuesCOO");
}

void PetscMatrix::set_constant_null_space() {
  MatNullSpace constants = nullptr;
  petsc_check(MatNullSpaceCreate(m_comm.raw(), PETSC_TRUE, 0, nullptr, &constants),
              "MatNullSpaceCreate");
  const PetscErrorCode code = MatSetNullSpace(m_mat, constants);
  MatNullSpaceDestroy(&constants);  // the matrix holds its own reference
  petsc_check(code, "MatSetNullSpace");
}

void PetscMatrix::multiply(const PetscVector& x, PetscVector& y) const {
  check_layout(x, "PetscMatrix::multiply (x)");
  check_layout(y, "PetscMatrix::multiply (y)");
  petsc_check(MatMult(m_mat, x.raw(), y.raw()), "MatMult");
}

void PetscMatrix::residual(const PetscVector& b, const PetscVector& x, PetscVector& r) const {
  check_layout(b, "PetscMatrix::residual (b)");
  multiply(x, r);
  petsc_check(VecAYPX(r.raw(), -1.0, b.raw()), "VecAYPX");
}

PetscVector PetscMatrix::create_vector() const {
  Vec v = nullptr;
  petsc_check(MatCreateVecs(m_mat, &v, nullptr), "MatCreateVecs");
  PetscVector out(v, m_row_offset);
  petsc_check(VecZeroEntries(v), "VecZeroEntries");
  return out;
}

void PetscMatrix::check_layout(const PetscVector& v, const char* what) const {
  if (!fits(v))
    throw std::logic_error(std::string(what) + ": vector of another layout");
}

}  // namespace oversea
