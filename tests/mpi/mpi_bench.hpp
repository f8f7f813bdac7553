#pragma once
// What the MPI benchmarks share: MPI's start with this process's rank and the number of ranks,
// and a barrier that waits without spinning (MPI_Barrier polls a core, which would slow the one
// rank measured alone).
#include <mpi.h>
#include <unistd.h>

struct MpiWorld {
  int rank = 0, ranks = 1;
};

inline MpiWorld start_mpi(int* argc, char*** argv) {
  MPI_Init(argc, argv);
  MpiWorld w;
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &w.ranks);
  return w;
}

inline void quiet_barrier() {
  MPI_Request req;
  MPI_Ibarrier(MPI_COMM_WORLD, &req);
  for (int done = 0; !done;) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (!done) usleep(2000);
  }
}
