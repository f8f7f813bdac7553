// ranks.hpp with MPI (FREETRIM_MPI).
#include <mpi.h>

#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "parallel/halo.hpp"
#include "ranks.hpp"

namespace ft::app {

namespace {
Ranks g_ranks;
bool g_started = false;

// Open MPI, MPICH and PMIx launchers name the job's size or this process's rank in these.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMI_RANK", "PMIX_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

template <class T>
void broadcast(std::vector<T>& v, MPI_Datatype type, int per_element) {
  long n = long(v.size());
  MPI_Bcast(&n, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  v.resize(size_t(n));
  MPI_Bcast(v.data(), int(n * per_element), type, 0, MPI_COMM_WORLD);
}
}  // namespace

RankScope::RankScope(int* argc, char*** argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  // OpenMP threads run inside a rank, but only its main thread calls MPI.
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_ranks.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_ranks.ranks);
  if (!g_ranks.root()) std::cout.setstate(std::ios::failbit);
}

RankScope::~RankScope() {
  if (g_started) MPI_Finalize();
}

int RankScope::failed(int code) {
  if (g_ranks.distributed()) {
    std::cerr << std::flush;
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  return code;
}

const Ranks& ranks() { return g_ranks; }

bool any_rank(bool yes) {
  if (!g_ranks.distributed()) return yes;
  int mine = yes ? 1 : 0, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return any != 0;
}

std::vector<double> gather_on_root(const std::vector<double>& mine) {
  if (!g_ranks.distributed()) return mine;
  std::vector<double> all(g_ranks.root() ? mine.size() * size_t(g_ranks.ranks) : 0);
  MPI_Gather(mine.data(), int(mine.size()), MPI_DOUBLE, all.data(), int(mine.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

void quiet_barrier() {
  if (!g_ranks.distributed()) return;
  MPI_Request request;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  for (int done = 0; !done;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (!done) usleep(2000);
  }
}

void broadcast_mesh(mesh::TetMesh& m, nlohmann::ordered_json& summary) {
  if (!g_ranks.distributed()) return;
  mesh::RawMesh raw;
  if (g_ranks.root()) raw = m.to_raw();
  broadcast(raw.nodes, MPI_DOUBLE, 3);
  broadcast(raw.tets, MPI_INT, 4);
  broadcast(raw.boundary_faces, MPI_INT, 3);
  broadcast(raw.boundary_tags, MPI_INT, 1);
  std::string text = g_ranks.root() ? summary.dump() : std::string();
  std::vector<char> chars(text.begin(), text.end());
  broadcast(chars, MPI_CHAR, 1);
  if (g_ranks.root()) return;
  // The root's mesh as it is: already renumbered and oriented, so built again cell for cell.
  m = mesh::TetMesh::build(std::move(raw), "the mesh of rank 0", false);
  summary = nlohmann::ordered_json::parse(chars.begin(), chars.end());
}

std::unique_ptr<parallel::Distribution> make_distribution(const parallel::SubMesh& piece) {
  return std::make_unique<parallel::Halo>(MPI_COMM_WORLD, piece);
}

}  // namespace ft::app
