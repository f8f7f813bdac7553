#include "flux.hpp"

#include <stdexcept>

namespace ft::flow {

State ale_flux(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return kernel::ale_flux(GasConstants(gas), to_primitive(gas, q), n, a_t);
}

State ale_flux_jacobian_times(const Gas& gas, const State& q, const Vec3& n, double a_t, const State& dq) {
  const PrimitiveArray w = to_primitive(gas, q);
  return kernel::ale_flux_jacobian_times(GasConstants(gas), q, 1.0 / q[0], Vec3(w[1], w[2], w[3]), w[4], n, a_t, dq);
}

State van_leer_plus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return kernel::van_leer(GasConstants(gas), to_primitive(gas, q), n, a_t, +1.0);
}
State van_leer_minus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return kernel::van_leer(GasConstants(gas), to_primitive(gas, q), n, a_t, -1.0);
}
State van_leer_haenel_plus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return kernel::van_leer<true>(GasConstants(gas), to_primitive(gas, q), n, a_t, +1.0);
}
State van_leer_haenel_minus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return kernel::van_leer<true>(GasConstants(gas), to_primitive(gas, q), n, a_t, -1.0);
}
State steger_warming_plus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return kernel::steger_warming(GasConstants(gas), to_primitive(gas, q), n, a_t, +1.0);
}
State steger_warming_minus(const Gas& gas, const State& q, const Vec3& n, double a_t) {
  return kernel::steger_warming(GasConstants(gas), to_primitive(gas, q), n, a_t, -1.0);
}

State split_flux(FluxScheme scheme, const Gas& gas, const State& ql, const State& qr, const Vec3& n, double a_t) {
  return kernel::split_flux(scheme, GasConstants(gas), to_primitive(gas, ql), to_primitive(gas, qr), n, a_t);
}

}  // namespace ft::flow
