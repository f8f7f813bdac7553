#include "distributed_compare.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "case_geometry.hpp"
#include "ranks.hpp"
#include "base/seconds_since.hpp"
#include "run/steady.hpp"
#include "run/unsteady.hpp"
#include "time/runge_kutta.hpp"

namespace ft::app {

mesh::TetMesh shared_mesh(const io::Case& c, const std::string& name) {
  mesh::TetMesh m;
  nlohmann::ordered_json unused;
  if (ranks().root()) m = mesh::TetMesh::build(meshgen::generate_mesh(c), name);
  broadcast_mesh(m, unused);
  return m;
}

std::vector<flow::State> forming_shock_state(const mesh::TetMesh& m, const io::Case& c) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  flow::FlowConfig first = run::flow_config_from_case(c);
  first.order = 1;
  std::vector<flow::State> q(size_t(m.n_cells()), first.free_stream.state());
  flow::Residual residual(m, first);
  timestep::RungeKutta4 rk(residual);
  std::vector<double> lambda(q.size()), dt(q.size());
  for (long it = 0; it < 100; ++it) {
    timestep::time_steps(residual, q, 0.8, true, lambda, dt);
    rk.step(q, dt, it, true);
  }
  omp_set_num_threads(threads);
  return q;
}

Difference relative_difference(const std::vector<flow::State>& a, const std::vector<flow::State>& b) {
  double diff = 0, scale = 0, diff2 = 0, scale2 = 0;
  for (size_t k = 0; k < a.size(); ++k)
    for (int v = 0; v < 5; ++v) {
      const double d = b[k][v] - a[k][v];
      diff = std::max(diff, std::abs(d)), scale = std::max(scale, std::abs(a[k][v]));
      diff2 += d * d, scale2 += a[k][v] * a[k][v];
    }
  return {std::sqrt(diff2 / scale2), diff / scale};
}

CaseSolution solve_case(const mesh::TetMesh& m0, parallel::Distribution* d, const io::Case& c, bool motion) {
  const auto t0 = std::chrono::steady_clock::now();
  mesh::TetMesh m = m0;
  flow::Residual residual(m, run::flow_config_from_case(c));
  residual.set_distribution(d);
  std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
  CaseSolution s;
  const run::SteadyResult r = run::solve_steady(residual, q, c);
  s.cm = r.loads.cm, s.iterations = r.iterations, s.stopped_by = r.stopped_by, s.steady_seconds = r.seconds;
  if (motion) {
    const run::UnsteadyResult u = run::run_unsteady(residual, m, q, c, {});
    s.alpha_deg = u.alpha_deg, s.band_mean_deg = u.band_mean_deg, s.steps = u.steps, s.stopped_by = u.stopped_by;
    s.flow_seconds = u.flow_seconds, s.motion_seconds = u.motion_seconds;
  }
  s.seconds = base::seconds_since(t0);
  return s;
}

}  // namespace ft::app
