#include "runge_kutta.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ft::timestep {

RungeKutta4::RungeKutta4(flow::Residual& residual)
    : residual_(residual),
      q0_(size_t(residual.mesh().n_cells())),
      r_(size_t(residual.mesh().n_cells())),
      r0_(size_t(residual.mesh().n_cells())) {}

void RungeKutta4::check(const std::vector<flow::State>& q, long iteration, int stage) const {
  const auto& m = residual_.mesh();
  const auto& gas = residual_.config().gas;
  mesh::Index bad = -1;
#pragma omp parallel for reduction(max : bad) schedule(static)
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const double p = gas.pressure(q[c]);
    if (!(q[c][0] > 0.0) || !(p > 0.0) || !std::isfinite(q[c][4])) bad = std::max(bad, c);
  }
  if (bad < 0) return;
  const auto& x = m.cell_centroid[bad];
  std::ostringstream s;
  s << "non-physical state in cell " << bad << " at (" << x.x() << ", " << x.y() << ", " << x.z()
    << "), iteration " << iteration << ", stage " << stage + 1 << ": density " << q[bad][0]
    << ", pressure " << gas.pressure(q[bad]);
  throw NonPhysicalState(s.str(), bad);
}

void RungeKutta4::step(std::vector<flow::State>& q, const std::vector<double>& dt, long iteration) {
  const auto& m = residual_.mesh();
  const mesh::Index nc = m.n_cells();
  q0_ = q;
  for (int k = 0; k < 4; ++k) {
    residual_.evaluate(q, {}, r_);
    if (k == 0) r0_ = r_;
    const double alpha = kStageCoefficients[k];
#pragma omp parallel for schedule(static)
    for (mesh::Index c = 0; c < nc; ++c) {
      const double s = alpha * dt[c] / m.volume[c];
      for (int v = 0; v < 5; ++v) q[c][v] = q0_[c][v] - s * r_[c][v];
    }
    try {
      check(q, iteration, k);
    } catch (...) {
      q = q0_;
      throw;
    }
  }
}

void time_steps(const flow::Residual& residual, const std::vector<flow::State>& q, double cfl,
                bool local, std::vector<double>& lambda, std::vector<double>& dt) {
  const auto& m = residual.mesh();
  residual.spectral_radius(q, {}, lambda);
  double dt_min = 1e300;
#pragma omp parallel for reduction(min : dt_min) schedule(static)
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    dt[c] = cfl * m.volume[c] / lambda[c];
    dt_min = std::min(dt_min, dt[c]);
  }
  if (!local) std::fill(dt.begin(), dt.end(), dt_min);
}

}  // namespace ft::timestep
