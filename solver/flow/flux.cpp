#include "flux.hpp"

#include <stdexcept>

namespace ft::flow {

State ale_flux(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  const Primitive w = gas.primitive(q);
  const double ub = w.u.dot(n) - a_t;
  return {ub * q[0], ub * q[1] + w.p * n.x(), ub * q[2] + w.p * n.y(), ub * q[3] + w.p * n.z(),
          ub * (q[4] + w.p) + w.p * a_t};
}

State ale_flux_jacobian_times(const Gas& gas, const State& q, const Vec3& n, double a_t, const State& dq) {
  const Primitive w = gas.primitive(q);
  const double un = w.u.dot(n), ub = un - a_t;
  const Vec3 dm(dq[1], dq[2], dq[3]);
  const double dub = (dm.dot(n) - un * dq[0]) / w.rho;
  const double dp = (gas.gamma - 1.0) * (dq[4] - w.u.dot(dm) + 0.5 * w.u.squaredNorm() * dq[0]);
  State out;
  for (int k = 0; k < 5; ++k) out[k] = dub * q[k] + ub * dq[k];
  out[1] += dp * n.x();
  out[2] += dp * n.y();
  out[3] += dp * n.z();
  out[4] += dp * un + w.p * dub;
  return out;
}

namespace {

// van Leer's split flux towards the side `sgn` (+1: F+, -1: F-).
State van_leer(const Gas& gas, const State& q, const Vec3& n, double a_t, double sgn) {
  const Primitive w = gas.primitive(q);
  const double g = gas.gamma;
  const double c = gas.sound_speed(w.rho, w.p);
  const double ub = w.u.dot(n) - a_t;
  const double m = ub / c;
  if (sgn * m >= 1.0) return ale_flux(gas, q, n, a_t);
  if (sgn * m <= -1.0) return {0, 0, 0, 0, 0};
  const double fm = sgn * w.rho * c * (m + sgn) * (m + sgn) / 4.0;
  const double ps = w.p * (m + sgn) * (m + sgn) * (2.0 - sgn * m) / 4.0;
  const double h = ((g - 1.0) * ub + sgn * 2.0 * c);
  const double energy = fm * (h * h / (2.0 * (g * g - 1.0)) + 0.5 * (w.u.squaredNorm() - ub * ub)) + a_t * ps;
  return {fm, fm * w.u.x() + ps * n.x(), fm * w.u.y() + ps * n.y(), fm * w.u.z() + ps * n.z(), energy};
}

// Steger-Warming with eigenvalues l1 = Ubar, l4 = Ubar + c, l5 = Ubar - c, split to `sgn`.
State steger_warming(const Gas& gas, const State& q, const Vec3& n, double a_t, double sgn) {
  const Primitive w = gas.primitive(q);
  const double g = gas.gamma;
  const double c = gas.sound_speed(w.rho, w.p);
  const double ub = w.u.dot(n) - a_t;
  auto split = [sgn](double l) { return 0.5 * (l + sgn * std::abs(l)); };
  const double l1 = split(ub), l4 = split(ub + c), l5 = split(ub - c);
  const double k = w.rho / (2.0 * g);
  const Vec3 up = w.u + c * n, um = w.u - c * n;
  const double mass = k * (2.0 * (g - 1.0) * l1 + l4 + l5);
  const Vec3 mom = k * (2.0 * (g - 1.0) * l1 * w.u + l4 * up + l5 * um);
  const double energy = k * ((g - 1.0) * l1 * w.u.squaredNorm() + 0.5 * l4 * up.squaredNorm() +
                             0.5 * l5 * um.squaredNorm() +
                             (3.0 - g) * (l4 + l5) * c * c / (2.0 * (g - 1.0)));
  return {mass, mom.x(), mom.y(), mom.z(), energy};
}

}  // namespace

State van_leer_plus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return van_leer(gas, q, n, a_t, +1.0);
}
State van_leer_minus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return van_leer(gas, q, n, a_t, -1.0);
}
State steger_warming_plus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return steger_warming(gas, q, n, a_t, +1.0);
}
State steger_warming_minus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return steger_warming(gas, q, n, a_t, -1.0);
}

FluxScheme flux_scheme_from_name(const std::string& name) {
  if (name == "van_leer") return FluxScheme::VanLeer;
  if (name == "steger_warming") return FluxScheme::StegerWarming;
  throw std::invalid_argument("unknown flux splitting '" + name + "'");
}

State split_flux(FluxScheme scheme, const Gas& gas, const State& ql, const State& qr,
                 const Vec3& n, double a_t) {
  State fp, fm;
  if (scheme == FluxScheme::VanLeer) {
    fp = van_leer(gas, ql, n, a_t, +1.0);
    fm = van_leer(gas, qr, n, a_t, -1.0);
  } else {
    fp = steger_warming(gas, ql, n, a_t, +1.0);
    fm = steger_warming(gas, qr, n, a_t, -1.0);
  }
  return {fp[0] + fm[0], fp[1] + fm[1], fp[2] + fm[2], fp[3] + fm[3], fp[4] + fm[4]};
}

}  // namespace ft::flow
