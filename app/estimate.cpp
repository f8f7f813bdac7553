#include "estimate.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "base/seconds_since.hpp"
#include "newtonian.hpp"

namespace ft::app {

nlohmann::ordered_json run_estimate(const io::Case& c) {
  const auto t0 = std::chrono::steady_clock::now();
  const meshgen::NewtonianEstimate e = meshgen::newtonian_estimate(c);
  const double seconds = base::seconds_since(t0);
  const double at = e.trim_deg.value_or(c.flow.alpha_deg);
  std::cout << "Modified Newtonian theory, " << c.name << " (" << c.geometry.body << ", M " << c.flow.mach << ", gamma "
            << c.flow.gamma << "): Cp_max " << std::setprecision(6) << e.cp_max << "\n";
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

}  // namespace ft::app
