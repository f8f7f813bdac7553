#include "pitch_derivatives.hpp"

#include <cmath>
#include <deque>
#include <fstream>
#include <sstream>
#include <vector>

#include "dynamics/oscillator_fit.hpp"

namespace ft::app {

namespace {
struct Columns {
  std::vector<double> t, alpha_deg, omega, cm;
};

Columns read_history(const std::string& path) {
  Columns h;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return h;
  std::vector<std::string> names;
  {
    std::istringstream s(line);
    for (std::string n; std::getline(s, n, ',');) names.push_back(n);
  }
  auto index = [&](const std::string& n) {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return int(i);
    return -1;
  };
  const int it = index("time"), ia = index("alpha_deg"), io = index("omega"), ic = index("cm");
  if (it < 0 || ia < 0 || io < 0 || ic < 0) return h;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream s(line);
    for (std::string x; std::getline(s, x, ',');) v.push_back(std::strtod(x.c_str(), nullptr));
    if (int(v.size()) < int(names.size())) continue;
    h.t.push_back(v[size_t(it)]), h.alpha_deg.push_back(v[size_t(ia)]), h.omega.push_back(v[size_t(io)]),
        h.cm.push_back(v[size_t(ic)]);
  }
  return h;
}

nlohmann::ordered_json none(const std::string& why) { return {{"available", false}, {"reason", why}}; }
}  // namespace

nlohmann::ordered_json pitch_derivatives(const std::string& history_csv, const io::Case& c) {
  const Columns h = read_history(history_csv);
  if (h.t.size() < 16) return none("fewer than 16 steps in " + history_csv);
  const double speed = c.flow.reference_velocity == "sound" ? c.flow.mach : 1.0;
  const double qsd = 0.5 * speed * speed * (M_PI / 4.0);  // q S D, D = 1
  const double inertia = c.dynamics.inertia, damping = c.dynamics.damping;
  nlohmann::ordered_json out{{"available", true}};
  if (c.dynamics.mode == "prescribed") {
    const double w = c.dynamics.prescribed_omega, period = 2 * M_PI / w;
    const long whole = long(std::floor(h.t.back() / period));
    if (whole < 2) return none("fewer than two whole periods of the prescribed motion");
    std::vector<double> a, o, m;
    for (size_t i = 0; i < h.t.size(); ++i)
      if (h.t[i] >= period && h.t[i] <= whole * period)
        a.push_back(h.alpha_deg[i] * M_PI / 180.0), o.push_back(h.omega[i]), m.push_back(h.cm[i]);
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
    for (size_t i = 0; i < h.t.size(); ++i)
      if (h.t[i] >= 0.5 * h.t.back()) tail.emplace_back(h.t[i], h.alpha_deg[i]);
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
