// The note's method, distributed: a case's steady start and free oscillation to trim, first in one
// process on 1 and on N OpenMP threads (rank 0 alone, the other ranks waiting without spinning),
// then on the N ranks with one thread each. Prints each run's steps, trim (the band's mean alpha) and wall
// time: the trims should agree within the inner iterations' convergence, the time is the speed-up.
//   mpiexec --bind-to none -n 2 trim_bench [CASE [MAX_STEPS]]   (default cases/note_case3.json)
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "case_geometry.hpp"
#include "distributed_compare.hpp"
#include "io/case_file.hpp"
#include "placement.hpp"
#include "ranks.hpp"

using namespace ft;

using Trim = app::CaseSolution;

int main(int argc, char** argv) {
  const app::RankScope scope(&argc, &argv);
  const int rank = app::ranks().rank, ranks = app::ranks().ranks;
  const std::string case_path = argc > 1 ? argv[1] : FREETRIM_SOURCE_DIR "/cases/note_case3.json";
  if (const char* cache = std::getenv("FREETRIM_MESH_CACHE")) meshgen::set_mesh_cache(cache);
  io::Case c = io::load_case(case_path);
  if (argc > 2) c.dynamics.max_steps = std::atol(argv[2]);  // a shorter measurement
  const mesh::TetMesh whole = app::shared_mesh(c, c.name);
  std::cout.setstate(std::ios::failbit);  // the solvers' own lines
  Trim one_thread, serial;
  if (rank == 0) {
    omp_set_num_threads(1);
    one_thread = app::solve_case(whole, nullptr, c, true);
    omp_set_num_threads(ranks);
    serial = app::solve_case(whole, nullptr, c, true);
  }
  app::quiet_barrier();
  omp_set_num_threads(1);
  const app::Placement place(whole);
  const Trim distributed = app::solve_case(place.mesh(), place.distribution(), c, true);
  // Per rank: owned cells, seconds in MPI (none in one process, which has no distribution).
  const parallel::Distribution* d = place.distribution();
  const std::vector<double> per_rank =
      app::gather_on_root({double(place.owned_cells()), d ? d->communication_seconds() : 0.0});
  if (rank == 0) {
    std::printf("%s, %d cells\n", case_path.c_str(), whole.n_cells());
    auto print = [](const char* what, const Trim& t) {
      std::printf(
          "  %-28s %5ld steady iterations, %4ld steps (%s), alpha %.6f deg, band mean %.6f deg, %.1f s\n"
          "  %-28s (steady start %.1f s; motion: flow %.1f s, mesh motion %.1f s)\n",
          what, t.iterations, t.steps, t.stopped_by.c_str(), t.alpha_deg, t.band_mean_deg, t.seconds, "",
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
                distributed.band_mean_deg - serial.band_mean_deg, one_thread.seconds / distributed.seconds,
                serial.seconds / distributed.seconds, ranks);
  }
  return 0;
}
