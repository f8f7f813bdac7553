#include "step_schemes.hpp"

#include <chrono>
#include <cmath>

#include "base/seconds_since.hpp"

namespace ft::run {

using base::seconds_since;

DualTimeSteps::DualTimeSteps(UnsteadyRun& run)
    : run_(run),
      dual_(run.residual, run.ale, dual_time_options(run.c)),
      cm_prev_(run.l.cm) {}

StepSolve DualTimeSteps::step(long n) {
  UnsteadyRun& r = run_;
  const double dt = r.c.dynamics.time_step;
  const auto t0 = std::chrono::steady_clock::now();
  const dynamics::PitchState next =
      r.free ? dynamics::pitch_step(r.s, dt, r.l.cm, cm_prev_, r.pitch) : r.prescribed(r.t + dt);
  r.place(next.theta, x_next_);
  r.motion_seconds += seconds_since(t0);
  const double geometry_before = dual_.geometry_seconds();
  const int it = dual_.step(r.q, x_next_, n);
  r.motion_seconds += dual_.geometry_seconds() - geometry_before;
  r.out.inner_iterations += it;
  r.out.inner_max = std::max(r.out.inner_max, it);
  if (!dual_.converged()) ++r.out.inner_not_converged;
  cm_prev_ = r.l.cm;
  r.s = next;
  r.t += dt;
  return {it, std::log10(dual_.first_residual() / dual_.last_residual())};
}

void DualTimeSteps::save(base::ArchiveWriter& w) const {
  w.put("dual.cm_prev", cm_prev_);
  dual_.save(w);
}

void DualTimeSteps::load(base::ArchiveReader& r) {
  r.get("dual.cm_prev", cm_prev_);
  dual_.load(r);
}

ExplicitSteps::ExplicitSteps(UnsteadyRun& run)
    : run_(run),
      rk_(run.residual),
      stage_(run.s),
      lambda_(run.q.size()),
      dt_(run.q.size()) {
  rk_.set_moving_mesh(
      &run.ale, [this](int k, double ck, const std::vector<flow::State>& q_in, std::vector<mesh::Vec3>& x) {
        UnsteadyRun& r = run_;
        if (k == 0) {
          s0_ = r.s;
          omega_prev_ = r.s.omega;
          cm_prev_ = r.l.cm;
        } else if (r.free) {
          const auto t_loads = std::chrono::steady_clock::now();
          cm_prev_ = r.loads(q_in, stage_.theta).cm;  // the moment of stage k-1
          r.out.dynamics_seconds += seconds_since(t_loads);
          omega_prev_ = stage_.omega;
        }
        stage_ = r.free ? dynamics::pitch_stage(s0_, ck, dt_[0], cm_prev_, omega_prev_, r.pitch)
                        : r.prescribed(r.t + ck * dt_[0]);
        const auto t0 = std::chrono::steady_clock::now();  // (the stage's ALE geometry, in RungeKutta4, counts as flow)
        r.place(stage_.theta, x);
        r.motion_seconds += seconds_since(t0);
      });
}

StepSolve ExplicitSteps::step(long n) {
  UnsteadyRun& r = run_;
  timestep::time_steps(r.residual, r.q, r.c.flow.cfl, false, lambda_, dt_, &r.ale.face_speed());
  rk_.step(r.q, dt_, n + 1);  // (numbered from 1, as the history is)
  r.s = stage_;               // the last stage (c = 1) is the new level
  r.t += dt_[0];
  return {1, 0.0};
}

}  // namespace ft::run
