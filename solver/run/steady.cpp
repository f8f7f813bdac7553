#include "steady.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <array>
#include <deque>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "base/seconds_since.hpp"
#include "newton_krylov.hpp"
#include "time/lu_sgs.hpp"
#include "time/runge_kutta.hpp"

namespace ft::run {

flow::FlowConfig flow_config_from_case(const CaseOptions& c) {
  flow::FlowConfig cfg;
  cfg.gas = flow::Gas{c.flow.gamma};
  cfg.scheme = c.flow.flux == Flux::VanLeer         ? flow::FluxScheme::VanLeer
               : c.flow.flux == Flux::VanLeerHaenel ? flow::FluxScheme::VanLeerHaenel
                                                    : flow::FluxScheme::StegerWarming;
  cfg.free_stream = {c.flow.mach, c.flow.alpha_deg, c.flow.reference_velocity, cfg.gas};
  cfg.order = c.flow.order;
  cfg.limiter = c.flow.limiter == LimiterKind::Minmod            ? flow::Limiter::Minmod
                : c.flow.limiter == LimiterKind::Venkatakrishnan ? flow::Limiter::Venkatakrishnan
                                                                 : flow::Limiter::None;
  cfg.limiter_k = c.flow.limiter_k;
  cfg.local_limiter_epsilon = c.flow.limiter_epsilon == LimiterEpsilon::Local;
  cfg.smooth_limiter = c.flow.limiter_switches == LimiterSwitches::Smooth;
  cfg.density_fade = c.flow.density_fade;
  cfg.energy_fade = c.flow.energy_fade;
  cfg.face_fallback = c.flow.face_fallback;
  cfg.positivity_fallback = c.flow.positivity_fallback;
  cfg.hold_first_order = c.flow.hold_first_order;
  cfg.vacuum_fix = c.flow.vacuum_fix;
  cfg.wall_velocity_projection = c.flow.wall_velocity_projection;
  cfg.nodal_weights = c.flow.nodal_weights == NodalWeights::InverseDistance
                          ? flow::NodalAverage::Weights::InverseDistance
                          : flow::NodalAverage::Weights::PseudoLaplacian;
  cfg.nodal_weight_clipping = c.flow.nodal_weight_clipping;
  cfg.conserved_reconstruction = c.flow.reconstructed_variables == ReconstructedVariables::Conserved;
  cfg.cell_limiter = c.flow.limiter_scope == LimiterScope::Cell;
  cfg.vector_limiter = c.flow.velocity_limiting == VelocityLimiting::Vector;
  cfg.body_axes_limiter = c.flow.velocity_limiting == VelocityLimiting::BodyAxes;
  return cfg;
}

namespace {
// Over the owned cells of every rank in a distributed run (d).
double rms_density_residual(const mesh::TetMesh& m, const std::vector<flow::State>& r,
                            const parallel::Distribution* d) {
  double s = 0;
#pragma omp parallel for reduction(+ : s) schedule(static)
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const double v = d && !d->owned(c) ? 0.0 : r[c][0] / m.volume[c];
    s += v * v;
  }
  return d ? std::sqrt(d->sum(s) / double(d->global_cells())) : std::sqrt(s / m.n_cells());
}
}  // namespace

SteadyResult solve_steady(flow::Residual& residual, std::vector<flow::State>& q, const CaseOptions& c,
                          const std::function<void(const HistoryRow&)>& progress, TrimDriver* trim) {
  const auto t0 = std::chrono::steady_clock::now();
  const mesh::TetMesh& m = residual.mesh();
  const auto& fs = residual.config().free_stream;
  parallel::Distribution* dist = residual.distribution();
  if (dist && c.steady.solver == SteadySolver::Newton)
    throw std::invalid_argument(
        "steady.solver 'newton' runs in one process; a distributed run takes 'lu_sgs' or 'rk4'");
  timestep::RungeKutta4 rk(residual);
  std::vector<double> lambda(q.size()), dt(q.size()), p_wall;
  // LU-SGS (time/lu_sgs.hpp) with no physical term: R* = R, the diagonal V / dtau + 1/2 sum lambda.
  const bool newton_solver = c.steady.solver == SteadySolver::Newton;
  const bool lu_sgs = c.steady.solver == SteadySolver::LuSgs || newton_solver;
  std::optional<NewtonKrylov> newton;
  bool newton_on = false;
  double r_newton_start = 0, r_before = 0;
  long newton_steps = 0;
  long last_held_it = -1;           // the last iteration that held a cell at first order
  constexpr int kMostReleases = 3;  // steady.release_held_after's releases
  std::vector<flow::State> q_before;
  std::optional<timestep::LuSgs> lu;
  std::vector<flow::State> r_lu, dq;
  std::vector<int32_t> lu_fallback_steps;
  std::vector<mesh::Index> troubled;  // the cells an LU-SGS update cut back (a distributed run's: owned ones)
  const timestep::LuSgs::VacuumFix vacuum_fix = [&rk](const flow::State& before, flow::State& after) {
    return rk.fix_if_vacuum(before, after);
  };
  if (lu_sgs) {
    lu.emplace(residual, c.steady.lu_sgs_blocks);
    if (newton_solver) newton.emplace(residual, *lu);
    r_lu.resize(q.size());
    dq.resize(q.size());
    lu_fallback_steps.assign(q.size(), 0);
  }
  const double cfl = c.steady.cfl > 0 ? c.steady.cfl : (lu_sgs ? 10.0 : c.flow.cfl);
  std::deque<double> cm_window;
  SteadyResult out;
  double r_first = 0;
  const int order = residual.config().order;
  if (order == 2 && c.steady.first_order_iterations > 0) residual.set_order(1);
  for (long it = 0; it < c.steady.max_iterations; ++it) {
    if (it == c.steady.first_order_iterations) residual.set_order(order);
    if (order == 2 && c.steady.freeze_limiter_after > 0 && it == c.steady.freeze_limiter_after)
      residual.freeze_limiter();
    long fallback_cells = 0, vacuum_cells = 0;
    int linear_iterations = 0;
    double r = 0, step_cfl = cfl;
    if (lu_sgs) {
      residual.evaluate(q, {}, r_lu);
      r = rms_density_residual(m, r_lu, dist);
      // A Newton step that raised the residual tenfold (or to NaN), or twenty that did not lower it
      // an order: back to LU-SGS (from the state before the step).
      const bool diverged = newton_on && !(r <= 10.0 * r_before);
      const bool stalled = newton_on && newton_steps >= 20 && !(r <= 0.1 * r_newton_start);
      if (diverged || stalled) {
        std::cout << "  Newton-Krylov at alpha " << c.flow.alpha_deg << " deg: "
                  << (diverged ? "the residual rose from " + std::to_string(r_before) + " to " + std::to_string(r)
                               : "the residual is " + std::to_string(r) + " after " + std::to_string(newton_steps) +
                                     " steps from " + std::to_string(r_newton_start))
                  << " (iteration " << it << "); back to LU-SGS" << (diverged ? " from the state before" : "") << "\n";
        if (diverged) q = q_before;
        newton_on = false;
        newton.reset();
        residual.evaluate(q, {}, r_lu);
        r = rms_density_residual(m, r_lu, dist);
      }
      const bool second_order = residual.config().order == order && !residual.limiter_recording();
      // Newton's steps need an operator that stays put: where the limiter is to be frozen, they
      // wait for the freeze (a limiter switching under the steps stalls them).
      const bool freeze_waited = order == 1 || c.steady.freeze_limiter_after <= 0 || residual.limiter_frozen();
      if (newton && !newton_on && second_order && freeze_waited && it > 0 &&
          std::log10(r_first / r) >= c.steady.newton_after_orders)
        newton_on = true, r_newton_start = r;
      if (newton_on) {
        // Switched evolution relaxation: the CFL number grows as the residual falls.
        step_cfl = std::min(1e12, cfl * r_newton_start / r);
        const NewtonStep s = newton->step(q, r_lu, step_cfl, c.steady.linear_tolerance, c.steady.linear_iterations, dq);
        linear_iterations = s.linear_iterations;
        q_before = q, r_before = r;
        ++newton_steps;
        // LU-SGS's per-cell relaxation and admissibility, but no cell held at first order: a
        // held cell changes the operator that the Newton steps solve.
        lu->apply(q, dq, it, vacuum_fix);
      } else {
        // Distributed: LU-SGS sweeps each rank's owned cells (a block-Jacobi coupling between
        // the pieces that changes the path, not the fixed point); the ghosts then take their
        // owners' new states.
        lu->solve(q, r_lu, {}, m.volume, 0.0, cfl, dq);
        lu->apply(q, dq, it, vacuum_fix);
        if (dist) dist->exchange(q);
      }
      // Cells the update had to cut back are held at first order from now on, as in a dual-time
      // step, but not for the first-order start's transient, which is first order anyway.
      troubled.assign(lu->troubled_cells().begin(), lu->troubled_cells().end());  // (its capacity kept)
      // (in a distributed run the owned ones, counted over the ranks: every rank holds and
      // releases at the same iterations)
      const long troubled_count = dist ? dist->keep_owned(troubled) : long(troubled.size());
      if (!newton_on && troubled_count > 0 && residual.config().order == order) {
        residual.set_fallback_cells(troubled, q);
        residual.end_fallback_step();
        for (mesh::Index k : troubled) ++lu_fallback_steps[size_t(k)];
        last_held_it = it;
      }
      fallback_cells = newton_on ? 0 : troubled_count;
    } else {
      timestep::time_steps(residual, q, cfl, true, lambda, dt);
      rk.step(q, dt, it + 1, /*local_steps=*/true);  // (numbered from 1, as the history is)
      r = rms_density_residual(m, rk.first_stage_residual(), dist);
      fallback_cells = dist ? long(dist->sum(double(rk.fallback_cells()))) : rk.fallback_cells();
      if (fallback_cells > 0 && residual.config().order == order) last_held_it = it;
      vacuum_cells = dist ? long(dist->sum(double(rk.vacuum_cells()))) : rk.vacuum_cells();
    }
    if (it == 0) r_first = r;
    // Once no cell has been troubled for a while, the held ones go back to second order: the
    // answer's operator is then the scheme's on every cell, whatever the path troubled. A cell
    // that troubles again is held again; after three releases it stays held (and is reported).
    if (c.steady.release_held_after > 0 && out.held_releases < kMostReleases && residual.first_order_cells() > 0 &&
        it - last_held_it >= c.steady.release_held_after) {
      const long released = residual.release_held_cells();
      ++out.held_releases;
      std::cout << "  iteration " << it + 1 << ": " << released << " cells held at first order back to second order ("
                << c.steady.release_held_after << " iterations without a new one)\n";
    }
    residual.boundary_pressure(q, p_wall);
    out.loads = flow::body_loads(m, p_wall, fs, c.geometry.center_of_gravity, dist);
    out.iterations = it + 1;
    out.residual_drop_orders = r > 0 ? std::log10(r_first / r) : (r == 0 ? 16.0 : 0.0);  // NaN: none
    cm_window.push_back(out.loads.cm);
    if (long(cm_window.size()) > c.steady.cm_window) cm_window.pop_front();
    const auto [lo, hi] = std::minmax_element(cm_window.begin(), cm_window.end());
    const bool in_band = long(cm_window.size()) == c.steady.cm_window && *hi - *lo <= c.steady.cm_tolerance;
    const double seconds = base::seconds_since(t0);
    const HistoryRow row{it + 1,
                         r,
                         out.loads.ca,
                         out.loads.cn,
                         out.loads.cm,
                         residual.first_order_cells(),
                         fallback_cells,
                         vacuum_cells,
                         linear_iterations,
                         step_cfl,
                         seconds,
                         fs.alpha_deg};
    out.total_fallback_cells += fallback_cells;
    out.total_vacuum_cells += vacuum_cells;
    if (fallback_cells + vacuum_cells > 0) out.last_fallback_iteration = it + 1;
    const bool second_order_now = residual.config().order == order;
    const bool target_met = second_order_now && out.residual_drop_orders >= c.steady.residual_orders;
    bool trim_update = false;
    if (trim && second_order_now) {
      if (const auto next = trim->after_iteration(it + 1, fs.alpha_deg, out.loads.cm, r, target_met)) {
        residual.set_free_stream_alpha(*next);
        trim_update = true;
      }
    }
    const bool last_by_residual = target_met && (!trim || trim->converged());
    const bool last_by_cm = second_order_now && in_band && !trim;
    if (it % c.steady.history_every == 0 || last_by_residual || last_by_cm || linear_iterations > 0 || trim_update) {
      out.history.push_back(row);
      if (progress) progress(row);
    }
    if (last_by_residual) {
      out.stopped_by = "residual";
      break;
    }
    if (last_by_cm) {
      out.stopped_by = "cm_band";
      break;
    }
  }
  if (out.stopped_by.empty()) out.stopped_by = "max_iterations";
  residual.set_order(order);  // a run that ended in its first-order start leaves the case's order
  out.fallback_steps = lu_sgs ? lu_fallback_steps : rk.fallback_steps();
  out.seconds = base::seconds_since(t0);
  return out;
}

}  // namespace ft::run
