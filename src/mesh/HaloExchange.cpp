#include "mesh/HaloExchange.hpp"

#include <vector>

namespace oversea {

void exchange_halo(const Communicator& comm, const HaloPlan& plan, std::span<Real> field,
                   int components) {
  const std::size_t n = plan.ranks.size();
  std::vector<std::vector<Real>> send_buf(n), recv_buf(n);
  std::vector<MPI_Request> requests;
  requests.reserve(2 * n);
  constexpr int tag = 7101;
  for (std::size_t i = 0; i < n; ++i) {
    recv_buf[i].resize(plan.recv_cells[i].size() * components);
    requests.emplace_back();
    MPI_Irecv(recv_buf[i].data(), static_cast<int>(recv_buf[i].size()), MPI_DOUBLE, plan.ranks[i],
              tag, comm.raw(), &requests.back());
  }
  for (std::size_t i = 0; i < n; ++i) {
    auto& buf = send_buf[i];
    buf.reserve(plan.send_cells[i].size() * components);
    for (Index c : plan.send_cells[i]) {
      for (int k = 0; k < components; ++k)
        buf.push_back(field[c * components + k]);
    }
    requests.emplace_back();
    MPI_Isend(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, plan.ranks[i], tag, comm.raw(),
              &requests.back());
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < plan.recv_cells[i].size(); ++j) {
      for (int k = 0; k < components; ++k) {
        field[plan.recv_cells[i][j] * components + k] = recv_buf[i][j * components + k];
      }
    }
  }
}

}  // namespace oversea
