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

// Steger & Warming (1981): F+- = R Lambda+- R^-1 Q with the eigenvalues of the ALE Jacobian,
// Ubar, Ubar + c, Ubar - c (the eigenvectors are those of the fixed-face Jacobian), in the
// closed form of their eq. (5.13).
State steger_warming_plus(const Gas& gas, const State& q, const Vec3& n, double a_t);
State steger_warming_minus(const Gas& gas, const State& q, const Vec3& n, double a_t);

enum class FluxScheme { VanLeer, StegerWarming };
FluxScheme flux_scheme_from_name(const std::string& name);  // "van_leer" | "steger_warming"

// The interface flux of eq. (7): F+(Q_L) + F-(Q_R), Q_L on the side n points away from.
State split_flux(FluxScheme scheme, const Gas& gas, const State& ql, const State& qr,
                 const Vec3& n, double a_t);

}  // namespace ft::flow
