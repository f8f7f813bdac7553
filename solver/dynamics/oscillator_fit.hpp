#pragma once
// A damped linear oscillator fitted to a pitch history, for the trim criterion "fit" and for the
// pitch derivatives of a free run (dynamics.damping 0) or a forced one.
//
// The angle, sampled at a uniform step h, is fitted by least squares with the second-order linear
// recurrence alpha_{k+1} = a1 alpha_k + a2 alpha_{k-1} + b: the exact sampling of
// I alpha'' + c_total alpha' + k (alpha - alpha_T) = 0 for any damping, oscillatory or not.
// Its fixed point alpha_T = b / (1 - a1 - a2) is the trim the motion is heading for, and the
// recurrence run forward from the last two samples is the swing still to come. When the motion
// holds one mode only (an over- or critically damped approach late on), a1 and a2 are not
// determined, but every least-squares solution has the same fixed point: the fit takes the
// minimum-norm one (SVD), which keeps it.
//
// The roots z of z^2 = a1 z + a2 give the mode: z = exp((-sigma +- i omega_d) h), decay rate sigma,
// damped frequency omega_d, and omega_n^2 = sigma^2 + omega_d^2. With the pitch equation
// I alpha'' = q S D (Cm_alpha (alpha - alpha_T) + Cm_omega omega) - c omega (dynamics/pitch.hpp):
//   Cm_alpha = -I omega_n^2 / (q S D),   Cm_omega = (c - 2 sigma I) / (q S D),
// and the pitch-damping sum Cm_q + Cm_alphadot = Cm_omega |V| / U_ref (its rate q D / V).
//
// The forced fit (a prescribed motion) regresses the moment itself: Cm = Cm_0 + Cm_alpha alpha +
// Cm_omega omega, the in-phase and out-of-phase parts of the moment over whole periods.
#include <Eigen/Dense>
#include <cmath>
#include <algorithm>
#include <complex>
#include <deque>
#include <utility>
#include <vector>

namespace ft::dynamics {

struct RecurrenceFit {
  bool ok = false;    // enough samples and a fixed point (no root at z = 1)
  double trim = NAN;  // alpha_T, in the samples' unit
  double a1 = NAN, a2 = NAN;
  double rms_misfit = NAN;              // of the one-step prediction, in the samples' unit
  std::complex<double> root{NAN, NAN};  // the dominant root (largest modulus; Im >= 0)
  double spectral_radius = NAN;
};

// alpha: samples at a uniform step (at least 8).
inline RecurrenceFit fit_recurrence(const std::vector<double>& alpha) {
  RecurrenceFit f;
  const int n = int(alpha.size());
  if (n < 8) return f;
  const double ref = alpha.back();  // centred on the last sample: the constant column is not swamped
  Eigen::MatrixXd a(n - 2, 3);
  Eigen::VectorXd y(n - 2);
  for (int k = 1; k + 1 < n; ++k) {
    a(k - 1, 0) = alpha[size_t(k)] - ref, a(k - 1, 1) = alpha[size_t(k - 1)] - ref, a(k - 1, 2) = 1.0;
    y(k - 1) = alpha[size_t(k + 1)] - ref;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(1e-10);
  const Eigen::Vector3d x = svd.solve(y);
  f.a1 = x(0), f.a2 = x(1);
  const double denominator = 1.0 - f.a1 - f.a2;
  f.rms_misfit = std::sqrt((a * x - y).squaredNorm() / double(n - 2));
  const std::complex<double> disc = std::sqrt(std::complex<double>(f.a1 * f.a1 + 4 * f.a2));
  const std::complex<double> z1 = 0.5 * (f.a1 + disc), z2 = 0.5 * (f.a1 - disc);
  f.root = std::abs(z1) >= std::abs(z2) ? z1 : z2;
  if (f.root.imag() < 0) f.root = std::conj(f.root);
  f.spectral_radius = std::abs(f.root);
  if (!(std::abs(denominator) > 1e-12)) return f;
  f.trim = ref + x(2) / denominator;
  f.ok = std::isfinite(f.trim);
  return f;
}

// The largest |alpha - alpha_T| the fitted recurrence reaches from the last two samples on
// (including the last): infinite for a motion that does not decay.
inline double predicted_swing(const RecurrenceFit& f, double last, double before_last) {
  if (!f.ok) return INFINITY;
  double e1 = last - f.trim, e0 = before_last - f.trim, worst = std::abs(e1);
  if (!(f.spectral_radius < 1)) return INFINITY;
  // Until the envelope has fallen a thousandfold below the current deviation (or 10^5 steps).
  const double floor = 1e-3 * std::max(std::abs(e1), std::abs(e0));
  for (int k = 0; k < 100000; ++k) {
    const double e2 = f.a1 * e1 + f.a2 * e0;
    worst = std::max(worst, std::abs(e2));
    e0 = e1, e1 = e2;
    if (std::max(std::abs(e1), std::abs(e0)) <= floor && std::pow(f.spectral_radius, k) < 1e-3) break;
  }
  return worst;
}

// The mode of a recurrence fitted at step h: decay rate sigma and damped frequency omega_d.
struct Mode {
  double sigma = NAN, omega_d = NAN, omega_n = NAN;
};
inline Mode mode_of(const RecurrenceFit& f, double h) {
  Mode m;
  if (!(f.spectral_radius > 0)) return m;
  m.sigma = -std::log(f.spectral_radius) / h;
  m.omega_d = std::arg(f.root) / h;
  m.omega_n = std::sqrt(m.sigma * m.sigma + m.omega_d * m.omega_d);
  return m;
}

struct MomentFit {
  bool ok = false;
  double cm0 = NAN, cm_alpha = NAN, cm_omega = NAN;  // per rad, per unit rate (U_ref / D)
  double rms_misfit = NAN;
};

// Cm = Cm_0 + Cm_alpha alpha + Cm_omega omega by least squares (alpha in rad).
inline MomentFit fit_moment(const std::vector<double>& alpha_rad, const std::vector<double>& omega,
                            const std::vector<double>& cm) {
  MomentFit f;
  const int n = int(std::min({alpha_rad.size(), omega.size(), cm.size()}));
  if (n < 8) return f;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd y(n);
  double mean_alpha = 0;
  for (int k = 0; k < n; ++k) mean_alpha += alpha_rad[size_t(k)] / n;
  for (int k = 0; k < n; ++k)
    a(k, 0) = 1.0, a(k, 1) = alpha_rad[size_t(k)] - mean_alpha, a(k, 2) = omega[size_t(k)], y(k) = cm[size_t(k)];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::Vector3d x = svd.solve(y);
  f.cm_alpha = x(1), f.cm_omega = x(2), f.cm0 = x(0) - x(1) * mean_alpha;
  f.rms_misfit = std::sqrt((a * x - y).squaredNorm() / n);
  f.ok = std::isfinite(f.cm_alpha) && std::isfinite(f.cm_omega);
  return f;
}

// Samples (t, v) at any steps onto a uniform grid of as many points over the same span (linear
// interpolation): the explicit scheme's global step varies from step to step.
inline std::vector<double> uniform_samples(const std::deque<std::pair<double, double>>& tv, double& step) {
  const size_t n = tv.size();
  std::vector<double> v(n);
  if (n < 2) return step = 0, v;
  const double t0 = tv.front().first, t1 = tv.back().first;
  step = (t1 - t0) / double(n - 1);
  size_t j = 0;
  for (size_t i = 0; i < n; ++i) {
    const double t = i + 1 == n ? t1 : t0 + step * double(i);
    while (j + 2 < n && tv[j + 1].first < t) ++j;
    const auto& [ta, va] = tv[j];
    const auto& [tb, vb] = tv[j + 1];
    v[i] = tb > ta ? va + (vb - va) * (t - ta) / (tb - ta) : vb;
  }
  return v;
}

// The trim criterion "fit" (dynamics.trim_criterion): the recurrence fitted to alpha over the
// last window_time; met once the swing it predicts from the last two samples is at most
// swing_deg about its fixed point and that fixed point has stayed within swing_deg / 2 over the
// last half window. The trim angle is then the fixed point: the angle the motion is heading for,
// known before the motion has got there.
class FittedTrim {
 public:
  FittedTrim(double window_time, double swing_deg) : window_(window_time), swing_tol_(swing_deg) {}

  bool add(double t, double alpha_deg) {
    alpha_.emplace_back(t, alpha_deg);
    while (alpha_.size() > 2 && t - alpha_[1].first >= window_) alpha_.pop_front();
    trim_ = swing_ = NAN;
    if (t - alpha_.front().first < window_ || alpha_.size() < 8) return false;
    double h = 0;
    const std::vector<double> a = uniform_samples(alpha_, h);
    const RecurrenceFit f = fit_recurrence(a);
    if (!f.ok) return false;
    trim_ = f.trim;
    swing_ = predicted_swing(f, a[a.size() - 1], a[a.size() - 2]);
    trims_.emplace_back(t, trim_);
    while (trims_.size() > 2 && t - trims_[1].first >= 0.5 * window_) trims_.pop_front();
    if (t - trims_.front().first < 0.5 * window_) return false;
    double lo = trims_.front().second, hi = lo;
    for (const auto& [ti, v] : trims_) lo = std::min(lo, v), hi = std::max(hi, v);
    return swing_ <= swing_tol_ && hi - lo <= 0.5 * swing_tol_;
  }
  double trim_deg() const { return trim_; }    // the last fit's fixed point (NaN before one)
  double swing_deg() const { return swing_; }  // the swing it predicts (NaN before one)

  // A checkpoint's samples: (t, alpha) then (t, fitted trim), flattened in pairs; and back.
  std::vector<double> samples() const {
    std::vector<double> v{double(alpha_.size())};
    for (const auto& [t, a] : alpha_) v.push_back(t), v.push_back(a);
    for (const auto& [t, a] : trims_) v.push_back(t), v.push_back(a);
    return v;
  }
  // false: not a FittedTrim's samples.
  bool restore(const std::vector<double>& v) {
    // The count is compared as a double before it is converted: a corrupt one (1e270, NaN) has
    // no size_t.
    if (v.empty() || (v.size() - 1) % 2 != 0 || !(v[0] >= 0) || !(2 * v[0] <= double(v.size() - 1)) ||
        v[0] != std::floor(v[0]))
      return false;
    alpha_.clear(), trims_.clear();
    const size_t n = size_t(v[0]);
    for (size_t i = 0; i < n; ++i) alpha_.emplace_back(v[1 + 2 * i], v[2 + 2 * i]);
    for (size_t i = 1 + 2 * n; i + 1 < v.size(); i += 2) trims_.emplace_back(v[i], v[i + 1]);
    if (!trims_.empty()) trim_ = trims_.back().second;
    return true;
  }

 private:
  double window_, swing_tol_;
  double trim_ = NAN, swing_ = NAN;
  std::deque<std::pair<double, double>> alpha_, trims_;
};

}  // namespace ft::dynamics
