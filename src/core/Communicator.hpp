#pragma once
// Non-owning handle on an MPI communicator with the few collectives oversea
// uses. Passed explicitly; there is no global communicator in the code.

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace oversea {

/// A view of an MPI communicator (MPI_COMM_WORLD by default).
class Communicator {
 public:
  explicit Communicator(MPI_Comm comm = MPI_COMM_WORLD) : m_comm(comm) {}
  /// Rank of this process.
  int rank() const;
  /// Number of ranks.
  int size() const;
  /// The raw communicator, for PETSc and MPI calls.
  MPI_Comm raw() const { return m_comm; }
  /// Sum over ranks.
  double sum(double value) const;
  /// Sum over ranks.
  std::int64_t sum(std::int64_t value) const;
  /// Maximum over ranks.
  double max(double value) const;
  /// Minimum over ranks.
  double min(double value) const;
  /// Every rank's `values`, concatenated in rank order, on every rank.
  std::vector<double> gather_all(const std::vector<double>& values) const;
  /// `text` as held by rank `root`, on every rank.
  std::string broadcast(const std::string& text, int root) const;
  /// Waits for every rank.
  void barrier() const;

 private:
  MPI_Comm m_comm;
};

/// Starts MPI when constructed and finalises it when destroyed, unless MPI was
/// already running (then it leaves it alone). One per process, in main().
///
/// A process not launched by mpirun starts as an OpenMPI singleton. Those get
/// the fast start-up settings of TOOLCHAIN.md, and a session directory of their
/// own: concurrent singletons (ctest -j, several runs at once) otherwise share
/// /tmp/ompi.<host>.<uid> and one's clean-up breaks another's start-up.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

 private:
  bool m_owns = false;
  std::string m_session_directory;  ///< removed after MPI_Finalize; empty under mpirun
};

}  // namespace oversea
