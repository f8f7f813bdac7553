#include "verify_distributed.hpp"

#include <omp.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "distributed_compare.hpp"
#include "parallel/partition.hpp"
#include "placement.hpp"
#include "ranks.hpp"
#include "run/steady.hpp"

namespace ft::app {

namespace {
constexpr double kResidualTolerance = 1e-13, kCmTolerance = 1e-10, kTrimTolerance = 0.005;

// The ranks' residual of q (each piece's, its ghosts exchanged), on rank 0 per cell of the whole mesh.
std::vector<flow::State> ranks_residual(const parallel::SubMesh& piece, const io::Case& c,
                                        const std::vector<flow::State>& q) {
  const std::unique_ptr<parallel::Distribution> d = make_distribution(piece);
  flow::Residual residual(piece.mesh, run::flow_config_from_case(c));
  residual.set_distribution(d.get());
  std::vector<flow::State> qp = piece_values(piece, q), r(qp.size());
  d->exchange(qp);
  residual.evaluate(qp, {}, r);
  return d->gather_owned(r);
}

// f() on rank 0 alone on one thread (the reference), the other ranks waiting without spinning.
template <class F>
CaseSolution on_rank0(const F& f) {
  CaseSolution s;
  if (ranks().root()) {
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    s = f();
    omp_set_num_threads(threads);
  }
  quiet_barrier();
  return s;
}
}  // namespace

nlohmann::ordered_json verify_distributed(const verify::Options& opt) {
  const std::string level = opt.level.empty() ? "coarse" : opt.level;
  nlohmann::ordered_json out{{"name", "distributed"}, {"level", level}, {"ranks", ranks().ranks}};
  out["criterion"] =
      "on N >= 2 ranks against one process: the residual within " + verify::criterion_number(kResidualTolerance) +
      " relative in the 2-norm (pieces without their node ghosts, the negative control, outside), the converged "
      "steady Cm within " +
      verify::criterion_number(kCmTolerance) + ", note case 3's trim within " +
      verify::criterion_number(kTrimTolerance) + " deg (measured: residual, negative control, |dCm|, |dtrim| in deg)";
  if (!ranks().distributed()) {
    out["passed"] = false;
    out["reason"] = "one process: run it on two or more MPI ranks (mpirun -np 2 freetrim verify distributed)";
    std::cout << "distributed: FAILED: " << out["reason"].get<std::string>() << "\n";
    return out;
  }
  // Note case 3's keys on the level's mesh: the free oscillation to trim; the steady solution at
  // 24 deg to machine level (12 orders, or Cm steady to a tenth of the tolerance), limiter live.
  nlohmann::json j = verify::note_case3_json(opt);
  j.merge_patch({{"name", "distributed"}, {"mesh", {{"level", level}}}});
  const io::Case trim_case = io::parse_case(j.dump(), "note case 3 (distributed, " + level + ")");
  nlohmann::json js = j;
  js.merge_patch({{"flow", {{"alpha_deg", 24.0}}},
                  {"dynamics", {{"mode", "fixed"}}},
                  {"steady",
                   {{"residual_orders", 12},
                    {"cm_tolerance", 0.1 * kCmTolerance},
                    {"freeze_limiter_after", 0},
                    {"max_iterations", opt.steps > 0 ? opt.steps : 3000}}}});
  const io::Case steady_case = io::parse_case(js.dump(), "note case 3 at 24 deg (distributed, " + level + ")");
  const mesh::TetMesh whole = shared_mesh(trim_case, "capsule " + level);
  std::cout << "distributed: " << level << " capsule mesh (" << whole.n_cells() << " cells), note case 3's keys, "
            << ranks().ranks << " ranks against one process on one thread\n";

  // 1. The residual, and the negative control.
  const std::vector<flow::State> q = forming_shock_state(whole, trim_case);
  const std::vector<int> part = parallel::partition_cells(whole, ranks().ranks);
  const auto r_ranks = ranks_residual(parallel::extract_sub_mesh(whole, part, ranks().rank), trim_case, q);
  const auto r_short = ranks_residual(parallel::extract_sub_mesh(whole, part, ranks().rank, false), trim_case, q);
  double residual = NAN, control = NAN, largest = NAN;
  if (ranks().root()) {
    flow::Residual serial(whole, run::flow_config_from_case(trim_case));
    std::vector<flow::State> r(q.size());
    serial.evaluate(q, {}, r);
    const Difference d = relative_difference(r, r_ranks);
    residual = d.norm, largest = d.largest, control = relative_difference(r, r_short).norm;
  }
  std::cout << std::setprecision(3) << "  residual: the ranks' against the whole mesh's " << residual
            << " relative in the 2-norm (<= " << kResidualTolerance << "; " << largest
            << " in the largest component); without the node ghosts (negative control) " << control << "\n";

  // 2. The converged steady Cm; 3. the trim.
  const Placement place(whole);
  std::cout.setstate(std::ios::failbit);  // the solvers' own lines
  const CaseSolution steady_one = on_rank0([&] { return solve_case(whole, nullptr, steady_case, false); });
  const CaseSolution steady_ranks = solve_case(place.mesh(), place.distribution(), steady_case, false);
  const CaseSolution trim_one = on_rank0([&] { return solve_case(whole, nullptr, trim_case, true); });
  const CaseSolution trim_ranks = solve_case(place.mesh(), place.distribution(), trim_case, true);
  if (ranks().root()) std::cout.clear();
  const double d_cm = std::abs(steady_ranks.cm - steady_one.cm),
               d_trim = std::abs(trim_ranks.band_mean_deg - trim_one.band_mean_deg);
  std::cout << std::setprecision(12) << "  steady Cm at 24 deg: one process " << steady_one.cm << " ("
            << steady_one.iterations << " iterations, " << steady_one.stopped_by << "), " << ranks().ranks << " ranks "
            << steady_ranks.cm << " (" << steady_ranks.iterations << ", " << steady_ranks.stopped_by
            << "); |difference| " << std::setprecision(3) << d_cm << " (<= " << kCmTolerance << ")\n"
            << std::setprecision(8) << "  trim: one process " << trim_one.band_mean_deg << " deg (" << trim_one.steps
            << " steps, " << trim_one.stopped_by << ", " << std::setprecision(4) << trim_one.seconds << " s), "
            << ranks().ranks << " ranks " << std::setprecision(8) << trim_ranks.band_mean_deg << " deg ("
            << trim_ranks.steps << " steps, " << trim_ranks.stopped_by << ", " << std::setprecision(4)
            << trim_ranks.seconds << " s); |difference| " << std::setprecision(3) << d_trim
            << " deg (<= " << kTrimTolerance << "); speed-up " << trim_one.seconds / trim_ranks.seconds << "\n";
  // (rank 0 holds the comparisons; every rank returns its verdict)
  const bool passed_here = residual <= kResidualTolerance && control > kResidualTolerance && d_cm <= kCmTolerance &&
                           d_trim <= kTrimTolerance && trim_one.stopped_by == "criterion" &&
                           trim_ranks.stopped_by == "criterion";
  const bool passed = !any_rank(ranks().root() && !passed_here);
  out["cells"] = whole.n_cells();
  out["residual_difference"] = residual;  // (2-norm)
  out["residual_largest_difference"] = largest;
  out["residual_difference_without_node_ghosts"] = control;
  out["steady"] = {{"cm_one_process", steady_one.cm},
                   {"cm_ranks", steady_ranks.cm},
                   {"cm_difference", d_cm},
                   {"iterations", {steady_one.iterations, steady_ranks.iterations}},
                   {"stopped_by", {steady_one.stopped_by, steady_ranks.stopped_by}},
                   {"seconds", {steady_one.seconds, steady_ranks.seconds}}};
  out["trim"] = {{"alpha_one_process_deg", trim_one.band_mean_deg},
                 {"alpha_ranks_deg", trim_ranks.band_mean_deg},
                 {"difference_deg", d_trim},
                 {"steps", {trim_one.steps, trim_ranks.steps}},
                 {"stopped_by", {trim_one.stopped_by, trim_ranks.stopped_by}},
                 {"seconds", {trim_one.seconds, trim_ranks.seconds}},
                 {"speedup", trim_one.seconds / trim_ranks.seconds}};
  out["measured"] = {residual, control, d_cm, d_trim};
  out["passed"] = passed;
  std::cout << "  " << (passed ? "PASSED" : "FAILED") << "\n";
  return out;
}

}  // namespace ft::app
