// Free-stream preservation on a fixed mesh: a uniform Mach 4 stream on the capsule mesh, with the
// wall replaced by far-field conditions, must stay uniform to round-off (max relative change
// below 1e-13 after 1000 steps) at any angle, with second-order reconstruction.
#include <cmath>
#include <iostream>

#include "case_geometry.hpp"
#include "flow/residual.hpp"
#include "time/runge_kutta.hpp"
#include "verification.hpp"

namespace ft::verify {

nlohmann::ordered_json freestream_fixed(const Options& opt) {
  const std::string level = opt.level.empty() ? "medium" : opt.level;
  const long steps = opt.steps > 0 ? opt.steps : 1000;
  const double threshold = 1e-13;
  const mesh::TetMesh m =
      mesh::TetMesh::build(meshgen::generate_mesh(io::reference_capsule_case(level)), "capsule " + level);
  std::cout << "free-stream preservation, fixed " << level << " capsule mesh (" << m.n_cells()
            << " cells, wall replaced by far field), " << steps << " steps, order 2\n";
  nlohmann::ordered_json out{{"name", "freestream-fixed"},
                             {"level", level},
                             {"cells", m.n_cells()},
                             {"steps", steps},
                             {"threshold", threshold}};
  double worst = 0;
  for (double alpha : {15.0, -67.0, 180.0}) {
    flow::FlowConfig cfg;
    cfg.free_stream = {4.0, alpha, ReferenceVelocity::FreeStream, cfg.gas};
    cfg.boundary = {flow::BoundaryKind::FarField, flow::BoundaryKind::FarField, flow::BoundaryKind::FarField};
    cfg.order = 2;
    flow::Residual res(m, cfg);
    const flow::State ref = cfg.free_stream.state();
    std::vector<flow::State> q(size_t(m.n_cells()), ref);
    timestep::RungeKutta4 rk(res);
    std::vector<double> lambda(q.size()), dt(q.size());
    timestep::time_steps(res, q, 0.8, false, lambda, dt);
    for (long it = 0; it < steps; ++it) rk.step(q, dt, it);
    double dev = 0;
    for (const auto& s : q)
      for (int k = 0; k < 5; ++k) dev = std::max(dev, std::abs(s[k] - ref[k]) / std::max(1.0, std::abs(ref[k])));
    std::cout << "  alpha " << alpha << " deg: max relative deviation " << dev << "\n";
    out["deviation_by_alpha"][std::to_string(int(alpha))] = dev;
    worst = std::max(worst, dev);
  }
  out["max_rel_deviation"] = worst;
  out["criterion"] = "largest relative deviation from the free stream < " + criterion_number(threshold);
  out["measured"] = worst;
  out["passed"] = worst < threshold;
  std::cout << "  " << (worst < threshold ? "PASSED" : "FAILED") << ": " << worst << " (threshold " << threshold
            << ")\n";
  return out;
}

}  // namespace ft::verify
