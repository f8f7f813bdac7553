// The note's method, distributed: a case's steady start and free oscillation to trim, first in one
// process on 1 and on N OpenMP threads (rank 0 alone, the other ranks waiting without spinning),
// then on the N ranks with one thread each. Prints each run's steps, trim (the band's mean alpha) and wall
// time: the trims should agree within the inner iterations' convergence, the time is the speed-up.
//   mpiexec --bind-to none -n 2 trim_bench [CASE [MAX_STEPS]]   (default cases/note_case3.json)
#include <mpi.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "base/seconds_since.hpp"
#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "parallel/halo.hpp"
#include "mpi_bench.hpp"
#include "parallel/partition.hpp"
#include "parallel/sub_mesh.hpp"
#include "run/steady.hpp"
#include "run/unsteady.hpp"

using namespace ft;

namespace {
struct Trim {
  long steady_iterations = 0, steps = 0;
  double alpha = 0, band_mean = 0, seconds = 0;
  double steady_seconds = 0, flow_seconds = 0, motion_seconds = 0;  // of the motion: the flow, the mesh motion
  std::string stopped_by;
};

Trim to_trim(const mesh::TetMesh& m0, const io::Case& c, parallel::Distribution* d) {
  const auto t0 = std::chrono::steady_clock::now();
  mesh::TetMesh m = m0;
  flow::Residual residual(m, run::flow_config_from_case(c));
  residual.set_distribution(d);
  std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
  Trim t;
  const run::SteadyResult r = run::solve_steady(residual, q, c);
  t.steady_iterations = r.iterations, t.steady_seconds = r.seconds;
  const run::UnsteadyResult u = run::run_unsteady(residual, m, q, c, {});
  t.steps = u.steps, t.alpha = u.alpha_deg, t.band_mean = u.band_mean_deg, t.stopped_by = u.stopped_by;
  t.flow_seconds = u.flow_seconds, t.motion_seconds = u.motion_seconds;
  t.seconds = base::seconds_since(t0);
  return t;
}
}  // namespace

int main(int argc, char** argv) {
  const auto [rank, ranks] = start_mpi(&argc, &argv);
  const std::string case_path = argc > 1 ? argv[1] : FREETRIM_SOURCE_DIR "/cases/note_case3.json";
  if (const char* cache = std::getenv("FREETRIM_MESH_CACHE")) meshgen::set_mesh_cache(cache);
  io::Case c = io::load_case(case_path);
  if (argc > 2) c.dynamics.max_steps = std::atol(argv[2]);  // a shorter measurement
  // Every rank meshes (the mesh cache, when set, makes that a read; the mesher is deterministic).
  const mesh::TetMesh whole = mesh::TetMesh::build(meshgen::generate_mesh(c), c.name);
  std::cout.setstate(std::ios::failbit);  // the solvers' own lines, once per rank
  Trim one_thread, serial;
  if (rank == 0) {
    omp_set_num_threads(1);
    one_thread = to_trim(whole, c, nullptr);
    omp_set_num_threads(ranks);
    serial = to_trim(whole, c, nullptr);
  }
  quiet_barrier();
  omp_set_num_threads(1);
  const parallel::SubMesh piece = parallel::extract_sub_mesh(whole, parallel::partition_cells(whole, ranks), rank);
  parallel::Halo halo(MPI_COMM_WORLD, piece);
  const Trim distributed = to_trim(piece.mesh, c, &halo);
  std::cout.clear();
  std::vector<double> per_rank(size_t(2 * ranks));  // owned cells, seconds in MPI
  const double mine[2] = {double(piece.n_owned), halo.communication_seconds()};
  MPI_Gather(mine, 2, MPI_DOUBLE, per_rank.data(), 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    std::printf("%s, %d cells\n", case_path.c_str(), whole.n_cells());
    auto print = [](const char* what, const Trim& t) {
      std::printf(
          "  %-28s %5ld steady iterations, %4ld steps (%s), alpha %.6f deg, band mean %.6f deg, %.1f s\n"
          "  %-28s (steady start %.1f s; motion: flow %.1f s, mesh motion %.1f s)\n",
          what, t.steady_iterations, t.steps, t.stopped_by.c_str(), t.alpha, t.band_mean, t.seconds, "",
          t.steady_seconds, t.flow_seconds, t.motion_seconds);
    };
    char label[64];
    print("one process, 1 thread:", one_thread);
    std::snprintf(label, sizeof label, "one process, %d threads:", ranks);
    print(label, serial);
    std::snprintf(label, sizeof label, "%d ranks, 1 thread each:", ranks);
    print(label, distributed);
    for (int p = 0; p < ranks; ++p)
      std::printf("  rank %d: %.0f owned cells, %.1f s in exchanges and reductions (messages and waiting)\n", p,
                  per_rank[size_t(2 * p)], per_rank[size_t(2 * p + 1)]);
    std::printf("  trim difference %.2e deg; speed-up %.2f over 1 thread, %.2f over %d threads\n",
                distributed.band_mean - serial.band_mean, one_thread.seconds / distributed.seconds,
                serial.seconds / distributed.seconds, ranks);
  }
  MPI_Finalize();
  return 0;
}
