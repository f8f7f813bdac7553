#pragma once
// Flux-vector splitting of the ALE flux of the note's eqs. (3)-(5) and (7):
//   F(Q) . n - a_t Q = (U.n) (rho, rho u, rho v, rho w, rho E + p) + p (0, n, a_t),
// U = u - x_t the velocity relative to the moving face, a_t = x_t . n its normal speed.
// Both splittings split on the relative normal velocity Ubar = u.n - a_t, so that
// F+(Q) + F-(Q) is the full ALE flux and the splitting is that of the frame moving with the face.
//
// All fluxes are per unit area: multiply by |S|. n is a unit normal.
#include "gas.hpp"

namespace ft::flow {

// The full (unsplit) ALE flux.
State ale_flux(const Gas& gas, const State& q, const Vec3& n, double a_t);
// Its Jacobian times dq, A(q) dq (the flux's directional derivative): with F = Ubar Q + p (0, n, u.n),
// dF = dUbar Q + Ubar dQ + dp (0, n, u.n) + p (0, 0, dUbar), dUbar = (dm . n - (u.n) drho) / rho,
// dp = (gamma - 1) (dE - u . dm + |u|^2 drho / 2). Linear in dq: no division by an updated density.
State ale_flux_jacobian_times(const Gas& gas, const State& q, const Vec3& n, double a_t, const State& dq);

// van Leer (1982): mass flux f+- = +-rho c (M +- 1)^2 / 4 with M = Ubar / c; momentum
// f+- u + p+- n with p+- = p (M +- 1)^2 (2 -+ M) / 4; energy
// f+- [((gamma - 1) Ubar +- 2c)^2 / (2 (gamma^2 - 1)) + (|u|^2 - Ubar^2) / 2] + a_t p+-.
// (The a_t p+- term is the work of the moving face; with a_t = 0 this is van Leer's flux.)
State van_leer_plus(const Gas& gas, const State& q, const Vec3& n, double a_t);
State van_leer_minus(const Gas& gas, const State& q, const Vec3& n, double a_t);

// van Leer with Haenel's energy flux (Haenel, Schwane & Seider, AIAA 87-1105): f+- H + a_t p+-,
// H = (rho E + p) / rho the side's total enthalpy; mass and momentum as van Leer's. Where both
// face states carry the same H the energy flux is that H times the mass flux (van Leer's own is
// not), so at first order a uniform H stays uniform; second-order face states, reconstructed
// in rho, u and p, need not share it.
State van_leer_haenel_plus(const Gas& gas, const State& q, const Vec3& n, double a_t);
State van_leer_haenel_minus(const Gas& gas, const State& q, const Vec3& n, double a_t);

// Steger & Warming (1981): F+- = R Lambda+- R^-1 Q with the eigenvalues of the ALE Jacobian,
// Ubar, Ubar + c, Ubar - c (the eigenvectors are those of the fixed-face Jacobian), in the
// closed form of their eq. (5.13).
State steger_warming_plus(const Gas& gas, const State& q, const Vec3& n, double a_t);
State steger_warming_minus(const Gas& gas, const State& q, const Vec3& n, double a_t);

enum class FluxScheme { VanLeer, VanLeerHaenel, StegerWarming };

// The interface flux of eq. (7): F+(Q_L) + F-(Q_R), Q_L on the side n points away from.
State split_flux(FluxScheme scheme, const Gas& gas, const State& ql, const State& qr, const Vec3& n, double a_t);

// The same fluxes of primitive states (rho, u, v, w, p), inline: the residual reconstructs
// primitive values and evaluates these at every face, and a conversion to conserved variables
// and back would cost two divisions a side. sgn +1: F+, -1: F-.
namespace kernel {

inline State ale_flux(const GasConstants& g, const PrimitiveArray& w, const Vec3& n, double a_t) {
  const double p = w[4], ub = w[1] * n.x() + w[2] * n.y() + w[3] * n.z() - a_t;
  const double mass = ub * w[0];
  const double energy = p * g.inv_gm1 + 0.5 * w[0] * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  return {mass, mass * w[1] + p * n.x(), mass * w[2] + p * n.y(), mass * w[3] + p * n.z(), ub * (energy + p) + p * a_t};
}

// The sound speed, Ubar and the normal Mach number M = Ubar / c of a face state, on which van
// Leer's flux branches.
struct NormalMach {
  double c, ub, m;
};
inline NormalMach normal_mach(const GasConstants& g, const PrimitiveArray& w, const Vec3& n, double a_t) {
  const double c = std::sqrt(g.gamma * w[4] / w[0]);
  const double ub = w[1] * n.x() + w[2] * n.y() + w[3] * n.z() - a_t;
  return {c, ub, ub / c};
}

// kHaenel: the energy flux f+- H + a_t p+- in place of van Leer's.
template <bool kHaenel = false>
inline State van_leer(const GasConstants& g, const PrimitiveArray& w, const Vec3& n, double a_t, double sgn) {
  const double rho = w[0], p = w[4];
  const auto [c, ub, m] = normal_mach(g, w, n, a_t);
  if (sgn * m >= 1.0) return ale_flux(g, w, n, a_t);
  if (sgn * m <= -1.0) return {0, 0, 0, 0, 0};
  const double m1 = m + sgn;
  const double fm = 0.25 * sgn * rho * c * m1 * m1;
  const double ps = 0.25 * p * m1 * m1 * (2.0 - sgn * m);
  const double u2 = w[1] * w[1] + w[2] * w[2] + w[3] * w[3];
  double energy;
  if constexpr (kHaenel) {
    energy = fm * (c * c * g.inv_gm1 + 0.5 * u2) + a_t * ps;  // H = c^2 / (gamma - 1) + |u|^2 / 2
  } else {
    const double h = g.gm1 * ub + sgn * 2.0 * c;
    energy = fm * (h * h * g.inv_2_g2m1 + 0.5 * (u2 - ub * ub)) + a_t * ps;
  }
  return {fm, fm * w[1] + ps * n.x(), fm * w[2] + ps * n.y(), fm * w[3] + ps * n.z(), energy};
}

// Steger-Warming with eigenvalues l1 = Ubar, l4 = Ubar + c, l5 = Ubar - c, split to `sgn`.
inline State steger_warming(const GasConstants& g, const PrimitiveArray& w, const Vec3& n, double a_t, double sgn) {
  const double rho = w[0], p = w[4];
  const Vec3 u(w[1], w[2], w[3]);
  const double c = std::sqrt(g.gamma * p / rho);
  const double ub = u.dot(n) - a_t;
  auto split = [sgn](double l) { return 0.5 * (l + sgn * std::abs(l)); };
  const double l1 = split(ub), l4 = split(ub + c), l5 = split(ub - c);
  const double k = 0.5 * rho / g.gamma;
  const Vec3 up = u + c * n, um = u - c * n;
  const double mass = k * (2.0 * g.gm1 * l1 + l4 + l5);
  const Vec3 mom = k * (2.0 * g.gm1 * l1 * u + l4 * up + l5 * um);
  const double energy = k * (g.gm1 * l1 * u.squaredNorm() + 0.5 * l4 * up.squaredNorm() + 0.5 * l5 * um.squaredNorm() +
                             0.5 * (3.0 - g.gamma) * (l4 + l5) * c * c * g.inv_gm1);
  return {mass, mom.x(), mom.y(), mom.z(), energy};
}

// ale_flux_jacobian_times with the state's 1 / rho, velocity and pressure given (an implicit sweep
// visits each cell from each of its faces).
inline State ale_flux_jacobian_times(const GasConstants& g, const State& q, double inv_rho, const Vec3& u, double p,
                                     const Vec3& n, double a_t, const State& dq) {
  const double un = u.dot(n), ub = un - a_t;
  const Vec3 dm(dq[1], dq[2], dq[3]);
  const double dub = (dm.dot(n) - un * dq[0]) * inv_rho;
  const double dp = g.gm1 * (dq[4] - u.dot(dm) + 0.5 * u.squaredNorm() * dq[0]);
  State out;
  for (int k = 0; k < 5; ++k) out[k] = dub * q[k] + ub * dq[k];
  out[1] += dp * n.x();
  out[2] += dp * n.y();
  out[3] += dp * n.z();
  out[4] += dp * un + p * dub;
  return out;
}

inline State split_flux(FluxScheme scheme, const GasConstants& g, const PrimitiveArray& wl, const PrimitiveArray& wr,
                        const Vec3& n, double a_t) {
  State fp, fm;
  switch (scheme) {
    case FluxScheme::VanLeer:
      fp = van_leer(g, wl, n, a_t, +1.0), fm = van_leer(g, wr, n, a_t, -1.0);
      break;
    case FluxScheme::VanLeerHaenel:
      fp = van_leer<true>(g, wl, n, a_t, +1.0), fm = van_leer<true>(g, wr, n, a_t, -1.0);
      break;
    case FluxScheme::StegerWarming:
      fp = steger_warming(g, wl, n, a_t, +1.0), fm = steger_warming(g, wr, n, a_t, -1.0);
      break;
  }
  return {fp[0] + fm[0], fp[1] + fm[1], fp[2] + fm[2], fp[3] + fm[3], fp[4] + fm[4]};
}

// The floating-point operations of the kernels above, counted from their source: each +, -, *,
// /, sqrt, abs, min and max one, a comparison none, constants (sgn = +-1 among them) folded.
// van Leer per face side: the sound speed, Ubar and M (common), then the subsonic branch's
// split flux, or the whole ALE flux where the side is supersonic towards the face, or nothing
// where it is supersonic away from it; Steger-Warming has no branch.
inline constexpr int kAleFluxFlops = 29;
inline constexpr int kVanLeerCommonFlops = 10, kVanLeerSubsonicFlops = 36, kVanLeerHaenelSubsonicFlops = 30;
inline constexpr int kStegerWarmingFlops = 91;
inline constexpr int kSplitFluxSumFlops = 5;  // F+ + F-

// Which branch van Leer's flux takes on one side (sgn as in van_leer), by its own test.
enum class VanLeerBranch { Subsonic, Supersonic, Zero };
inline VanLeerBranch van_leer_branch(const GasConstants& g, const PrimitiveArray& w, const Vec3& n, double a_t,
                                     double sgn) {
  const double m = normal_mach(g, w, n, a_t).m;
  return sgn * m >= 1.0 ? VanLeerBranch::Supersonic : sgn * m <= -1.0 ? VanLeerBranch::Zero : VanLeerBranch::Subsonic;
}

}  // namespace kernel

}  // namespace ft::flow
