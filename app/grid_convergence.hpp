#pragma once
// Richardson extrapolation and the grid-convergence index of a quantity computed on three meshes,
// by the procedure of Celik, Ghia, Roache, Freitas, Coleman & Raad, "Procedure for estimation and
// reporting of uncertainty due to discretization in CFD applications", J. Fluids Eng. 130 (2008)
// 078001 (after Roache 1994). Mesh 1 is the finest; the representative size is h = N^(-1/3)
// for N cells in 3-D, so the refinement ratios are r21 = (N1/N2)^(1/3), r32 = (N2/N3)^(1/3).
#include <cmath>

namespace ft::app {

struct GridConvergence {
  double r21 = NAN, r32 = NAN;
  double observed_order = NAN;  // p
  double extrapolated = NAN;    // phi_ext^21
  double gci_fine = NAN;        // GCI_fine^21, relative (1.25 |(phi1 - phi2) / phi1| / (r21^p - 1))
  bool oscillatory = false;     // the differences change sign
  bool converged = false;       // the fixed-point iteration for p converged
};

// phi1 on the finest mesh (n1 cells) ... phi3 on the coarsest (n3 cells).
inline GridConvergence grid_convergence(double phi1, double phi2, double phi3, double n1, double n2, double n3) {
  GridConvergence g;
  g.r21 = std::cbrt(n1 / n2);
  g.r32 = std::cbrt(n2 / n3);
  const double e32 = phi3 - phi2, e21 = phi2 - phi1;
  if (e21 == 0.0 || e32 == 0.0) return g;  // no measurable change: nothing to extrapolate
  const double s = e32 / e21 > 0 ? 1.0 : -1.0;
  g.oscillatory = s < 0;
  // p = |ln|e32/e21| + q(p)| / ln r21,  q(p) = ln((r21^p - s) / (r32^p - s))  (Celik eq. 3)
  double p = std::abs(std::log(std::abs(e32 / e21))) / std::log(g.r21);
  for (int it = 0; it < 200; ++it) {
    const double q = std::log((std::pow(g.r21, p) - s) / (std::pow(g.r32, p) - s));
    const double next = std::abs(std::log(std::abs(e32 / e21)) + q) / std::log(g.r21);
    if (std::abs(next - p) < 1e-12 * std::max(1.0, p)) {
      p = next;
      g.converged = true;
      break;
    }
    p = next;
  }
  g.observed_order = p;
  const double rp = std::pow(g.r21, p);
  g.extrapolated = (rp * phi1 - phi2) / (rp - 1.0);
  g.gci_fine = 1.25 * std::abs((phi1 - phi2) / phi1) / (rp - 1.0);
  return g;
}

}  // namespace ft::app
