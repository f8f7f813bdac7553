#pragma once
// The trim solver's angle update (dynamics.mode "trim"): the flow is iterated in pseudo time as
// a steady problem while the free stream's angle is driven to Cm = 0 by Newton steps on the
// current Cm, alpha <- alpha - r Cm / (dCm/dalpha), in the manner of the fixed-lift modes of
// aerodynamic codes (an angle of attack updated every so many iterations of the flow).
//
// An update waits until the flow has answered the previous one: until the density residual has
// fallen trim.orders_per_update orders below the largest value it took since that update (the
// jump a new far-field state gives), or the whole run's target is met; a Cm read earlier is
// still the previous angle's and a Newton step on it overshoots. Cm can converge more slowly
// than the residual (on the capsule it swings about its limit and drifts for hundreds of
// iterations after a large update), so a reading still lacks part of the update's effect: small
// for the Newton step, whose error shrinks with the step, but large for a secant over a small
// step. The slope starts from the modified-Newtonian estimate (or the case's value) and becomes
// the secant of the last two updates' (alpha, Cm) only where their angles are at least
// trim.secant_min_deg apart; a secant of the wrong sign, or more than three times off the
// start's, is not taken (docs/findings/2026-12-22-trim-solver.md).
//
// The trim has converged when an update would move the angle by no more than trim.alpha_tol_deg;
// the run then goes on to the steady residual target at that angle, and its answer is that angle
// corrected by the last Cm over the slope (a correction below the tolerance).
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "base/case_options.hpp"

namespace ft::run {

struct TrimSettings {
  double slope_per_rad = 0;      // the start's dCm/dalpha (< 0)
  double orders_per_update = 2;  // the flow's answer to an update before the next
  double relaxation = 1;         // r of the Newton step
  double alpha_tol_deg = 1e-4;   // an update this small (or smaller) ends the angle's search
  double secant_min_deg = 0.1;   // the secant slope from updates at least this far apart
  double max_step_deg = 5;       // no single update moves the angle more than this
};

// The case's trim.* keys, the first slope the case's trim.slope_per_rad or else `estimate_slope`
// (the modified-Newtonian one; a caller checks it is < 0).
inline TrimSettings trim_settings(const CaseOptions& c, double estimate_slope) {
  TrimSettings t;
  t.slope_per_rad = c.trim.slope_per_rad.value_or(estimate_slope);
  t.orders_per_update = c.trim.orders_per_update;
  t.relaxation = c.trim.relaxation;
  t.alpha_tol_deg = c.trim.alpha_tol_deg;
  t.secant_min_deg = c.trim.secant_min_deg;
  return t;
}

// The first angle: the estimate's trim (trim.start "estimate", when it has one) or flow.alpha_deg.
inline double trim_start_deg(const CaseOptions& c, std::optional<double> estimate_trim_deg) {
  return c.trim.start == TrimStart::Estimate && estimate_trim_deg ? *estimate_trim_deg : c.flow.alpha_deg;
}

struct TrimUpdate {
  long iteration;
  double alpha_deg, cm, slope_per_rad, residual;
};

class TrimDriver {
 public:
  explicit TrimDriver(const TrimSettings& s) : s_(s), slope_(s.slope_per_rad) {}

  // After an iteration at alpha_deg with its Cm and density residual; run_target_met: the
  // whole run's residual target holds now. A new angle to turn the stream to, or nothing.
  std::optional<double> after_iteration(long iteration, double alpha_deg, double cm, double residual,
                                        bool run_target_met) {
    peak_ = std::max(peak_, residual);
    if (++since_update_ < kLeastIterationsBetween) return std::nullopt;
    const bool answered = residual <= peak_ * std::pow(10.0, -s_.orders_per_update);
    if (!answered && !run_target_met) return std::nullopt;
    if (!updates_.empty()) {  // the secant, once the angles are far enough apart
      const TrimUpdate& last = updates_.back();
      const double d_alpha = (alpha_deg - last.alpha_deg) * M_PI / 180.0;
      if (std::abs(alpha_deg - last.alpha_deg) >= s_.secant_min_deg) {
        const double secant = (cm - last.cm) / d_alpha;
        if (secant < 0 && secant > 3 * s_.slope_per_rad && secant < s_.slope_per_rad / 3) slope_ = secant;
      }
    }
    const double step_deg = -s_.relaxation * cm / slope_ * 180.0 / M_PI;
    updates_.push_back({iteration, alpha_deg, cm, slope_, residual});
    converged_ = std::abs(step_deg) <= s_.alpha_tol_deg;
    peak_ = residual;  // the next look waits for the flow to fall further (or for the run's target)
    if (converged_) return std::nullopt;
    since_update_ = 0;
    ++moves_;
    peak_ = 0;  // the next update waits for the flow's answer to this one: the jump, then the fall
    return alpha_deg + std::clamp(step_deg, -s_.max_step_deg, s_.max_step_deg);
  }

  // The search has ended: the last update would have moved the angle by no more than the tolerance.
  bool converged() const { return converged_; }
  double slope_per_rad() const { return slope_; }
  long moves() const { return moves_; }  // updates that turned the stream
  const std::vector<TrimUpdate>& updates() const { return updates_; }
  // The trim: alpha corrected by Cm over the slope.
  double trim_deg(double alpha_deg, double cm) const { return alpha_deg - cm / slope_ * 180.0 / M_PI; }

 private:
  static constexpr int kLeastIterationsBetween = 10;  // (the run's target can hold just after an update)
  TrimSettings s_;
  double slope_;
  int since_update_ = 0;
  long moves_ = 0;
  double peak_ = 0;
  bool converged_ = false;
  std::vector<TrimUpdate> updates_;
};

}  // namespace ft::run
