#include "newtonian.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "case_geometry.hpp"
#include "run/static_trim.hpp"

namespace ft::meshgen {

double newtonian_cp_max(double mach, double gamma) {
  const double m2 = mach * mach;
  // Rayleigh's pitot formula: the total pressure behind a normal shock over the static ahead.
  const double p02 =
      std::pow((gamma + 1) * (gamma + 1) * m2 / (4 * gamma * m2 - 2 * (gamma - 1)), gamma / (gamma - 1)) *
      (1 - gamma + 2 * gamma * m2) / (gamma + 1);
  return (p02 - 1) / (0.5 * gamma * m2);
}

NewtonianLoads newtonian_loads(const geom::AxisymmetricBody& body, const Eigen::Vector3d& cg, double alpha_rad,
                               double cp_max, int steps_along, int steps_around, double pitch_rate) {
  const Eigen::Vector3d rate(0.0, pitch_rate, 0.0);
  const Eigen::Vector3d v(std::cos(alpha_rad), 0.0, std::sin(alpha_rad));
  // Force and moment per unit dynamic pressure: F = sum Cp (-n) dA, M = sum (x - cg) x F_element.
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  const double dphi = 2 * M_PI / steps_around;
  std::vector<double> cos_phi(static_cast<size_t>(steps_around)), sin_phi(static_cast<size_t>(steps_around));
  for (int k = 0; k < steps_around; ++k)
    cos_phi[size_t(k)] = std::cos((k + 0.5) * dphi), sin_phi[size_t(k)] = std::sin((k + 0.5) * dphi);
  for (const auto& seg : body.segments()) {
    const double ds = seg.length() / steps_along;
    for (int i = 0; i < steps_along; ++i) {
      const double t = (i + 0.5) / steps_along;
      const geom::Vec2 p = seg.point(t), n2 = seg.outward_normal(t);
      const double ring = p.y() * ds * dphi;  // dA = r ds dphi
      for (int k = 0; k < steps_around; ++k) {
        const double cp = cos_phi[size_t(k)], sp = sin_phi[size_t(k)];
        const Eigen::Vector3d n(n2.x(), n2.y() * cp, n2.y() * sp);
        const Eigen::Vector3d x(p.x(), p.y() * cp, p.y() * sp);
        // The stream's velocity normal to the element, relative to it (|V| = 1).
        const double facing = pitch_rate == 0 ? -v.dot(n) : -(v - rate.cross(x - cg)).dot(n);
        if (facing <= 0) continue;  // in the shadow
        const Eigen::Vector3d f = -cp_max * facing * facing * ring * n;
        force += f;
        moment += (x - cg).cross(f);
      }
    }
  }
  constexpr double kArea = M_PI / 4.0;  // flow::kReferenceArea (D = 1)
  return {force.x() / kArea, force.z() / kArea, moment.y() / kArea};
}

NewtonianEstimate newtonian_estimate(const CaseOptions& c) {
  const geom::AxisymmetricBody body = body_from_case(c);
  const Eigen::Vector3d& cg = c.geometry.center_of_gravity;
  NewtonianEstimate e;
  e.cp_max = newtonian_cp_max(c.flow.mach, c.flow.gamma);
  auto loads_deg = [&](double a_deg) { return newtonian_loads(body, cg, a_deg * M_PI / 180.0, e.cp_max); };
  for (int a = 0; a <= 90; ++a) {
    const NewtonianLoads l = loads_deg(a);
    e.alpha_deg.push_back(a), e.cm.push_back(l.cm), e.ca.push_back(l.ca), e.cn.push_back(l.cn);
  }
  double at = c.flow.alpha_deg;
  // A body symmetric about its axis with the centre of gravity on it: Cm(0) = 0 up to round-off.
  const double cm_scale = std::abs(e.cm[1]) + std::abs(e.ca[0]);
  if (std::abs(e.cm[0]) <= 1e-12 * cm_scale && e.cm[1] < 0) e.trim_deg = at = 0.0;
  for (size_t i = 1; !e.trim_deg && i < e.alpha_deg.size(); ++i) {
    if (!run::stable_trim_between(e.alpha_deg[i - 1], e.cm[i - 1], e.alpha_deg[i], e.cm[i])) continue;
    double lo = e.alpha_deg[i - 1], hi = e.alpha_deg[i];  // Cm(lo) > 0 >= Cm(hi)
    while (hi - lo > 1e-6) {
      const double mid = 0.5 * (lo + hi);
      (loads_deg(mid).cm > 0 ? lo : hi) = mid;
    }
    e.trim_deg = at = 0.5 * (lo + hi);
    break;
  }
  constexpr double kHalfStepDeg = 0.25;  // the central difference's half step
  e.slope_per_rad =
      (loads_deg(at + kHalfStepDeg).cm - loads_deg(at - kHalfStepDeg).cm) / (2 * kHalfStepDeg * M_PI / 180.0);
  e.at_trim = loads_deg(at);
  constexpr double kHalfRate = 0.01;  // (q D / V)
  e.cm_q = (newtonian_loads(body, cg, at * M_PI / 180.0, e.cp_max, 200, 720, kHalfRate).cm -
            newtonian_loads(body, cg, at * M_PI / 180.0, e.cp_max, 200, 720, -kHalfRate).cm) /
           (2 * kHalfRate);
  return e;
}

double damping_from_rule(const CaseOptions& c, nlohmann::ordered_json& out) {
  if (c.dynamics.damping_rule == DampingRule::Value) return c.dynamics.damping;
  const NewtonianEstimate e = newtonian_estimate(c);
  if (!(e.slope_per_rad < 0) || !e.trim_deg)
    throw io::CaseError(c.source + ": key \"dynamics.damping\": \"" + word(c.dynamics.damping_rule) +
                        "\" needs a stable modified-Newtonian trim, and the estimate has none (slope " +
                        std::to_string(e.slope_per_rad) + " per rad): give the damping as a number");
  const double speed = c.flow.reference_velocity == ReferenceVelocity::Sound ? c.flow.mach : 1.0;
  const double stiffness = -0.5 * speed * speed * (M_PI / 4.0) * e.slope_per_rad;  // -q S D dCm/dalpha
  const double critical = 2.0 * std::sqrt(c.dynamics.inertia * stiffness);
  double zeta = 1.0, band = NAN;
  if (c.dynamics.damping_rule == DampingRule::Optimal) {
    band =
        c.dynamics.trim_criterion == TrimCriterionKind::Band ? 0.5 * c.dynamics.trim_band_deg : c.dynamics.trim_fit_deg;
    const double ratio = band / std::abs(c.flow.alpha_deg - *e.trim_deg);
    if (ratio < 1) {
      const double l = std::log(ratio);
      zeta = -l / std::sqrt(M_PI * M_PI + l * l);
    }
  }
  // The flow's own damping, -q S D dCm/d(omega), omega in U_ref / D: the motion's damping ratio is
  // the artificial and the flow's together.
  const double flow_damping = -0.5 * speed * speed * (M_PI / 4.0) * e.cm_q / speed;
  const double damping = std::max(0.0, zeta * critical - flow_damping);
  out = {{"rule", word(c.dynamics.damping_rule)},
         {"damping", damping},
         {"damping_ratio", zeta},
         {"critical_damping", critical},
         {"flow_damping_estimate", flow_damping},
         {"dcm_dalpha_per_rad", e.slope_per_rad},
         {"cm_q", e.cm_q},
         {"estimate_alpha_trim_deg", *e.trim_deg},
         {"from", "modified-Newtonian estimate"}};
  if (!std::isnan(band)) out["band_deg"] = band;
  std::cout << "dynamics.damping " << word(c.dynamics.damping_rule) << ": c = " << damping << " (the motion's damping "
            << "ratio " << zeta << " of the critical " << critical << " less the flow's own " << flow_damping
            << ", from the modified-Newtonian dCm/dalpha " << e.slope_per_rad << " per rad and Cm_q " << e.cm_q
            << ")\n";
  return damping;
}

}  // namespace ft::meshgen
