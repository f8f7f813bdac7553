#include "bench_distributed.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "base/seconds_since.hpp"
#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "distributed_compare.hpp"
#include "placement.hpp"
#include "ranks.hpp"
#include "run/steady.hpp"

namespace ft::app {

namespace {
using base::seconds_since;

// The case's steady solve as a fixed number of second-order LU-SGS iterations from the free
// stream (no history, no stop on the residual): the same work in one process and on the ranks.
io::Case fixed_iterations(const std::string& case_path, long iterations) {
  nlohmann::ordered_json j = io::load_case(case_path).resolved;
  j["steady"]["solver"] = "lu_sgs";
  j["steady"]["max_iterations"] = iterations;
  j["steady"]["residual_orders"] = 16;
  j["steady"]["history_every"] = 1000000;
  j["steady"]["first_order_iterations"] = 0;
  return io::parse_case(j.dump(), case_path);
}

struct Timing {
  double evaluation = 0, iteration = 0, cm = 0;
};

// One residual evaluation (the ghosts' exchange first, when distributed) `repeats` times, then
// the steady iterations; seconds of the slowest rank.
Timing measure(const mesh::TetMesh& m, parallel::Distribution* d, const io::Case& c, std::vector<flow::State> q,
               int repeats, std::vector<flow::State>& r) {
  Timing t;
  flow::Residual residual(m, run::flow_config_from_case(c));
  residual.set_distribution(d);
  r.assign(q.size(), flow::State{});
  residual.evaluate(q, {}, r);  // warm-up
  if (d) d->max(0.0);           // (every rank starts together)
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) {
    if (d) d->exchange(q);
    residual.evaluate(q, {}, r);
  }
  t.evaluation = seconds_since(t0) / repeats;
  flow::Residual steady(m, run::flow_config_from_case(c));
  steady.set_distribution(d);
  std::vector<flow::State> qs(q.size(), steady.config().free_stream.state());
  const run::SteadyResult s = run::solve_steady(steady, qs, c);
  t.iteration = s.seconds / double(s.iterations), t.cm = s.loads.cm;
  if (d) t.evaluation = d->max(t.evaluation), t.iteration = d->max(t.iteration);
  return t;
}
}  // namespace

nlohmann::ordered_json run_bench_distributed(const std::string& level, int repeats, long iterations,
                                             const std::string& case_path) {
  const Ranks& w = ranks();
  const io::Case c = fixed_iterations(case_path, iterations);
  const int threads = omp_get_max_threads();  // per rank (OMP_NUM_THREADS): hybrid MPI + OpenMP
  const mesh::TetMesh whole = shared_mesh(io::reference_capsule_case(level), "capsule " + level);
  const std::vector<flow::State> q = forming_shock_state(whole, c);
  std::cout << "distributed benchmark: " << level << " capsule mesh, " << whole.n_cells() << " cells, " << w.ranks
            << " ranks of " << threads << " OpenMP thread(s); the flow keys of " << case_path << "\n";
  std::cout.setstate(std::ios::failbit);  // the solvers' own lines
  std::vector<flow::State> r_whole;
  // One process on one thread, and on as many threads as the ranks have in all (OpenMP against MPI).
  Timing serial, threaded;
  const int all_threads = w.ranks * threads;
  if (w.root()) {
    omp_set_num_threads(1);
    serial = measure(whole, nullptr, c, q, repeats, r_whole);
    std::vector<flow::State> unused_r;
    omp_set_num_threads(all_threads);
    threaded = measure(whole, nullptr, c, q, repeats, unused_r);
  }
  quiet_barrier();
  omp_set_num_threads(threads);
  const Placement place(whole);
  const parallel::SubMesh& piece = place.piece();
  std::vector<flow::State> r_piece;
  const Timing distributed = measure(place.mesh(), place.distribution(), c, piece_values(piece, q), repeats, r_piece);
  const std::vector<flow::State> r_gathered = place.on_root(r_piece);
  const double exchange_seconds = place.distribution()->communication_seconds();
  if (w.root()) std::cout.clear();
  // Per rank: owned cells, ghosts, seconds in exchanges and reductions.
  const std::vector<double> mine{double(piece.n_owned), double(piece.n_ghosts()), exchange_seconds};
  const std::vector<double> all = gather_on_root(mine);
  nlohmann::ordered_json out{{"name", "bench"},
                             {"level", level},
                             {"cells", whole.n_cells()},
                             {"ranks", w.ranks},
                             {"threads_per_rank", threads},
                             {"production_case", case_path},
                             {"steady_iterations", iterations}};
  if (!w.root()) return out;
  const Difference diff = relative_difference(r_whole, r_gathered);
  const double relative = diff.norm;
  out["residual_relative_difference"] = relative;  // (2-norm)
  out["residual_largest_relative_difference"] = diff.largest;
  out["residual_matches"] = relative <= 1e-13;
  out["seconds_per_evaluation_1_process_1t"] = serial.evaluation;
  out["seconds_per_evaluation_1_process_threads"] = threaded.evaluation;
  out["seconds_per_evaluation_ranks"] = distributed.evaluation;
  out["speedup_evaluation"] = serial.evaluation / distributed.evaluation;
  out["seconds_per_iteration_1_process_1t"] = serial.iteration;
  out["seconds_per_iteration_1_process_threads"] = threaded.iteration;
  out["seconds_per_iteration_ranks"] = distributed.iteration;
  out["speedup_iteration_threads"] = serial.iteration / threaded.iteration;
  out["speedup_iteration"] = serial.iteration / distributed.iteration;
  out["cm_1_process"] = serial.cm;
  out["cm_ranks"] = distributed.cm;
  nlohmann::ordered_json per_rank = nlohmann::ordered_json::array();
  for (int p = 0; p < w.ranks; ++p) {
    const double* a = &all[size_t(3 * p)];
    per_rank.push_back({{"owned", long(a[0])}, {"ghosts", long(a[1])}, {"exchange_seconds", a[2]}});
    std::printf("  rank %d: %ld owned cells, %ld ghosts (%.1f %%), %.3f s in exchanges and reductions\n", p, long(a[0]),
                long(a[1]), 100.0 * a[1] / a[0], a[2]);
  }
  out["per_rank"] = per_rank;
  std::printf(
      "  residual (%d evaluations): one process, 1 thread %.4f s, %d threads %.4f s (speed-up %.2f); %d ranks "
      "%.4f s (speed-up %.2f); the ranks' residual against the whole mesh's: %.2e relative in the 2-norm (at "
      "most 1e-13: %s), %.2e in the largest component\n",
      repeats, serial.evaluation, all_threads, threaded.evaluation, serial.evaluation / threaded.evaluation, w.ranks,
      distributed.evaluation, serial.evaluation / distributed.evaluation, relative, relative <= 1e-13 ? "yes" : "NO",
      diff.largest);
  std::printf(
      "  steady LU-SGS (%ld second-order iterations), s per iteration: one process, 1 thread %.4f, %d threads "
      "%.4f (speed-up %.2f); %d ranks %.4f (speed-up %.2f); Cm %.10e, %.10e and %.10e\n",
      iterations, serial.iteration, all_threads, threaded.iteration, serial.iteration / threaded.iteration, w.ranks,
      distributed.iteration, serial.iteration / distributed.iteration, serial.cm, threaded.cm, distributed.cm);
  return out;
}

}  // namespace ft::app
