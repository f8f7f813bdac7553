#pragma once
// Pitch dynamics of the note: I_z d(omega)/dt = M_aero + T_z, T_z = -c omega, d(theta)/dt = omega,
// nondimensional with rho_inf, D and U_ref (capsule.md): M_aero = Cm q_inf S D with
// q_inf = |V_inf|^2 / 2 in those units (|V_inf| = 1 or M). Explicit runs advance the state by
// the same four Runge-Kutta stages as the flow (the coupled step: stage k uses the moment of
// stage k-1, pitch_stage); dual-time runs by pitch_step.
//
// Trim criterion (eq. 13): over the last `window` steps, |(Cm^n - Cm^(n-window)) /
// (t^n - t^(n-window))| <= rate_tol and |Cm^n| <= cm_tol.
#include <cmath>
#include <deque>
#include <utility>
#include <vector>

namespace ft::dynamics {

struct PitchState {
  double theta = 0, omega = 0;  // pitch angle [rad] (alpha = alpha_0 + theta) and rate
};

struct PitchParameters {
  double inertia, damping, dynamic_pressure, area, length;
  double moment(double cm) const { return cm * dynamic_pressure * area * length; }
};

// One stage: from the step's start state s0, stage fraction c of dt, with the moment coefficient
// cm and rate omega of the previous stage.
inline PitchState pitch_stage(const PitchState& s0, double c, double dt, double cm, double omega_prev,
                              const PitchParameters& p) {
  const double domega = (p.moment(cm) - p.damping * omega_prev) / p.inertia;
  return {s0.theta + c * dt * omega_prev, s0.omega + c * dt * domega};
}

// Dual time stepping: one step of dt from s, where the mesh must move before the flow of level
// n+1 is known. The moment is extrapolated from the flow's levels n and n-1 (Adams-Bashforth 2:
// cm, cm_prev), the damping and the angle are trapezoidal; second order in dt.
inline PitchState pitch_step(const PitchState& s, double dt, double cm, double cm_prev, const PitchParameters& p) {
  const double moment = p.moment(1.5 * cm - 0.5 * cm_prev);
  const double omega =
      (s.omega * (p.inertia - 0.5 * dt * p.damping) + dt * moment) / (p.inertia + 0.5 * dt * p.damping);
  return {s.theta + 0.5 * dt * (s.omega + omega), omega};
}

class TrimCriterion {
 public:
  TrimCriterion(int window, double rate_tol, double cm_tol) : window_(window), rate_tol_(rate_tol), cm_tol_(cm_tol) {}
  // Adds (t, Cm) of a step; true when eq. 13 holds.
  bool add(double t, double cm) {
    history_.emplace_back(t, cm);
    if (int(history_.size()) > window_ + 1) history_.pop_front();
    if (int(history_.size()) <= window_) {
      rate_ = NAN;
      return false;
    }
    const auto& [t0, cm0] = history_.front();
    rate_ = (cm - cm0) / (t - t0);
    return std::abs(rate_) <= rate_tol_ && std::abs(cm) <= cm_tol_;
  }
  double rate() const { return rate_; }  // the windowed dCm/dt (NaN until the window is full)
  // The samples in the window (a checkpoint's), and back.
  void samples(std::vector<double>& t, std::vector<double>& cm) const {
    t.clear(), cm.clear();
    for (const auto& [ti, ci] : history_) t.push_back(ti), cm.push_back(ci);
  }
  void restore(const std::vector<double>& t, const std::vector<double>& cm, double rate) {
    history_.clear();
    for (size_t i = 0; i < t.size(); ++i) history_.emplace_back(t[i], cm[i]);
    rate_ = rate;
  }

 private:
  int window_;
  double rate_tol_, cm_tol_, rate_ = NAN;
  std::deque<std::pair<double, double>> history_;
};

}  // namespace ft::dynamics
