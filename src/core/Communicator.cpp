#include "core/Communicator.hpp"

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
