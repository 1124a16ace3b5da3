/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

#include "vd3_sparse.h"

#include <algorithm>
#include <numeric>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void VD3::sparse_exchange(MPI_Comm comm, int tag, const std::vector<int> &dest,
                          const std::vector<std::vector<double>> &msg, std::vector<int> &src,
                          std::vector<std::vector<double>> &got)
{
  std::vector<MPI_Request> sreq(dest.size());
  for (std::size_t i = 0; i < dest.size(); i++)
    MPI_Issend(msg[i].data(), static_cast<int>(msg[i].size()), MPI_DOUBLE, dest[i], tag, comm,
               &sreq[i]);
  std::vector<int> from;
  std::vector<std::vector<double>> in;
  MPI_Request barrier = MPI_REQUEST_NULL;
  bool waiting = false;
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, tag, comm, &flag, &status);
    if (flag) {
      int n = 0;
      MPI_Get_count(&status, MPI_DOUBLE, &n);
      in.emplace_back(n);
      from.push_back(status.MPI_SOURCE);
      MPI_Recv(in.back().data(), n, MPI_DOUBLE, status.MPI_SOURCE, tag, comm, MPI_STATUS_IGNORE);
    }
    int done = 0;
    if (!waiting) {
      MPI_Testall(static_cast<int>(sreq.size()), sreq.data(), &done, MPI_STATUSES_IGNORE);
      if (done) MPI_Ibarrier(comm, &barrier), waiting = true;
    } else {
      MPI_Test(&barrier, &done, MPI_STATUS_IGNORE);
      if (done) break;
    }
  }
  // in rank order, so that sums over the messages do not depend on their arrival
  std::vector<int> order(from.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return from[a] < from[b]; });
  src.resize(from.size());
  got.resize(from.size());
  for (std::size_t i = 0; i < order.size(); i++) {
    src[i] = from[order[i]];
    got[i] = std::move(in[order[i]]);
  }
}
