#include "dual_time.hpp"

#include <chrono>
#include <cmath>

#include "base/seconds_since.hpp"

namespace ft::timestep {

DualTime::DualTime(flow::Residual& residual, motion::AleGeometry& ale, DualTimeOptions options)
    : residual_(residual),
      ale_(ale),
      options_(options),
      rk_(residual),
      lambda_(size_t(residual.mesh().n_cells())),
      dtau_(size_t(residual.mesh().n_cells())),
      lu_sgs_(residual, options.lu_sgs_blocks) {
  vacuum_fix_ = [this](const flow::State& before, flow::State& after) { return rk_.fix_if_vacuum(before, after); };
  if (options_.solver == InnerSolver::LuSgs) {
    r_.resize(size_t(residual.mesh().n_cells()));
    dq_.resize(size_t(residual.mesh().n_cells()));
  }
  term_.dt = options_.dt;
  term_.volume = &ale_.volume_stage();
  term_.face_speed = &ale_.face_speed();
  term_.rest.resize(size_t(residual.mesh().n_cells()));
  rk_.set_physical_time(&term_);
}

int DualTime::step(std::vector<flow::State>& q, const std::vector<mesh::Vec3>& x_next, long step_index) {
  const auto t0 = std::chrono::steady_clock::now();
  ale_.begin_step();
  ale_.to_level(x_next, options_.dt, true);
  residual_.set_wall_motion(&ale_.node_velocity());
  geometry_seconds_ += base::seconds_since(t0);
  const bool bdf2 = ale_.bdf2_step();
  term_.a0 = bdf2 ? 1.5 : 1.0;
  const auto& vn = ale_.volume_start();
  const auto& vp = ale_.volume_previous();
  if (q_prev_.size() != q.size()) q_prev_ = q;
  const mesh::Index nc = residual_.mesh().n_cells();
#pragma omp parallel for schedule(static)
  for (mesh::Index k = 0; k < nc; ++k)
    for (int v = 0; v < 5; ++v)
      term_.rest[k][v] = bdf2 ? -2.0 * vn[k] * q[k][v] + 0.5 * vp[k] * q_prev_[k][v] : -vn[k] * q[k][v];
  q_prev_ = q;
  if (options_.freeze_limiter && residual_.config().order == 2 && residual_.config().limiter != flow::Limiter::None) {
    residual_.unfreeze_limiter();
    residual_.freeze_limiter();  // records at the first residual of the step, then frozen
  }
  const double drop = std::pow(10.0, -options_.inner_orders);
  int it = 0;
  converged_ = false;
  while (it < options_.inner_max) {
    if (options_.solver == InnerSolver::LuSgs) {
      last_ = unsteady_residual(q);
    } else {
      time_steps(residual_, q, options_.cfl, true, lambda_, dtau_, &ale_.face_speed());
      rk_.step(q, dtau_, step_index, true);
      last_ = rk_.unsteady_residual();  // at the iteration's start
    }
    if (it++ == 0)
      first_ = last_;
    else if ((converged_ = last_ <= drop * first_))
      break;
    if (options_.solver == InnerSolver::LuSgs) {
      lu_sgs_.solve(q, r_, ale_.face_speed(), *term_.volume, term_.a0 / term_.dt, options_.cfl, dq_);
      lu_sgs_.apply(q, dq_, step_index, vacuum_fix_);
      // Cells held at first order from now on, as RungeKutta4's fallback does (in a distributed
      // run after the ghosts took their owners' new states, and by the count over the ranks).
      parallel::Distribution* d = residual_.distribution();
      if (d) d->exchange(q);
      troubled_.assign(lu_sgs_.troubled_cells().begin(), lu_sgs_.troubled_cells().end());
      if ((d ? d->keep_owned(troubled_) : long(troubled_.size())) > 0) {
        residual_.set_fallback_cells(troubled_, q);
        residual_.end_fallback_step();
      }
    }
  }
  return it;
}

double DualTime::unsteady_residual(const std::vector<flow::State>& q) {
  residual_.evaluate(q, ale_.face_speed(), r_);
  const mesh::Index nc = residual_.mesh().n_cells();
  const std::vector<double>& v = *term_.volume;
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < nc; ++c)
    for (int k = 0; k < 5; ++k) r_[c][k] += (term_.a0 * v[c] * q[c][k] + term_.rest[c][k]) / term_.dt;
  const parallel::Distribution* d = residual_.distribution();
  const mesh::Index owned = d ? d->owned_cells() : nc;  // (a piece numbers its owned cells first)
  double sum = 0;  // serial: the same sum whatever the threads (it decides when iterations stop)
  for (mesh::Index c = 0; c < owned; ++c) sum += (r_[c][0] / v[c]) * (r_[c][0] / v[c]);
  return d ? std::sqrt(d->sum(sum) / double(d->global_cells())) : std::sqrt(sum / double(nc));
}

void DualTime::save(base::ArchiveWriter& w) const {
  w.put("dual.q_prev", q_prev_);
  rk_.save(w);
}

void DualTime::load(base::ArchiveReader& r) {
  r.get_empty_or("dual.q_prev", q_prev_, residual_.mesh().n_cells());
  rk_.load(r);
}

}  // namespace ft::timestep
