#pragma once
// Perfect gas and the conserved variables of the note's eq. (3):
// Q = (rho, rho u, rho v, rho w, rho E), E the total energy per unit mass,
// p = (gamma - 1) (rho E - rho |u|^2 / 2).
//
// Nondimensionalisation (docs/reference/capsule.md): rho_inf = 1, D = 1, and the reference
// velocity U_ref is the free-stream speed (p_inf = 1 / (gamma M^2), |V_inf| = 1) or the
// free-stream speed of sound (p_inf = 1 / gamma, |V_inf| = M).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>

#include "base/case_options.hpp"

namespace ft::flow {

using Vec3 = Eigen::Vector3d;
using State = std::array<double, 5>;  // conserved variables of one cell

struct Primitive {
  double rho;
  Vec3 u;
  double p;
};

struct Gas {
  double gamma = 1.4;

  double pressure(const State& q) const {
    const double ke = 0.5 * (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) / q[0];
    return (gamma - 1.0) * (q[4] - ke);
  }
  Primitive primitive(const State& q) const { return {q[0], Vec3(q[1], q[2], q[3]) / q[0], pressure(q)}; }
  State conserved(const Primitive& w) const {
    return {w.rho, w.rho * w.u.x(), w.rho * w.u.y(), w.rho * w.u.z(),
            w.p / (gamma - 1.0) + 0.5 * w.rho * w.u.squaredNorm()};
  }
  double sound_speed(double rho, double p) const { return std::sqrt(gamma * p / rho); }

  // A physical state: positive density and pressure, and an internal energy above
  // kMinInternalEnergyFraction of the total. A pressure at the round-off level of the energy
  // (a near vacuum at extreme speed) is lost to cancellation: recomputed from the conserved
  // variables elsewhere it may come out negative and the sound speed NaN. 1e-12 leaves four
  // orders above round-off and is reached only beyond a Mach number of about 10^6.
  static constexpr double kMinInternalEnergyFraction = 1e-12;
  bool admissible(const State& q) const {
    if (!(q[0] > 0.0) || !std::isfinite(q[4])) return false;
    const double internal = q[4] - 0.5 * (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) / q[0];
    return internal > 0.0 && internal > kMinInternalEnergyFraction * q[4];
  }
};

using PrimitiveArray = std::array<double, 5>;  // rho, u, v, w, p

// One division per state: the face loops convert millions of them per residual.
inline PrimitiveArray to_primitive(const Gas& gas, const State& q) {
  const double inv_rho = 1.0 / q[0];
  const double u = q[1] * inv_rho, v = q[2] * inv_rho, w = q[3] * inv_rho;
  return {q[0], u, v, w, (gas.gamma - 1.0) * (q[4] - 0.5 * (q[1] * u + q[2] * v + q[3] * w))};
}
inline State to_conserved(const Gas& gas, const PrimitiveArray& w) {
  return {w[0], w[0] * w[1], w[0] * w[2], w[0] * w[3],
          w[4] / (gas.gamma - 1.0) + 0.5 * w[0] * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3])};
}

// The constants of a gas that the face loops use, divided out once: in a loop that stores
// doubles the compiler cannot keep gamma in a register (a store might change it), and would
// recompute 1 / (gamma - 1) at every face.
struct GasConstants {
  double gamma, gm1, inv_gm1, inv_2_g2m1;  // gamma, gamma - 1, 1 / (gamma - 1), 1 / (2 (gamma^2 - 1))
  explicit GasConstants(const Gas& gas)
      : gamma(gas.gamma),
        gm1(gas.gamma - 1.0),
        inv_gm1(1.0 / (gas.gamma - 1.0)),
        inv_2_g2m1(1.0 / (2.0 * (gas.gamma * gas.gamma - 1.0))) {}
  // Gas::admissible for primitive values (a finite velocity included), without its division.
  bool admissible(const PrimitiveArray& w) const {
    if (!(w[0] > 0.0) || !(w[4] > 0.0)) return false;
    const double u2 = w[1] * w[1] + w[2] * w[2] + w[3] * w[3];
    const double internal = w[4] * inv_gm1;
    return std::isfinite(u2) && internal > Gas::kMinInternalEnergyFraction * (internal + 0.5 * w[0] * u2);
  }
};

// The free stream at angle of attack alpha (body axes, capsule.md): V = |V| (cos a, 0, sin a).
struct FreeStream {
  double mach, alpha_deg;
  ReferenceVelocity reference_velocity;  // the speed that makes time nondimensional
  Gas gas;

  double speed() const { return reference_velocity == ReferenceVelocity::Sound ? mach : 1.0; }
  double pressure() const {
    return reference_velocity == ReferenceVelocity::Sound ? 1.0 / gas.gamma : 1.0 / (gas.gamma * mach * mach);
  }
  Vec3 velocity() const {
    const double a = alpha_deg * M_PI / 180.0;
    return speed() * Vec3(std::cos(a), 0.0, std::sin(a));
  }
  Primitive primitive() const { return {1.0, velocity(), pressure()}; }
  State state() const { return gas.conserved(primitive()); }
  double dynamic_pressure() const { return 0.5 * speed() * speed(); }
};

}  // namespace ft::flow
