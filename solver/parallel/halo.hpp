#pragma once
// The halo exchange of a distributed run: each rank holds one piece (sub_mesh.hpp, its part its
// rank) and, before every residual evaluation, takes its ghosts' states from the ranks that own
// them; and the sums over ranks of what the owned cells contribute (residual norms, loads).
// Point-to-point MPI (nonblocking receives and sends, one message per neighbour and exchange);
// the lists are set up once, and the buffers on the first exchange of each element type, so
// that the time loop allocates nothing.
#include <mpi.h>

#include <vector>

#include "distribution.hpp"
#include "sub_mesh.hpp"

namespace ft::parallel {

class Halo : public Distribution {
 public:
  // Collective over comm: every rank passes its own piece, whose part is its rank.
  Halo(MPI_Comm comm, const SubMesh& piece);

  void sum(double* x, int n) const override;
  void max(double* x, int n) const override;
  using Distribution::max;
  using Distribution::sum;
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  int neighbours() const { return int(links_.size()); }

 private:
  struct Link {
    int rank;
    std::vector<mesh::Index> send, recv;      // local cells: owned ones it needs, ghosts it owns
    size_t send_offset = 0, recv_offset = 0;  // in elements, into the buffers
  };
  void exchange_bytes(void* data, size_t element_bytes) override;
  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  std::vector<Link> links_;
  size_t send_count_ = 0, recv_count_ = 0;
  std::vector<unsigned char> send_buffer_, recv_buffer_;
  std::vector<MPI_Request> requests_;
};

}  // namespace ft::parallel
