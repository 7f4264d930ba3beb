#include "core/Communicator.hpp"

#include <cstdlib>
#include <filesystem>

namespace oversea {

int Communicator::rank() const {
  int r = 0;
  MPI_Comm_rank(m_comm, &r);
  return r;
}

int Communicator::size() const {
  int s = 1;
  MPI_Comm_size(m_comm, &s);
  return s;
}

std::vector<double> Communicator::gather_all(const std::vector<double>& values) const {
  const int n = static_cast<int>(values.size());
  std::vector<int> counts(static_cast<std::size_t>(size())), offsets(counts.size() + 1, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, m_comm);
  for (std::size_t r = 0; r < counts.size(); ++r)
    offsets[r + 1] = offsets[r] + counts[r];
  std::vector<double> all(static_cast<std::size_t>(offsets.back()));
  MPI_Allgatherv(values.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, m_comm);
  return all;
}

double Communicator::sum(double value) const {
  double out = 0;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_SUM, m_comm);
  return out;
}

std::int64_t Communicator::sum(std::int64_t value) const {
  std::int64_t out = 0;
  MPI_Allreduce(&value, &out, 1, MPI_INT64_T, MPI_SUM, m_comm);
  return out;
}

double Communicator::max(double value) const {
  double out = 0;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, m_comm);
  return out;
}

std::string Communicator::broadcast(const std::string& text, int root) const {
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, root, m_comm);
  std::string out = rank() == root ? text : std::string(static_cast<std::size_t>(n), '\0');
  if (n > 0)
    MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, root, m_comm);
  return out;
}

double Communicator::min(double value) const {
  double out = 0;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MIN, m_comm);
  return out;
}

void Communicator::barrier() const {
  MPI_Barrier(m_comm);
}

MpiSession::MpiSession(int* argc, char*** argv) {
  int running = 0;
  MPI_Initialized(&running);
  const bool singleton = std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr;
  if (!running && singleton) {
    setenv("OMPI_MCA_pml", "ob1", 0);
    setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
    std::string pattern = (std::filesystem::temp_directory_path() / "oversea-mpi-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) {
      m_session_directory = pattern;
      setenv("OMPI_MCA_orte_tmpdir_base", m_session_directory.c_str(), 1);
    }
  }
  if (!running) {
    MPI_Init(argc, argv);
    m_owns = true;
  }
}

MpiSession::~MpiSession() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (m_owns && !finalized)
    MPI_Finalize();
}

}  // namespace oversea
