// The damped-oscillator fits (dynamics/oscillator_fit.hpp) on motions whose trim, decay and
// frequency are known in closed form, and the trim solver's angle driver (run/trim_driver.hpp)
// on a model flow that answers an angle change with a lag.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>

#include "dynamics/oscillator_fit.hpp"
#include "dynamics/pitch_derivatives.hpp"
#include "io/case_file.hpp"
#include "run/trim_driver.hpp"
#include "run/unsteady.hpp"

using namespace ft;

namespace {
std::vector<double> sampled(const std::function<double(double)>& f, double t0, double h, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(f(t0 + h * k));
  return v;
}
}  // namespace

TEST(OscillatorFit, ADampedSineGivesItsTrimDecayFrequencyAndSwing) {
  const double h = 0.2, sigma = 0.1, w = 0.7;
  auto alpha = [&](double t) { return 20.0 + 3.0 * std::exp(-sigma * t) * std::cos(w * t + 0.3); };
  const auto a = sampled(alpha, 5.0, h, 50);
  const auto f = dynamics::fit_recurrence(a);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.trim, 20.0, 1e-9);
  const auto m = dynamics::mode_of(f, h);
  EXPECT_NEAR(m.sigma, sigma, 1e-8);
  EXPECT_NEAR(m.omega_d, w, 1e-8);
  // The swing still to come, against the motion itself sampled on from the last sample.
  double worst = 0;
  for (int k = 0; k < 2000; ++k) worst = std::max(worst, std::abs(alpha(5.0 + h * (49 + k)) - 20.0));
  EXPECT_NEAR(dynamics::predicted_swing(f, a[49], a[48]), worst, 1e-8);
}

TEST(OscillatorFit, AnApproachWithoutOvershootStillGivesItsTrim) {
  const double h = 0.2;
  // Critically damped, and a single exponential (whose recurrence coefficients are not determined).
  for (const auto& alpha :
       std::vector<std::function<double(double)>>{[](double t) { return 24.0 + (2.0 + 0.5 * t) * std::exp(-0.7 * t); },
                                                  [](double t) { return 24.0 + 2.0 * std::exp(-0.5 * t); }}) {
    const auto a = sampled(alpha, 3.0, h, 25);
    const auto f = dynamics::fit_recurrence(a);
    ASSERT_TRUE(f.ok);
    EXPECT_NEAR(f.trim, 24.0, 1e-7);
    EXPECT_LT(dynamics::predicted_swing(f, a[24], a[23]), std::abs(a[24] - 24.0) * (1 + 1e-6));
  }
}

TEST(OscillatorFit, AGrowingSwingHasNoEnd) {
  auto alpha = [](double t) { return 20.0 + std::exp(0.05 * t) * std::sin(0.7 * t); };
  const auto a = sampled(alpha, 0.0, 0.2, 60);
  const auto f = dynamics::fit_recurrence(a);
  EXPECT_GT(f.spectral_radius, 1.0);
  EXPECT_TRUE(std::isinf(dynamics::predicted_swing(f, a[59], a[58])));
}

TEST(OscillatorFit, TheMomentFitSplitsInPhaseAndOutOfPhaseParts) {
  std::vector<double> alpha, omega, cm;
  const double amp = 0.02, w = 0.3;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.1 * k, a = 0.4 + amp * std::sin(w * t), o = amp * w * std::cos(w * t);
    alpha.push_back(a), omega.push_back(o), cm.push_back(0.01 - 0.12 * (a - 0.4) - 0.3 * o);
  }
  const auto f = dynamics::fit_moment(alpha, omega, cm);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.cm_alpha, -0.12, 1e-10);
  EXPECT_NEAR(f.cm_omega, -0.3, 1e-9);
  EXPECT_NEAR(f.cm0, 0.01 + 0.12 * 0.4, 1e-10);
}

// The criterion on the pitch equation's own motion: met only once the predicted swing is small,
// with the exact trim; a restored copy decides as the original does.
TEST(FittedTrim, MetOnceTheSwingIsPredictedSmallAndItsTrimIsTheMotions) {
  const double h = 0.2, sigma = 0.15, w = 0.7, trim = 24.3;
  auto alpha = [&](double t) { return trim - 9.0 * std::exp(-sigma * t) * std::cos(w * t); };
  dynamics::FittedTrim a(5.0, 0.01), b(5.0, 0.01);
  long met_at = -1;
  for (long n = 1; n < 2000 && met_at < 0; ++n) {
    const double t = h * double(n);
    const bool m = a.add(t, alpha(t));
    if (n == 100) {
      ASSERT_TRUE(b.restore(a.samples()));
    } else if (n > 100) {
      EXPECT_EQ(b.add(t, alpha(t)), m) << n;
    }
    if (m) met_at = n;
  }
  ASSERT_GT(met_at, 0);
  EXPECT_NEAR(a.trim_deg(), trim, 1e-6);
  // The motion's own swing from there on is within the tolerance, and was not a step before the
  // predicted swing fell under it.
  double worst = 0;
  for (long k = met_at; k < met_at + 1000; ++k) worst = std::max(worst, std::abs(alpha(h * double(k)) - trim));
  EXPECT_LE(worst, 0.01);
  EXPECT_LE(a.swing_deg(), 0.01);
  EXPECT_FALSE(b.restore({3.0, 1.0}));
  // A corrupt count is refused before it is converted (1e270 and NaN have no size_t; 1.5 is not
  // a count); a count of zero with the trims alone is one.
  EXPECT_FALSE(b.restore({1e270, 1.0, 2.0}));
  EXPECT_FALSE(b.restore({NAN, 1.0, 2.0}));
  EXPECT_FALSE(b.restore({0.5, 1.0, 2.0}));
  EXPECT_TRUE(b.restore({0.0, 1.0, 2.0}));
}

// A model flow: the static Cm is linear in alpha with slope s about 23.5 deg; the flow's Cm
// relaxes towards it by 2 % per iteration, and the residual is the distance.
TEST(TrimDriver, DrivesALaggingFlowToItsTrimWithAWrongFirstSlope) {
  const double trim = 23.5, s = -0.13;
  for (const double first_slope : {-0.13 * 0.7, -0.13 * 1.5}) {
    run::TrimSettings set;
    set.slope_per_rad = first_slope;
    run::TrimDriver d(set);
    double alpha = 21.6, cm = 0;
    long it = 0;
    for (; it < 20000; ++it) {
      const double target = s * (alpha - trim) * M_PI / 180;
      cm += 0.02 * (target - cm);
      const double residual = std::abs(target - cm) + 1e-14;
      const bool done = residual < 1e-12;
      if (const auto next = d.after_iteration(it, alpha, cm, residual, done)) alpha = *next;
      if (done && d.converged()) break;
    }
    EXPECT_LT(it, 20000);
    EXPECT_NEAR(d.trim_deg(alpha, cm), trim, set.alpha_tol_deg) << first_slope;
    EXPECT_LT(d.slope_per_rad(), 0.0) << first_slope;
    EXPECT_LT(d.moves(), 12) << first_slope;
  }
}

// The pitch derivatives of a run (dynamics/pitch_derivatives.hpp) from histories whose
// derivatives are known: a free oscillator I alpha'' = q S D (Cm_alpha (alpha - alpha_T) +
// Cm_omega omega) in closed form, and a forced sine with the moment those derivatives give.
TEST(PitchDerivatives, AFreeAndAForcedHistoryGiveTheDerivativesTheyWereMadeWith) {
  const double cm_alpha = -0.12, cm_omega = -0.09, inertia = 1.3, qsd = 0.5 * M_PI / 4.0, trim = 23.6;
  const double sigma = -qsd * cm_omega / (2 * inertia), wn2 = -qsd * cm_alpha / inertia,
               wd = std::sqrt(wn2 - sigma * sigma);
  const double h = 0.4, deg = M_PI / 180.0;
  dynamics::MotionHistory free, forced;
  for (int k = 1; k <= 240; ++k) {
    const double t = h * k, e = std::exp(-sigma * t);
    const double theta = -e * std::cos(wd * t), rate = e * (sigma * std::cos(wd * t) + wd * std::sin(wd * t));  // [deg]
    free.t.push_back(t), free.alpha_deg.push_back(trim + theta), free.omega.push_back(rate * deg);
    free.cm.push_back(cm_alpha * theta * deg + cm_omega * rate * deg);
    const double w = 0.2, a = 0.7 * std::sin(w * t), adot = 0.7 * w * std::cos(w * t);
    forced.t.push_back(t), forced.alpha_deg.push_back(trim + a), forced.omega.push_back(adot * deg);
    forced.cm.push_back(cm_alpha * a * deg + cm_omega * adot * deg);
  }
  io::Case c = io::parse_case(R"({"flow": {"reference_velocity": "freestream"},
                                  "dynamics": {"mode": "free", "damping": 0, "inertia": 1.3}})",
                              "free.json");
  const auto f = dynamics::pitch_derivatives(free, run::pitch_run_from_case(c));
  ASSERT_TRUE(f["available"].get<bool>()) << f.dump();
  EXPECT_NEAR(f["cm_alpha_per_rad"].get<double>(), cm_alpha, 1e-6);
  EXPECT_NEAR(f["pitch_damping_sum"].get<double>(), cm_omega, 1e-6);
  EXPECT_NEAR(f["from_moment"]["pitch_damping_sum"].get<double>(), cm_omega, 1e-9);
  EXPECT_NEAR(f["reduced_frequency"].get<double>(), wd, 1e-9);
  EXPECT_TRUE(f["dynamically_stable"].get<bool>());
  c = io::parse_case(R"({"flow": {"reference_velocity": "freestream"},
                         "dynamics": {"mode": "prescribed", "prescribed_omega": 0.2, "prescribed_amplitude_deg": 0.7}})",
                     "forced.json");
  const auto p = dynamics::pitch_derivatives(forced, run::pitch_run_from_case(c));
  ASSERT_TRUE(p["available"].get<bool>()) << p.dump();
  EXPECT_NEAR(p["cm_alpha_per_rad"].get<double>(), cm_alpha, 1e-9);
  EXPECT_NEAR(p["pitch_damping_sum"].get<double>(), cm_omega, 1e-9);
  EXPECT_NEAR(p["half_swing_deg"].get<double>(), 0.7, 0.01);
  // A growing swing (negative damping) is dynamically unstable; too short a history gives none.
  for (size_t k = 0; k < forced.cm.size(); ++k)
    forced.cm[k] = cm_alpha * (forced.alpha_deg[k] - trim) * deg - cm_omega * forced.omega[k];
  EXPECT_FALSE(dynamics::pitch_derivatives(forced, run::pitch_run_from_case(c))["dynamically_stable"].get<bool>());
  forced.t.resize(10), forced.alpha_deg.resize(10), forced.omega.resize(10), forced.cm.resize(10);
  EXPECT_FALSE(dynamics::pitch_derivatives(forced, run::pitch_run_from_case(c))["available"].get<bool>());
}
