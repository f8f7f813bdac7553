#pragma once
// The halo exchange of a distributed run: each rank holds one piece (sub_mesh.hpp, its part its
// rank) and, before every residual evaluation, takes its ghosts' states from the ranks that own
// them (and, in the spring analogy's sweeps, the displacements of the nodes other ranks own);
// and the sums over ranks of what the owned cells contribute (residual norms, loads).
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
  std::string first_text(const std::string& mine) const override;
  using Distribution::max;
  using Distribution::sum;
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  int neighbours() const { return int(cells_.links.size()); }
  double communication_seconds() const override { return seconds_; }

 private:
  struct Link {
    int rank;
    std::vector<mesh::Index> send, recv;      // local items: owned ones it needs, ones it owns
    size_t send_offset = 0, recv_offset = 0;  // in elements, into the buffers
  };
  // Who sends what to whom, for cells or for nodes.
  struct Plan {
    std::vector<Link> links;
    size_t send_count = 0, recv_count = 0;
  };
  // The plan for items with these global ids and owners (per local item).
  Plan make_plan(const std::vector<mesh::Index>& global, const std::vector<int>& owner) const;
  void run(Plan& plan, unsigned char* data, size_t element_bytes);
  // Who owns what, for the gathers onto rank 0: this rank's owned items (local indices) and, on
  // rank 0, every rank's item count and their global ids in rank order.
  struct Gather {
    std::vector<mesh::Index> local;
    std::vector<int> counts;
    std::vector<mesh::Index> global;
  };
  Gather make_gather(const std::vector<mesh::Index>& global, const std::vector<int>& owner) const;
  void gather_bytes(bool nodes, const void* local, size_t element_bytes, void* whole) const override;
  void exchange_bytes(void* data, size_t element_bytes) override;
  void exchange_node_bytes(void* data, size_t element_bytes) override;
  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  Plan cells_, nodes_;
  Gather gather_cells_, gather_nodes_;
  std::vector<unsigned char> send_buffer_, recv_buffer_;
  std::vector<MPI_Request> requests_;
  mutable double seconds_ = 0;
};

}  // namespace ft::parallel
