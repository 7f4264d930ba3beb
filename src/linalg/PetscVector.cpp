#include "linalg/PetscVector.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "linalg/PetscSession.hpp"

namespace oversea {
namespace {

void check_size(std::size_t given, PetscInt expected, bool exact, const char* what) {
  const auto need = static_cast<std::size_t>(expected);
  if (exact ? given != need : given < need) {
    throw std::logic_error(std::string(what) + ": " + std::to_string(given) + " values for " +
                           std::to_string(expected) + " owned cells");
  }
}

}  // namespace

PetscVector::PetscVector(const Communicator& comm, const DofNumbering& dofs)
    : m_row_offset(dofs.row_offsets()) {
  petsc_check(VecCreateMPI(comm.raw(), dofs.n_owned(), dofs.n_global(), &m_vec), "VecCreateMPI");
  petsc_check(VecZeroEntries(m_vec), "VecZeroEntries");
}

PetscVector::PetscVector(Vec vec, std::vector<PetscInt> row_offsets)
    : m_vec(vec), m_row_offset(std::move(row_offsets)) {}

PetscVector::~PetscVector() {
  // No throw from a destructor: a failing VecDestroy can only leak.
  if (m_vec)
    VecDestroy(&m_vec);
}

PetscVector::PetscVector(PetscVector&& other) noexcept
    : m_vec(std::exchange(other.m_vec, nullptr)), m_row_offset(std::move(other.m_row_offset)) {}

PetscVector& PetscVector::operator=(PetscVector&& other) noexcept {
  if (this != &other) {
    if (m_vec)
      VecDestroy(&m_vec);
    m_vec = std::exchange(other.m_vec, nullptr);
    m_row_offset = std::move(other.m_row_offset);
  }
  return *this;
}

PetscVector PetscVector::duplicate() const {
  Vec v = nullptr;
  petsc_check(VecDuplicate(m_vec, &v), "VecDuplicate");
  PetscVector out(v, m_row_offset);
  petsc_check(VecZeroEntries(v), "VecZeroEntries");
  return out;
}

void PetscVector::copy_from(const PetscVector& other) {
  check_same_layout(other, "PetscVector::copy_from");
  petsc_check(VecCopy(other.m_vec, m_vec), "VecCopy");
}

void PetscVector::from_cells(std::span<const Real> owned_values) {
  check_size(owned_values.size(), n_owned(), true, "PetscVector::from_cells");
  PetscScalar* a = nullptr;
  petsc_check(VecGetArrayWrite(m_vec, &a), "VecGetArrayWrite");
  std::copy(owned_values.begin(), owned_values.end(), a);
  petsc_check(VecRestoreArrayWrite(m_vec, &a), "VecRestoreArrayWrite");
}

void PetscVector::from_cells(int grid, std::span<const Real> cell_values) {
  check_size(cell_values.size(), n_owned(grid), false, "PetscVector::from_cells(grid)");
  PetscScalar* a = nullptr;
  // Read-write access: the other grids' entries must survive.
  petsc_check(VecGetArray(m_vec, &a), "VecGetArray");
  std::copy_n(cell_values.begin(), n_owned(grid), a + m_row_offset[grid]);
  petsc_check(VecRestoreArray(m_vec, &a), "VecRestoreArray");
}

void PetscVector::to_cells(std::span<Real> owned_values) const {
  check_size(owned_values.size(), n_owned(), true, "PetscVector::to_cells");
  const PetscScalar* a = nullptr;
  petsc_check(VecGetArrayRead(m_vec, &a), "VecGetArrayRead");
  std::copy_n(a, n_owned(), owned_values.begin());
  petsc_check(VecRestoreArrayRead(m_vec, &a), "VecRestoreArrayRead");
}

void PetscVector::to_cells(int grid, std::span<Real> cell_values) const {
  check_size(cell_values.size(), n_owned(grid), false, "PetscVector::to_cells(grid)");
  const PetscScalar* a = nullptr;
  petsc_check(VecGetArrayRead(m_vec, &a), "VecGetArrayRead");
  std::copy_n(a + m_row_offset[grid], n_owned(grid), cell_values.begin());
  petsc_check(VecRestoreArrayRead(m_vec, &a), "VecRestoreArrayRead");
}

void PetscVector::set(Real value) {
  petsc_check(VecSet(m_vec, value), "VecSet");
}

void PetscVector::axpy(Real alpha, const PetscVector& x) {
  check_same_layout(x, "PetscVector::axpy");
  petsc_check(VecAXPY(m_vec, alpha, x.m_vec), "VecAXPY");
}

Real PetscVector::norm(NormType type) const {
  PetscReal out = 0;
  petsc_check(VecNorm(m_vec, type, &out), "VecNorm");
  return out;
}

PetscInt PetscVector::n_global() const {
  PetscInt n = 0;
  petsc_check(VecGetSize(m_vec, &n), "VecGetSize");
  return n;
}

void PetscVector::check_same_layout(const PetscVector& other, const char* what) const {
  if (other.m_row_offset != m_row_offset)
    throw std::logic_error(std::string(what) + ": vectors of different layouts");
}

}  // namespace oversea
