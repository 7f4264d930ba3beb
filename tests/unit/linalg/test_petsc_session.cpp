// PETSc is reachable with the preconditioners the pressure solver will use:
// a 2-D Poisson problem solved by CG with hypre's BoomerAMG and with GAMG,
// on however many ranks the test runs on (ctest runs 1 and 2).
#include <gtest/gtest.h>
#include <petscksp.h>

#include "core/Error.hpp"
#include "linalg/PetscSession.hpp"

namespace oversea {
namespace {

class PetscEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { m_session = std::make_unique<PetscSession>(); }
  void TearDown() override { m_session.reset(); }

 private:
  std::unique_ptr<PetscSession> m_session;
};
const auto* const k_petsc_environment = ::testing::AddGlobalTestEnvironment(new PetscEnvironment);

// Assembles the 5-point Laplacian on n×n cells (Dirichlet), solves A x = A·1
// and returns the iteration count; checks the solution is 1 everywhere.
PetscInt solve_poisson(PetscInt n, const char* pc, const char* hypre_type) {
  Mat a;
  Vec x, b, ones;
  KSP ksp;
  PC prec;
  const PetscInt size = n * n;
  petsc_check(MatCreateAIJ(PETSC_COMM_WORLD, PETSC_DECIDE, PETSC_DECIDE, size, size, 5, nullptr, 2,
                           nullptr, &a),
              "MatCreateAIJ");
  PetscInt begin, end;
  petsc_check(MatGetOwnershipRange(a, &begin, &end), "MatGetOwnershipRange");
  for (PetscInt row = begin; row < end; ++row) {
    const PetscInt i = row % n, j = row / n;
    PetscInt cols[5];
    PetscScalar vals[5];
    int k = 0;
    cols[k] = row;
    vals[k++] = 4.0;
    if (i > 0)
      cols[k] = row - 1, vals[k++] = -1.0;
    if (i < n - 1)
      cols[k] = row + 1, vals[k++] = -1.0;
    if (j > 0)
      cols[k] = row - n, vals[k++] = -1.0;
    if (j < n - 1)
      cols[k] = row + n, vals[k++] = -1.0;
    petsc_check(MatSetValues(a, 1, &row, k, cols, vals, INSERT_VALUES), "MatSetValues");
  }
  petsc_check(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  petsc_check(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  petsc_check(MatCreateVecs(a, &x, &b), "MatCreateVecs");
  petsc_check(VecDuplicate(x, &ones), "VecDuplicate");
  petsc_check(VecSet(ones, 1.0), "VecSet");
  petsc_check(MatMult(a, ones, b), "MatMult");
  petsc_check(KSPCreate(PETSC_COMM_WORLD, &ksp), "KSPCreate");
  petsc_check(KSPSetOperators(ksp, a, a), "KSPSetOperators");
  petsc_check(KSPSetType(ksp, KSPCG), "KSPSetType");
  petsc_check(KSPGetPC(ksp, &prec), "KSPGetPC");
  petsc_check(PCSetType(prec, pc), "PCSetType");
  if (hypre_type)
    petsc_check(PCHYPRESetType(prec, hypre_type), "PCHYPRESetType");
  petsc_check(KSPSetTolerances(ksp, 1e-10, 1e-50, PETSC_DEFAULT, 200), "KSPSetTolerances");
  petsc_check(KSPSolve(ksp, b, x), "KSPSolve");
  KSPConvergedReason reason;
  PetscInt iterations;
  petsc_check(KSPGetConvergedReason(ksp, &reason), "KSPGetConvergedReason");
  petsc_check(KSPGetIterationNumber(ksp, &iterations), "KSPGetIterationNumber");
  EXPECT_GT(reason, 0) << "KSP did not converge with " << pc;
  petsc_check(VecAXPY(x, -1.0, ones), "VecAXPY");
  PetscReal error;
  petsc_check(VecNorm(x, NORM_INFINITY, &error), "VecNorm");
  EXPECT_LT(error, 1e-7) << pc;
  KSPDestroy(&ksp);
  VecDestroy(&x);
  VecDestroy(&b);
  VecDestroy(&ones);
  MatDestroy(&a);
  return iterations;
}

TEST(PetscSession, ReportsVersionAndHypre) {
  EXPECT_EQ(petsc_version().substr(0, 4), "3.18");
  EXPECT_TRUE(petsc_has_hypre());
}

TEST(PetscSession, BoomerAmgSolvesPoissonInFewIterations) {
  const PetscInt iterations = solve_poisson(200, PCHYPRE, "boomeramg");
  EXPECT_LE(iterations, 15);
}

TEST(PetscSession, GamgSolvesPoissonInFewIterations) {
  const PetscInt iterations = solve_poisson(200, PCGAMG, nullptr);
  EXPECT_LE(iterations, 30);
}

TEST(PetscSession, ErrorCodeBecomesNumericalErrorWithContext) {
  try {
    petsc_check(PETSC_ERR_ARG_OUTOFRANGE, "MatSetValues of row 12");
    FAIL() << "expected an exception";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("MatSetValues of row 12"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("range"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace oversea
