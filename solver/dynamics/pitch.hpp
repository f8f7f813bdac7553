#pragma once
// Pitch dynamics of the note: I_z d(omega)/dt = M_aero + T_z, T_z = -c omega, d(theta)/dt = omega,
// nondimensional with rho_inf, D and U_ref (capsule.md): M_aero = Cm q_inf S D with
// q_inf = |V_inf|^2 / 2 in those units (|V_inf| = 1 or M). Explicit runs advance the state by
// the same four Runge-Kutta stages as the flow (the coupled step: stage k uses the moment of
// stage k-1, pitch_stage); dual-time runs by pitch_step.
//
// Trim criterion (eq. 13): over the last `window` steps, |(Cm^n - Cm^(n-window)) /
// (t^n - t^(n-window))| <= rate_tol and |Cm^n| <= cm_tol; or the settling band below.
#include <algorithm>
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

// The settling band (dynamics.trim_criterion "band", not the note's): over the last band_time
// time units (at least one pitch period) alpha stays within band_deg; the trim angle is then
// the time mean of alpha over that window (trapezoidal rule), not the angle of one step. Eq. 13
// alone can hold mid-swing wherever Cm passes zero near one of its own extrema.
struct TrimSettings {
  bool band = false;  // false: eq. 13
  int window = 500;
  double rate_tol = 0.01, cm_tol = 1e-4;
  double band_time = 10, band_deg = 0.2;
};

class TrimCriterion {
 public:
  explicit TrimCriterion(const TrimSettings& s) : s_(s) {}
  // Adds (t, Cm, alpha) of a step; true when the criterion holds.
  bool add(double t, double cm, double alpha_deg) {
    history_.emplace_back(t, cm);
    if (int(history_.size()) > s_.window + 1) history_.pop_front();
    band_.emplace_back(t, alpha_deg);
    while (band_.size() > 2 && t - band_[1].first >= s_.band_time) band_.pop_front();
    update_band();
    bool eq13 = false;
    if (int(history_.size()) <= s_.window) {
      rate_ = NAN;
    } else {
      const auto& [t0, cm0] = history_.front();
      rate_ = (cm - cm0) / (t - t0);
      eq13 = std::abs(rate_) <= s_.rate_tol && std::abs(cm) <= s_.cm_tol;
    }
    return s_.band ? (band_full_ && band_width_ <= s_.band_deg) : eq13;
  }
  double rate() const { return rate_; }  // the windowed dCm/dt (NaN until the window is full)
  // Over the last band_time (NaN until that much time has passed): max - min and mean of alpha.
  double band_width_deg() const { return band_full_ ? band_width_ : NAN; }
  double band_mean_deg() const { return band_full_ ? band_mean_ : NAN; }
  // The samples in the windows (a checkpoint's), and back.
  void samples(std::vector<double>& t, std::vector<double>& cm, std::vector<double>& band_t,
               std::vector<double>& band_alpha) const {
    t.clear(), cm.clear(), band_t.clear(), band_alpha.clear();
    for (const auto& [ti, ci] : history_) t.push_back(ti), cm.push_back(ci);
    for (const auto& [ti, ai] : band_) band_t.push_back(ti), band_alpha.push_back(ai);
  }
  void restore(const std::vector<double>& t, const std::vector<double>& cm, double rate,
               const std::vector<double>& band_t, const std::vector<double>& band_alpha) {
    history_.clear(), band_.clear();
    for (size_t i = 0; i < t.size(); ++i) history_.emplace_back(t[i], cm[i]);
    for (size_t i = 0; i < band_t.size() && i < band_alpha.size(); ++i) band_.emplace_back(band_t[i], band_alpha[i]);
    rate_ = rate;
    update_band();
  }

 private:
  void update_band() {
    band_full_ = band_.size() >= 2 && band_.back().first - band_.front().first >= s_.band_time;
    if (band_.size() < 2) return;
    double lo = band_.front().second, hi = lo, integral = 0;
    for (size_t i = 1; i < band_.size(); ++i) {
      lo = std::min(lo, band_[i].second), hi = std::max(hi, band_[i].second);
      integral += 0.5 * (band_[i].second + band_[i - 1].second) * (band_[i].first - band_[i - 1].first);
    }
    band_width_ = hi - lo;
    band_mean_ = integral / (band_.back().first - band_.front().first);
  }
  TrimSettings s_;
  double rate_ = NAN, band_width_ = NAN, band_mean_ = NAN;
  bool band_full_ = false;
  std::deque<std::pair<double, double>> history_;  // (t, Cm) of the last window + 1 steps
  std::deque<std::pair<double, double>> band_;     // (t, alpha) spanning at least band_time
};

}  // namespace ft::dynamics
