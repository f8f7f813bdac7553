#include "estimate.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "newtonian.hpp"

namespace ft::app {

nlohmann::ordered_json run_estimate(const io::Case& c) {
  const auto t0 = std::chrono::steady_clock::now();
  const meshgen::NewtonianEstimate e = meshgen::newtonian_estimate(c);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double at = e.trim_deg.value_or(c.flow.alpha_deg);
  std::cout << "Modified Newtonian theory, " << c.name << " (" << c.geometry.body << ", M " << c.flow.mach
            << ", gamma " << c.flow.gamma << "): Cp_max " << std::setprecision(6) << e.cp_max << "\n";
  if (e.trim_deg)
    std::cout << "  trim angle      " << std::fixed << std::setprecision(3) << *e.trim_deg << " deg\n";
  else
    std::cout << "  no stable trim between 0 and 90 deg (the figures below are at alpha " << at << " deg)\n";
  std::cout << std::defaultfloat << std::setprecision(5) << "  dCm/dalpha      " << e.slope_per_rad << " per rad ("
            << e.slope_per_rad * M_PI / 180.0 << " per deg)\n"
            << "  CA, CN there    " << e.at_trim.ca << ", " << e.at_trim.cn << "\n"
            << "  Cm_q there      " << e.cm_q << " (per q D / V; quasi-steady, no alpha-dot term)\n"
            << "  (" << std::setprecision(2) << seconds << " s; an estimate: the Euler trim is the solver's)\n";
  nlohmann::ordered_json out;
  out["case"] = c.name;
  out["method"] = "modified Newtonian";
  out["mach"] = c.flow.mach;
  out["gamma"] = c.flow.gamma;
  out["cp_max"] = e.cp_max;
  out["alpha_trim_deg"] = e.trim_deg ? nlohmann::ordered_json(*e.trim_deg) : nlohmann::ordered_json();
  out["at_alpha_deg"] = at;
  out["dcm_dalpha_per_rad"] = e.slope_per_rad;
  out["cm_q"] = e.cm_q;
  out["ca"] = e.at_trim.ca;
  out["cn"] = e.at_trim.cn;
  out["seconds"] = seconds;
  out["scan"] = {{"alpha_deg", e.alpha_deg}, {"cm", e.cm}, {"ca", e.ca}, {"cn", e.cn}};
  return out;
}

io::Case with_damping_rule(const io::Case& c, nlohmann::ordered_json& out) {
  if (c.dynamics.damping_rule == "value") return c;
  const meshgen::NewtonianEstimate e = meshgen::newtonian_estimate(c);
  if (!(e.slope_per_rad < 0) || !e.trim_deg)
    throw io::CaseError(c.source + ": key \"dynamics.damping\": \"" + c.dynamics.damping_rule +
                        "\" needs a stable modified-Newtonian trim, and the estimate has none (slope " +
                        std::to_string(e.slope_per_rad) + " per rad): give the damping as a number");
  const double speed = c.flow.reference_velocity == "sound" ? c.flow.mach : 1.0;
  const double stiffness = -0.5 * speed * speed * (M_PI / 4.0) * e.slope_per_rad;  // -q S D dCm/dalpha
  const double critical = 2.0 * std::sqrt(c.dynamics.inertia * stiffness);
  double zeta = 1.0, band = NAN;
  if (c.dynamics.damping_rule == "optimal") {
    band = c.dynamics.trim_criterion == "band" ? 0.5 * c.dynamics.trim_band_deg : c.dynamics.trim_fit_deg;
    const double ratio = band / std::abs(c.flow.alpha_deg - *e.trim_deg);
    if (ratio < 1) {
      const double l = std::log(ratio);
      zeta = -l / std::sqrt(M_PI * M_PI + l * l);
    }
  }
  // The flow's own damping, -q S D dCm/d(omega), omega in U_ref / D: the motion's damping ratio is
  // the artificial and the flow's together.
  const double flow_damping = -0.5 * speed * speed * (M_PI / 4.0) * e.cm_q / speed;
  io::Case d = c;
  d.dynamics.damping = std::max(0.0, zeta * critical - flow_damping);
  out = {{"rule", c.dynamics.damping_rule}, {"damping", d.dynamics.damping}, {"damping_ratio", zeta},
         {"critical_damping", critical}, {"flow_damping_estimate", flow_damping},
         {"dcm_dalpha_per_rad", e.slope_per_rad}, {"cm_q", e.cm_q},
         {"estimate_alpha_trim_deg", *e.trim_deg}, {"from", "modified-Newtonian estimate"}};
  if (!std::isnan(band)) out["band_deg"] = band;
  std::cout << "dynamics.damping " << c.dynamics.damping_rule << ": c = " << d.dynamics.damping << " (the motion's damping "
            << "ratio " << zeta << " of the critical " << critical << " less the flow's own " << flow_damping
            << ", from the modified-Newtonian dCm/dalpha " << e.slope_per_rad << " per rad and Cm_q " << e.cm_q << ")\n";
  return d;
}

}  // namespace ft::app
