#include "pitch_derivatives.hpp"

#include <cmath>
#include <deque>
#include <vector>

#include "dynamics/oscillator_fit.hpp"
#include "report/common.hpp"

namespace ft::app {

namespace {
nlohmann::ordered_json none(const std::string& why) { return {{"available", false}, {"reason", why}}; }
}  // namespace

nlohmann::ordered_json pitch_derivatives(const std::string& history_csv, const io::Case& c) {
  auto cols = report::read_csv(history_csv);  // (the report's reader of the run's CSV files)
  const std::vector<double> &t = cols["time"], &alpha_deg = cols["alpha_deg"], &omega = cols["omega"], &cm = cols["cm"];
  if (t.size() < 16 || alpha_deg.size() != t.size() || omega.size() != t.size() || cm.size() != t.size())
    return none("fewer than 16 steps in " + history_csv);
  const double speed = c.flow.reference_velocity == "sound" ? c.flow.mach : 1.0;
  const double qsd = 0.5 * speed * speed * (M_PI / 4.0);  // q S D, D = 1
  const double inertia = c.dynamics.inertia, damping = c.dynamics.damping;
  nlohmann::ordered_json out{{"available", true}};
  if (c.dynamics.mode == "prescribed") {
    const double w = c.dynamics.prescribed_omega, period = 2 * M_PI / w;
    const long whole = long(std::floor(t.back() / period));
    if (whole < 2) return none("fewer than two whole periods of the prescribed motion");
    std::vector<double> a, o, m;
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] >= period && t[i] <= whole * period)
        a.push_back(alpha_deg[i] * M_PI / 180.0), o.push_back(omega[i]), m.push_back(cm[i]);
    const dynamics::MomentFit f = dynamics::fit_moment(a, o, m);
    if (!f.ok) return none("the moment fit failed");
    out["method"] = "forced oscillation: Cm = Cm_0 + Cm_alpha alpha + Cm_omega omega over periods 2.." + std::to_string(whole);
    out["reduced_frequency"] = w / speed;
    out["cm_alpha_per_rad"] = f.cm_alpha;
    out["pitch_damping_sum"] = f.cm_omega * speed;
    out["cm_zero_alpha"] = f.cm0;
    out["rms_misfit"] = f.rms_misfit;
  } else {
    // The last half of the run's time, resampled at its mean step.
    std::deque<std::pair<double, double>> tail;
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] >= 0.5 * t.back()) tail.emplace_back(t[i], alpha_deg[i]);
    double step = 0;
    const std::vector<double> a = dynamics::uniform_samples(tail, step);
    const dynamics::RecurrenceFit f = dynamics::fit_recurrence(a);
    if (!f.ok || !(step > 0)) return none("the oscillator fit failed (no fixed point)");
    const dynamics::Mode mode = dynamics::mode_of(f, step);
    if (!(mode.omega_d > 0)) return none("the motion does not oscillate over the last half of the run");
    const double periods = (tail.back().first - tail.front().first) * mode.omega_d / (2 * M_PI);
    out["method"] = "free oscillation: a damped oscillator fitted to alpha over the last half of the run";
    out["periods_fitted"] = periods;
    out["fitted_trim_deg"] = f.trim;
    out["decay_rate"] = mode.sigma;
    out["damped_frequency"] = mode.omega_d;
    out["reduced_frequency"] = mode.omega_d / speed;
    out["cm_alpha_per_rad"] = -inertia * mode.omega_n * mode.omega_n / qsd;
    out["pitch_damping_sum"] = (damping - 2 * mode.sigma * inertia) / qsd * speed;
    out["artificial_damping"] = damping;
    out["rms_misfit_deg"] = f.rms_misfit;
    if (periods < 1) out["warning"] = "less than one period fitted";
  }
  out["dynamically_stable"] = out["pitch_damping_sum"].get<double>() < 0;
  return out;
}

}  // namespace ft::app
