#pragma once
// Exact inviscid supersonic flow over a sharp cone at zero incidence (Taylor & Maccoll, Proc. R.
// Soc. A 139, 1933; tabulated in NACA Report 1135): the oblique shock at angle beta turns the
// stream, and between the shock and the cone the flow is conical, governed by the Taylor-Maccoll
// equation for the radial velocity V_r(theta) (nondimensional with the maximum speed):
//   (g-1)/2 (1 - V_r^2 - V_r'^2) (2 V_r + V_r' cot(theta) + V_r'') = V_r' (V_r V_r' + V_r' V_r'').
// The shock angle is found (by bisection) such that V_theta = V_r' vanishes on the cone.
namespace ft::verify {

struct ConeFlow {
  double shock_angle_deg;
  double surface_mach;
  double surface_pressure_ratio;  // p_cone / p_inf
  double cp;                      // (p_cone - p_inf) / (gamma/2 p_inf M^2)
};

// Throws std::domain_error if the shock would be detached (cone too blunt for the Mach number).
ConeFlow taylor_maccoll(double mach, double cone_half_angle_deg, double gamma = 1.4);

}  // namespace ft::verify
