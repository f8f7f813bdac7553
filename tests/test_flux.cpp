// Flux-vector splitting in ALE form (note eq. 3-5, 7): hand-checkable properties.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flow/flux.hpp"

using namespace ft::flow;

namespace {
const Gas kGas{1.4};

State sum(const State& a, const State& b) {
  State s;
  for (int k = 0; k < 5; ++k) s[k] = a[k] + b[k];
  return s;
}

void expect_near(const State& a, const State& b, double tol, const std::string& what) {
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(a[k], b[k], tol * (1.0 + std::abs(b[k]))) << what << ", component " << k;
}

// Random states from nearly still to Mach 6, random unit normals and face speeds.
struct Sample {
  State q;
  Vec3 n;
  double a_t;
};
std::vector<Sample> samples(int count) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.05, 2.0);
  std::vector<Sample> s;
  for (int i = 0; i < count; ++i) {
    const double rho = pos(rng), p = pos(rng);
    const double c = std::sqrt(1.4 * p / rho);
    const Vec3 vel = 6.0 * c * Vec3(u(rng), u(rng), u(rng)) / std::sqrt(3.0);
    const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
    s.push_back({kGas.conserved({rho, vel, p}), n, i % 3 == 0 ? 0.0 : 2.0 * c * u(rng)});
  }
  return s;
}
}  // namespace

TEST(Flux, SplitFluxesSumToTheFullAleFlux) {
  for (const auto& s : samples(500)) {
    const State full = ale_flux(kGas, s.q, s.n, s.a_t);
    expect_near(sum(van_leer_plus(kGas, s.q, s.n, s.a_t), van_leer_minus(kGas, s.q, s.n, s.a_t)), full, 1e-13,
                "van Leer");
    expect_near(sum(steger_warming_plus(kGas, s.q, s.n, s.a_t), steger_warming_minus(kGas, s.q, s.n, s.a_t)), full,
                1e-13, "Steger-Warming");
    expect_near(sum(van_leer_haenel_plus(kGas, s.q, s.n, s.a_t), van_leer_haenel_minus(kGas, s.q, s.n, s.a_t)), full,
                1e-13, "van Leer-Haenel");
  }
}

TEST(Flux, InterfaceFluxIsConsistentForEqualStates) {
  for (const auto& s : samples(200))
    for (auto scheme : {FluxScheme::VanLeer, FluxScheme::VanLeerHaenel, FluxScheme::StegerWarming})
      expect_near(split_flux(scheme, kGas, s.q, s.q, s.n, s.a_t), ale_flux(kGas, s.q, s.n, s.a_t), 1e-13,
                  "consistency");
}

TEST(Flux, SupersonicRelativeFlowIsFullyUpwind) {
  const Vec3 n(0, 0, 1);
  const State q = kGas.conserved({1.0, Vec3(0.3, 0.0, 2.0), 0.5});  // c = 0.837, w = 2
  for (double a_t : {0.0, 0.2}) {                                   // relative Mach (2 - a_t) / c > 1
    expect_near(van_leer_plus(kGas, q, n, a_t), ale_flux(kGas, q, n, a_t), 1e-15, "F+ = F");
    expect_near(van_leer_minus(kGas, q, n, a_t), {0, 0, 0, 0, 0}, 1e-15, "F- = 0");
    expect_near(steger_warming_minus(kGas, q, n, a_t), {0, 0, 0, 0, 0}, 1e-15, "SW F- = 0");
  }
  // A face moving faster than the flow turns the upwind direction round.
  const double a_t = 2.0 + 1.0;  // relative Mach -1 / c < -1
  expect_near(van_leer_plus(kGas, q, n, a_t), {0, 0, 0, 0, 0}, 1e-15, "moving face, F+ = 0");
}

// Haenel's energy flux is f+- H, so two sides of one total enthalpy H pass H times the mass
// flux: a uniform H is kept at every face, subsonic or not, at any pressure and velocity jump.
// van Leer's own energy flux does not (the negative control), and the mass and momentum fluxes
// of the two are the same.
TEST(Flux, HaenelEnergyFluxCarriesTheTotalEnthalpyOfTheMassFlux) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.2, 2.0);
  double van_leer_worst = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double h = 3.0 * pos(rng);  // the common total enthalpy
    auto side = [&] {                 // a state of total enthalpy h: |u|^2 / 2 < h, p from the rest
      const Vec3 vel = std::sqrt(2.0 * h) * 0.9 * Vec3(u(rng), u(rng), u(rng)) / std::sqrt(3.0);
      const double rho = pos(rng), p = (h - 0.5 * vel.squaredNorm()) * rho * (kGas.gamma - 1.0) / kGas.gamma;
      return kGas.conserved({rho, vel, p});
    };
    const State ql = side(), qr = side();
    const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
    const State f = split_flux(FluxScheme::VanLeerHaenel, kGas, ql, qr, n, 0.0);
    EXPECT_NEAR(f[4], h * f[0], 1e-13 * h * (std::abs(f[0]) + 1.0)) << "sample " << i;
    const State v = split_flux(FluxScheme::VanLeer, kGas, ql, qr, n, 0.0);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(f[k], v[k], 1e-14 * (1.0 + std::abs(v[k]))) << "component " << k;
    van_leer_worst = std::max(van_leer_worst, std::abs(v[4] - h * v[0]) / (h * (std::abs(v[0]) + 1.0)));
  }
  EXPECT_GT(van_leer_worst, 1e-3) << "van Leer's energy flux should not carry H exactly";
}

TEST(Flux, WallFluxCarriesPressureOnly) {
  // No flow through the face relative to its motion: the ALE flux is p (0, n, a_t).
  const Vec3 n = Vec3(1, 2, 2) / 3.0;
  const double a_t = 0.4;
  const Vec3 tangential = Vec3(2, -1, 0) / std::sqrt(5.0);
  const State q = kGas.conserved({0.8, a_t * n + 1.5 * tangential, 0.6});
  const State f = ale_flux(kGas, q, n, a_t);
  expect_near(f, {0, 0.6 * n.x(), 0.6 * n.y(), 0.6 * n.z(), 0.6 * a_t}, 1e-15, "wall flux");
}

TEST(Flux, VanLeerIsContinuousAtSonicPoints) {
  const Vec3 n(1, 0, 0);
  const double p = 1.0 / 1.4, c = 1.0;  // rho = 1
  for (double m : {-1.0, 1.0}) {
    const State lo = kGas.conserved({1.0, Vec3((m - 1e-9) * c, 0.2, 0), p});
    const State hi = kGas.conserved({1.0, Vec3((m + 1e-9) * c, 0.2, 0), p});
    expect_near(van_leer_plus(kGas, lo, n, 0), van_leer_plus(kGas, hi, n, 0), 1e-8, "F+ at sonic");
    expect_near(van_leer_minus(kGas, lo, n, 0), van_leer_minus(kGas, hi, n, 0), 1e-8, "F- at sonic");
  }
  // At rest: the mass flux splits into +-rho c / 4 and the pressure into halves.
  const State still = kGas.conserved({1.0, Vec3::Zero(), p});
  EXPECT_NEAR(van_leer_plus(kGas, still, n, 0)[0], 0.25, 1e-15);
  EXPECT_NEAR(van_leer_plus(kGas, still, n, 0)[1], 0.5 * p, 1e-15);
}

TEST(Flux, AleFormIsTheFixedFormInTheFacesFrame) {
  // Galilean check: moving the face with speed a_t along n, with the flow also shifted by a_t n,
  // gives the fixed-face mass flux of the unshifted flow (the splittings depend only on Ubar).
  const Vec3 n = Vec3(0, 1, 1).normalized();
  const State q0 = kGas.conserved({1.2, Vec3(0.4, 0.1, -0.3), 0.9});
  const double a_t = 0.7;
  const auto w0 = kGas.primitive(q0);
  const State q1 = kGas.conserved({w0.rho, w0.u + a_t * n, w0.p});
  EXPECT_NEAR(van_leer_plus(kGas, q1, n, a_t)[0], van_leer_plus(kGas, q0, n, 0)[0], 1e-14);
  EXPECT_NEAR(steger_warming_plus(kGas, q1, n, a_t)[0], steger_warming_plus(kGas, q0, n, 0)[0], 1e-14);
}

TEST(Flux, JacobianTimesChangeIsTheFluxDerivative) {
  const Gas gas;
  const State q = gas.conserved({1.3, Vec3(0.7, -0.2, 0.4), 0.9});
  const Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
  const State dq{0.11, -0.07, 0.05, 0.13, 0.21};
  const double a_t = 0.17, h = 1e-6;
  State qp = q, qm = q;
  for (int k = 0; k < 5; ++k) qp[k] += h * dq[k], qm[k] -= h * dq[k];
  const State fp = ale_flux(gas, qp, n, a_t), fm = ale_flux(gas, qm, n, a_t);
  const State jd = ale_flux_jacobian_times(gas, q, n, a_t, dq);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(jd[k], (fp[k] - fm[k]) / (2 * h), 1e-8) << "component " << k;
}

// A pressure at the round-off level of the energy is not a physical state: recomputed from the
// conserved variables it can come out negative and make the flux NaN (a near-vacuum cell beside
// the capsule's leeward shoulder did, with the note's face-wise minmod).
TEST(Flux, AStateWhosePressureIsLostToRoundOffIsNotAdmissible) {
  const Gas& gas = kGas;
  const Primitive w{0.0268, Vec3(0.96, -0.10, 0.12), 1e-4};
  State q = gas.conserved(w);
  EXPECT_TRUE(gas.admissible(q));
  const GasConstants constants(gas);
  EXPECT_TRUE(constants.admissible({w.rho, w.u.x(), w.u.y(), w.u.z(), w.p}));
  // The same density and momentum with the internal energy cut to 1e-14 of the total.
  const double kinetic = 0.5 * (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) / q[0];
  State thin = q;
  thin[4] = kinetic * (1 + 1e-14);
  EXPECT_GT(gas.pressure(thin), 0.0);  // positive, by round-off only
  EXPECT_FALSE(gas.admissible(thin));
  EXPECT_FALSE(constants.admissible({w.rho, w.u.x(), w.u.y(), w.u.z(), 1e-17}));
  EXPECT_FALSE(constants.admissible({w.rho, w.u.x(), std::nan(""), w.u.z(), w.p}));
  State with_nan = q;
  with_nan[2] = std::nan("");
  EXPECT_FALSE(gas.admissible(with_nan));
  EXPECT_FALSE(gas.admissible({-1.0, 0, 0, 0, 1.0}));
}
