#pragma once
// A stationary limit cycle of the free oscillation: the body swings with a constant amplitude
// about a constant mean, so neither eq. 13 nor the settling band can ever hold. A capsule whose
// aerodynamic pitch damping is destabilising near trim does this once the artificial damping
// T_z = -c omega is too weak to outweigh it: blunt entry bodies have nonlinear, self-limiting
// pitch oscillations (Schoenenberger & Queen, "Limit cycle analysis applied to the oscillations
// of decelerating blunt-body entry vehicles", RTO-MP-AVT-152, 2008; Kazemba, Braun, Schoenenberger
// & Clark, "Dynamic stability analysis of blunt body entry vehicles using time-lagged aftbody
// pitching moments", AIAA). Its centre, the time mean of alpha over whole periods, is the trim angle
// in the sense of ballistic-range analysis, with the cycle's amplitude beside it.
//
// The detector: the turning points of alpha are where omega changes sign (t, alpha and the time
// integral of alpha there by linear interpolation in omega). Over the last `periods` full periods
// (2 periods + 1 turning points) the cycle is stationary when
//   - the half swings |alpha_{i+1} - alpha_i| spread by at most amplitude_tol of their mean, and
//   - the means of alpha over each of those periods spread by at most mean_tol_deg.
// A decaying oscillation fails the first test (its swings shrink), an irregular one either.
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <vector>

namespace ft::dynamics {

struct LimitCycleSettings {
  int periods = 4;             // 0: off
  double amplitude_tol = 0.1;  // relative spread of the half swings
  double mean_tol_deg = 0.02;  // spread of the period means [deg]
};

class LimitCycle {
 public:
  explicit LimitCycle(const LimitCycleSettings& s) : s_(s) {}

  // Adds a step's (t, alpha [deg], omega); true when the cycle is stationary.
  bool add(double t, double alpha_deg, double omega) {
    if (s_.periods <= 0) return false;
    if (has_prev_) {
      integral_ += 0.5 * (alpha_deg + prev_[1]) * (t - prev_[0]);
      const double w0 = prev_[2];
      if ((w0 > 0 && omega <= 0) || (w0 < 0 && omega >= 0)) {
        const double f = w0 / (w0 - omega);  // omega = 0 at this fraction of the step
        const double tt = prev_[0] + f * (t - prev_[0]), at = prev_[1] + f * (alpha_deg - prev_[1]);
        turning_.push_back({tt, at, prev_[3] + 0.5 * (prev_[1] + at) * (tt - prev_[0])});
        while (int(turning_.size()) > 2 * s_.periods + 1) turning_.pop_front();
        evaluate();
      }
    }
    prev_ = {t, alpha_deg, omega, integral_};
    has_prev_ = true;
    return stationary_;
  }
  bool stationary() const { return stationary_; }
  // Over the last `periods` periods (NaN until there are that many): the time mean of alpha, the
  // mean half swing (the amplitude), the mean period.
  double mean_deg() const { return mean_; }
  double amplitude_deg() const { return amplitude_; }
  double period() const { return period_; }

  // The state (a checkpoint's), and back: the previous sample, then the turning points.
  std::vector<double> samples() const {
    std::vector<double> v{double(has_prev_), prev_[0], prev_[1], prev_[2], prev_[3], integral_};
    for (const auto& p : turning_) v.insert(v.end(), p.begin(), p.end());
    return v;
  }
  void restore(const std::vector<double>& v) {
    turning_.clear();
    if (v.size() < 6) return;
    has_prev_ = v[0] != 0, prev_ = {v[1], v[2], v[3], v[4]}, integral_ = v[5];
    for (size_t i = 6; i + 2 < v.size(); i += 3) turning_.push_back({v[i], v[i + 1], v[i + 2]});
    evaluate();
  }

 private:
  void evaluate() {
    stationary_ = false;
    mean_ = amplitude_ = period_ = NAN;
    const int n = s_.periods;
    if (int(turning_.size()) < 2 * n + 1) return;
    double lo = INFINITY, hi = -INFINITY, sum = 0;
    for (int i = 0; i < 2 * n; ++i) {
      const double h = std::abs(turning_[i + 1][1] - turning_[i][1]);
      lo = std::min(lo, h), hi = std::max(hi, h), sum += h;
    }
    const double h_mean = sum / (2 * n);
    double m_lo = INFINITY, m_hi = -INFINITY;
    for (int i = 0; i < 2 * n; i += 2) {
      const double m = (turning_[i + 2][2] - turning_[i][2]) / (turning_[i + 2][0] - turning_[i][0]);
      m_lo = std::min(m_lo, m), m_hi = std::max(m_hi, m);
    }
    const auto& first = turning_.front();
    const auto& last = turning_.back();
    mean_ = (last[2] - first[2]) / (last[0] - first[0]);
    amplitude_ = 0.5 * h_mean;
    period_ = (last[0] - first[0]) / n;
    stationary_ = h_mean > 0 && hi - lo <= s_.amplitude_tol * h_mean && m_hi - m_lo <= s_.mean_tol_deg;
  }

  LimitCycleSettings s_;
  bool has_prev_ = false, stationary_ = false;
  std::array<double, 4> prev_{};  // t, alpha, omega, integral of alpha up to t
  double integral_ = 0;
  double mean_ = NAN, amplitude_ = NAN, period_ = NAN;
  std::deque<std::array<double, 3>> turning_;  // (t, alpha, integral of alpha) at omega = 0
};

}  // namespace ft::dynamics
