#pragma once
// Modified Newtonian theory (Lees' modification of Newton's impact theory; Anderson, Hypersonic
// and High-Temperature Gas Dynamics, 2nd ed., sec. 3.2): on a surface element facing the stream,
// Cp = Cp_max sin^2(theta), theta the angle between the stream and the surface (sin theta =
// -V.n / |V|, n the outward normal), and Cp = 0 in the shadow (V.n >= 0). Cp_max is the
// stagnation-point value behind a normal shock (Rayleigh's pitot formula). Integrated over an
// axisymmetric body in the conventions of the flow loads (flow/loads.hpp): body axes, moments
// about the centre of gravity, reference area pi D^2 / 4 and length D = 1.
//
// What it is for: an answer in well under a second that brackets the Euler trim (a starting
// angle for the trim solver, a slope dCm/dalpha for its angle updates and for the critical
// damping of a free run). It is not the Euler answer: the theory knows nothing of the flow's
// expansion round the shoulder, which sets the Euler trim.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "axisymmetric_body.hpp"
#include "base/case_options.hpp"

namespace ft::meshgen {

// Cp at the stagnation point behind a normal shock, (p_02 / p_inf - 1) / (gamma M^2 / 2).
double newtonian_cp_max(double mach, double gamma);

struct NewtonianLoads {
  double ca = 0, cn = 0, cm = 0;
};

// The loads of the body at angle of attack alpha [rad] (free stream (cos a, 0, sin a) in body
// axes), by the midpoint rule on `steps_along` pieces of each profile segment and `steps_around`
// azimuths. pitch_rate: the body's rate about +y through the centre of gravity, as q D / V; each
// element then meets the stream at the velocity relative to it, V - omega x (x - x_cg), and its
// Cp is Cp_max times the square of that velocity's normal part (quasi-steady: no alpha-dot term).
NewtonianLoads newtonian_loads(const geom::AxisymmetricBody& body, const Eigen::Vector3d& cg, double alpha_rad,
                               double cp_max, int steps_along = 200, int steps_around = 720, double pitch_rate = 0);

struct NewtonianEstimate {
  double cp_max = 0;
  std::vector<double> alpha_deg, cm, ca, cn;  // the scan, every degree over [0, 90]
  std::optional<double> trim_deg;             // the first stable zero of Cm (dCm/dalpha < 0), to 1e-6 deg
  double slope_per_rad = 0;                   // dCm/dalpha at the trim (at the case's angle without one)
  double cm_q = 0;                            // dCm/d(q D / V) there: the theory's pitch damping (< 0: damped)
  NewtonianLoads at_trim;                     // (at the case's angle without a trim)
};

// For the case's body, centre of gravity, Mach number and gamma.
NewtonianEstimate newtonian_estimate(const CaseOptions& c);

// The damping c of dynamics.damping, set from its rule (critical or optimal; a number stays as it
// is): the motion's damping 2 zeta sqrt(I_z k), k = -q S D dCm/dalpha, less the flow's own
// -q S D Cm_q (D / V) (both from the estimate at its trim; no less than 0); zeta = 1 (critical),
// or the damping ratio whose first overshoot exp(-pi zeta / sqrt(1 - zeta^2)) is the trim
// criterion's band over the release's distance from the estimated trim (optimal: the quickest
// settling of a second-order system into that band). What was chosen goes to `out`.
double damping_from_rule(const CaseOptions& c, nlohmann::ordered_json& out);

}  // namespace ft::meshgen
