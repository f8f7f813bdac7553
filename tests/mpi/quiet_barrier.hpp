#pragma once
// What the MPI benchmarks share: a barrier that waits without spinning (MPI_Barrier polls a core,
// which would slow the one rank measured alone).
#include <mpi.h>
#include <unistd.h>

inline void quiet_barrier() {
  MPI_Request req;
  MPI_Ibarrier(MPI_COMM_WORLD, &req);
  for (int done = 0; !done;) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (!done) usleep(2000);
  }
}
