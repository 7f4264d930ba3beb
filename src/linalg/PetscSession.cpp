#include "linalg/PetscSession.hpp"

#include <sstream>

#include "core/Error.hpp"

namespace oversea {

PetscSession::PetscSession(const std::vector<std::string>& options) {
  PetscBool running = PETSC_FALSE;
  PetscInitialized(&running);
  if (!running) {
    // No argc/argv: PETSc options come from the case file, never from the
    // command line of `oversea`, so a stray argument cannot change numerics.
    petsc_check(PetscInitializeNoArguments(), "PetscInitialize");
    m_owns = true;
  }
  for (std::size_t i = 0; i < options.size(); ++i) {
    const bool has_value = i + 1 < options.size() && options[i + 1].rfind('-', 0) != 0;
    petsc_check(PetscOptionsSetValue(nullptr, options[i].c_str(),
                                     has_value ? options[i + 1].c_str() : nullptr),
                "PetscOptionsSetValue");
    if (has_value)
      ++i;
  }
}

PetscSession::~PetscSession() {
  if (m_owns)
    PetscFinalize();
}

void petsc_check(PetscErrorCode code, const char* what) {
  if (code == 0)
    return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  std::ostringstream out;
  out << "PETSc error in " << what << ": " << (text ? text : "unknown") << " (code " << code << ")";
  throw NumericalError(out.str());
}

std::string petsc_version() {
  std::ostringstream out;
  out << PETSC_VERSION_MAJOR << '.' << PETSC_VERSION_MINOR << '.' << PETSC_VERSION_SUBMINOR;
  return out.str();
}

bool petsc_has_hypre() {
#if defined(PETSC_HAVE_HYPRE)
  return true;
#else
  return false;
#endif
}

}  // namespace oversea
