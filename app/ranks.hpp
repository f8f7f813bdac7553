#pragma once
// This process's place in an MPI run of freetrim (`mpirun -np N freetrim run CASE`): its rank
// and the number of ranks, MPI's start and end, and what the commands exchange outside the
// solver (the mesh, sent from rank 0). MPI starts only in a process that an MPI launcher
// started; otherwise, and in a build without MPI (FREETRIM_MPI off), it is rank 0 of 1 and
// nothing here touches MPI.
#include <memory>
#include <nlohmann/json.hpp>

#include "mesh/tet_mesh.hpp"
#include "parallel/distribution.hpp"
#include "parallel/sub_mesh.hpp"

namespace ft::app {

struct Ranks {
  int rank = 0, ranks = 1;
  bool root() const { return rank == 0; }
  bool distributed() const { return ranks > 1; }
};

// From MPI's start until its end: the ranks. Only rank 0 prints to stdout (the others' solver
// lines would repeat it). The end, at destruction, waits for every rank.
class RankScope {
 public:
  RankScope(int* argc, char*** argv);
  ~RankScope();
  RankScope(const RankScope&) = delete;
  RankScope& operator=(const RankScope&) = delete;
  // The exit code of a command that failed with `code`: one rank's error stops them all (the
  // others may be waiting for it in an exchange), through MPI_Abort, which does not return.
  int failed(int code);
};

// Set by RankScope (rank 0 of 1 before and without it).
const Ranks& ranks();

// Whether any rank says yes; every rank gets the answer. Collective; in one process, `yes`.
bool any_rank(bool yes);

// Each rank's `mine` (the same length on all), one after the other on rank 0 (elsewhere empty).
std::vector<double> gather_on_root(const std::vector<double>& mine);

// Waits for every rank without spinning (MPI_Barrier polls a core, which would slow a rank that
// works alone meanwhile: a benchmark's reference in one process). Collective.
void quiet_barrier();

// The mesh and its summary, from rank 0 to every rank (the others pass empty ones). Collective.
void broadcast_mesh(mesh::TetMesh& m, nlohmann::ordered_json& summary);

// The MPI exchange (parallel/halo.hpp) for this rank's piece. Collective.
std::unique_ptr<parallel::Distribution> make_distribution(const parallel::SubMesh& piece);

}  // namespace ft::app
