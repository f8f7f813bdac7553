#pragma once
// What a partition costs a distributed run: per part, the cells it owns, the ghost cells its
// piece holds (sub_mesh.hpp) and those whose limiter it computes again, the parts it exchanges with and
// the states it sends per exchange. The inputs of the scaling model (docs/scaling.md).
#include <vector>

#include "mesh/tet_mesh.hpp"
#include "sub_mesh.hpp"

namespace ft::parallel {

struct PartStats {
  long owned = 0;
  long ghosts = 0;       // all the piece's ghosts
  long face_ghosts = 0;  // of which face neighbours of owned cells (their limiter is computed again)
  long cut_faces = 0;    // interior faces between an owned cell and another part's
  long sent = 0;         // states sent per exchange: (owned cell, part that holds it as a ghost) pairs
  int neighbours = 0;    // parts it receives from (the owners of its ghosts)
};

struct PartitionStats {
  int parts = 0;
  std::vector<PartStats> per_part;
  long cells = 0;
  // Summaries over the parts.
  double mean_owned() const;
  long max_owned() const;
  double mean_ghost_ratio() const;  // ghosts / owned, averaged over the parts
  double work_imbalance() const;    // the most cells a piece computes (owned + face ghosts) over the mean owned
  double mean_neighbours() const;
  int max_neighbours() const;
  double mean_sent() const;   // states sent per exchange per part
  long max_received() const;  // the most ghost states a part receives per exchange
};

PartitionStats partition_stats(const mesh::TetMesh& whole, const std::vector<int>& part, int parts);

}  // namespace ft::parallel
