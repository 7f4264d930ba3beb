#pragma once
// Error types of oversea. Every user-facing failure is one of these, and each
// maps to one exit status of the `oversea` command (DESIGN.md, "Contracts").

#include <stdexcept>
#include <string>

namespace oversea {

/// Exit statuses of the `oversea` command.
enum class ExitStatus : int {
  success = 0,
  internal = 1,
  bad_input = 2,
  numerical = 3,
  contact = 4
};

/// Base of every oversea exception: a message a user can act on, and the exit
/// status the command returns when it reaches `main`.
class Error : public std::runtime_error {
 public:
  Error(const std::string& message, ExitStatus status)
      : std::runtime_error(message), m_status(status) {}
  /// Exit status that `main` returns for this error.
  ExitStatus status() const { return m_status; }

 private:
  ExitStatus m_status;
};

/// Bad input: a case file, a grid file, a command-line argument. The message
/// names the file, line, key or cell and what was expected.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(message, ExitStatus::bad_input) {}
};

/// Numerical failure: non-finite values, divergence, a broken mesh discovered
/// while computing. The last good state is kept by whoever catches it.
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& message) : Error(message, ExitStatus::numerical) {}
};

/// Bodies in contact during a run.
class ContactError : public Error {
 public:
  explicit ContactError(const std::string& message) : Error(message, ExitStatus::contact) {}
};

/// Throws InputError(message) unless `condition` holds. For user input only;
/// internal invariants use assert-style debug checks.
inline void require_input(bool condition, const std::string& message) {
  if (!condition)
    throw InputError(message);
}

}  // namespace oversea
