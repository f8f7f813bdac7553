// Strong scaling of the distributed steady iteration, measured in one run: note case 3's flow
// and steady keys on a capsule mesh, a fixed number of second-order LU-SGS iterations from the
// free stream,
// first in one process on 1 and on N OpenMP threads (rank 0 alone, the other ranks waiting
// without spinning), then on the N ranks with one thread each. Prints the seconds per iteration,
// the speed-ups, each rank's cells and ghosts, and the loads of each (the distributed LU-SGS takes
// another path, so they agree as far as the iterations have converged).
//   mpiexec -n 2 scaling_bench [LEVEL [ITERATIONS [CASE]]]   (LEVEL coarse, medium or fine)
#include <mpi.h>
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "parallel/halo.hpp"
#include "mpi_bench.hpp"
#include "parallel/partition.hpp"
#include "parallel/sub_mesh.hpp"
#include "run/steady.hpp"

using namespace ft;

namespace {
// One process's mesh, sent from rank 0 (which meshes it or reads the mesh cache).
mesh::RawMesh shared_mesh(const std::string& level, int rank) {
  mesh::RawMesh raw;
  long sizes[3] = {0, 0, 0};
  if (rank == 0) {
    raw = meshgen::generate_mesh(io::reference_capsule_case(level));
    sizes[0] = long(raw.nodes.size()), sizes[1] = long(raw.tets.size()), sizes[2] = long(raw.boundary_faces.size());
  }
  MPI_Bcast(sizes, 3, MPI_LONG, 0, MPI_COMM_WORLD);
  raw.nodes.resize(size_t(sizes[0]));
  raw.tets.resize(size_t(sizes[1]));
  raw.boundary_faces.resize(size_t(sizes[2]));
  raw.boundary_tags.resize(size_t(sizes[2]));
  MPI_Bcast(raw.nodes.data(), int(3 * sizes[0]), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(raw.tets.data(), int(4 * sizes[1]), MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Bcast(raw.boundary_faces.data(), int(3 * sizes[2]), MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Bcast(raw.boundary_tags.data(), int(sizes[2]), MPI_INT, 0, MPI_COMM_WORLD);
  return raw;
}

run::SteadyResult iterate(const mesh::TetMesh& m, const io::Case& c, parallel::Distribution* d) {
  flow::Residual residual(m, run::flow_config_from_case(c));
  residual.set_distribution(d);
  std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
  return run::solve_steady(residual, q, c);
}
}  // namespace

int main(int argc, char** argv) {
  const auto [rank, ranks] = start_mpi(&argc, &argv);
  const std::string level = argc > 1 ? argv[1] : "medium";
  const long iterations = argc > 2 ? std::atol(argv[2]) : 20;
  const std::string case_path = argc > 3 ? argv[3] : FREETRIM_SOURCE_DIR "/cases/note_case3.json";
  if (const char* cache = std::getenv("FREETRIM_MESH_CACHE")) meshgen::set_mesh_cache(cache);
  nlohmann::ordered_json j = io::load_case(case_path).resolved;
  j["steady"]["solver"] = "lu_sgs";
  j["steady"]["max_iterations"] = iterations;
  j["steady"]["history_every"] = 1000000;
  j["steady"]["first_order_iterations"] = 0;  // the second-order operator from the first iteration
  const io::Case c = io::parse_case(j.dump(), case_path);
  const mesh::TetMesh whole = mesh::TetMesh::build(shared_mesh(level, rank), "capsule " + level);
  std::cout.setstate(std::ios::failbit);  // the solver's own messages, once per rank: not wanted here
  double serial[2] = {0, 0}, cm_serial = 0;
  if (rank == 0) {
    for (int t = 1; t <= 2; ++t) {
      omp_set_num_threads(t == 1 ? 1 : ranks);
      const run::SteadyResult r = iterate(whole, c, nullptr);
      serial[t - 1] = r.seconds / double(r.iterations), cm_serial = r.loads.cm;
    }
  }
  quiet_barrier();
  omp_set_num_threads(1);
  const parallel::SubMesh piece = parallel::extract_sub_mesh(whole, parallel::partition_cells(whole, ranks), rank);
  parallel::Halo halo(MPI_COMM_WORLD, piece);
  MPI_Barrier(MPI_COMM_WORLD);
  const run::SteadyResult r = iterate(piece.mesh, c, &halo);
  const double per_iteration = halo.max(r.seconds / double(r.iterations));
  std::cout.clear();
  long mine[2] = {piece.n_owned, piece.n_ghosts()};
  std::vector<long> all(size_t(2 * ranks));
  MPI_Gather(mine, 2, MPI_LONG, all.data(), 2, MPI_LONG, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    std::printf("%s capsule mesh, %d cells, %s's flow keys, %ld second-order LU-SGS iterations from the free stream\n",
                level.c_str(), whole.n_cells(), case_path.c_str(), iterations);
    for (int p = 0; p < ranks; ++p)
      std::printf("  rank %d: %ld owned cells, %ld ghosts (%.1f %%)\n", p, all[size_t(2 * p)], all[size_t(2 * p + 1)],
                  100.0 * double(all[size_t(2 * p + 1)]) / double(all[size_t(2 * p)]));
    std::printf("  one process, 1 thread:    %.4f s per iteration\n", serial[0]);
    std::printf("  one process, %d threads:   %.4f s per iteration (speed-up %.2f)\n", ranks, serial[1],
                serial[0] / serial[1]);
    std::printf("  %d ranks, 1 thread each:   %.4f s per iteration (speed-up %.2f)\n", ranks, per_iteration,
                serial[0] / per_iteration);
    std::printf("  Cm after %ld iterations: one process %.10e, %d ranks %.10e\n", iterations, cm_serial, ranks,
                r.loads.cm);
    std::printf(
        "{\"level\": \"%s\", \"cells\": %d, \"ranks\": %d, \"iterations\": %ld, \"seconds_1t\": %.6g, "
        "\"seconds_threads\": %.6g, \"seconds_ranks\": %.6g, \"speed_up_threads\": %.4g, "
        "\"speed_up_ranks\": %.4g}\n",
        level.c_str(), whole.n_cells(), ranks, iterations, serial[0], serial[1], per_iteration, serial[0] / serial[1],
        serial[0] / per_iteration);
  }
  MPI_Finalize();
  return 0;
}
