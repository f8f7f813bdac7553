// The flow solver's speed, measured and printed (not a timed test).
#include "bench.hpp"

#include <omp.h>

#include <chrono>
#include <iostream>

#include "case_geometry.hpp"
#include "flow/residual.hpp"
#include "time/runge_kutta.hpp"

namespace ft::app {

nlohmann::ordered_json run_bench(const std::string& level, int max_threads, int repeats) {
  const mesh::TetMesh m = mesh::TetMesh::build(meshgen::generate_mesh(meshgen::reference_capsule_case(level)),
                                               "capsule " + level);
  flow::FlowConfig cfg;
  cfg.free_stream = {4.0, 15.0, "freestream", cfg.gas};
  cfg.order = 1;
  flow::Residual residual(m, cfg);
  // A realistic state: 100 first-order iterations from the free stream (bow shock forming).
  std::vector<flow::State> q(size_t(m.n_cells()), cfg.free_stream.state()), r(q.size()), r1(q.size());
  std::vector<double> lambda(q.size()), dt(q.size());
  {
    timestep::RungeKutta4 rk(residual);
    for (long it = 0; it < 100; ++it) {
      timestep::time_steps(residual, q, 0.8, true, lambda, dt);
      rk.step(q, dt, it, true);
    }
  }
  residual.set_order(2);
  const double nc = m.n_cells();
  // Solver arrays per cell: q, r, the RK copies (q0, q_in, r0), dt, lambda, face fluxes, cell
  // and node primitive values.
  const double solver_bytes = double(q.size()) * sizeof(flow::State) * 5 + double(q.size()) * 16 +
                              double(m.n_faces()) * sizeof(flow::State) +
                              double(m.n_cells() + m.n_nodes()) * sizeof(flow::PrimitiveArray);
  nlohmann::ordered_json out{{"name", "bench"}, {"level", level}, {"cells", m.n_cells()},
                             {"faces", m.n_faces()}, {"order", 2}, {"flux", "van_leer"},
                             {"bytes_per_cell", (double(m.memory_bytes()) + solver_bytes) / nc}};
  std::cout << "benchmark: " << level << " capsule mesh, " << m.n_cells() << " cells, "
            << m.n_faces() << " faces, second order, van Leer\n";
  bool identical = true;
  long non_physical = 0;
  for (int threads = 1; threads <= max_threads; ++threads) {
    omp_set_num_threads(threads);
    residual.evaluate(q, {}, r);  // warm-up (also: this is the residual compared across threads)
    if (threads == 1) r1 = r;
    else identical = identical && r1 == r;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) residual.evaluate(q, {}, r);
    const auto t1 = std::chrono::steady_clock::now();
    // One full stage, as the stepper does it: residual, update, admissibility check.
    std::vector<flow::State> qs = q;
    timestep::time_steps(residual, q, 0.8, true, lambda, dt);
    const auto t2 = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) {
      residual.evaluate(q, {}, r);
#pragma omp parallel for schedule(static)
      for (mesh::Index cell = 0; cell < m.n_cells(); ++cell) {
        const double s = 0.25 * dt[cell] / m.volume[cell];
        for (int v = 0; v < 5; ++v) qs[cell][v] = q[cell][v] - s * r[cell][v];
      }
#pragma omp parallel for reduction(+ : non_physical) schedule(static)
      for (mesh::Index cell = 0; cell < m.n_cells(); ++cell)
        non_physical += !(qs[cell][0] > 0.0) || !(cfg.gas.pressure(qs[cell]) > 0.0);
    }
    const auto t3 = std::chrono::steady_clock::now();
    const double res_ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / repeats / nc;
    const double stage_ns = std::chrono::duration<double, std::nano>(t3 - t2).count() / repeats / nc;
    const std::string t = std::to_string(threads) + "t";
    out["ns_per_cell_residual_" + t] = res_ns;
    out["ns_per_cell_stage_" + t] = stage_ns;
    std::cout << "  " << threads << " thread(s): residual " << res_ns << " ns/cell, RK stage "
              << stage_ns << " ns/cell\n";
  }
  if (max_threads >= 2) {
    out["speedup_2t"] = out["ns_per_cell_stage_1t"].get<double>() / out["ns_per_cell_stage_2t"].get<double>();
    out["identical_across_threads"] = identical;
    std::cout << "  speed-up on 2 threads " << out["speedup_2t"].get<double>()
              << (identical ? ", residuals identical bit for bit" : ", residuals DIFFER") << "\n";
  }
  // The limiter's variants on the same state, at the most threads: the default (minmod face by
  // face, eqs. 10-12), Venkatakrishnan's face by face, and the note cases' (Venkatakrishnan's one
  // factor per cell, Residual::limit_cells, with the density fade 0.02), and the same with the
  // smooth switches and the local eps (Residual::limit_cells_smooth).
  struct Variant {
    const char* name;
    flow::Limiter limiter;
    bool cell;
    double fade;
    bool smooth;
  };
  const Variant variants[] = {{"minmod_face", flow::Limiter::Minmod, false, 0.0, false},
                              {"venkatakrishnan_face", flow::Limiter::Venkatakrishnan, false, 0.0, false},
                              {"venkatakrishnan_cell_fade", flow::Limiter::Venkatakrishnan, true, 0.02, false},
                              {"venkatakrishnan_cell_fade_smooth", flow::Limiter::Venkatakrishnan, true, 0.02, true}};
  std::cout << "  residual by limiter (" << max_threads << " thread(s)):";
  for (const Variant& v : variants) {
    flow::FlowConfig vc = cfg;
    vc.order = 2;
    vc.limiter = v.limiter;
    vc.cell_limiter = v.cell;
    vc.density_fade = v.fade;
    vc.smooth_limiter = vc.local_limiter_epsilon = v.smooth;
    flow::Residual rv(m, vc);
    rv.evaluate(q, {}, r);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) rv.evaluate(q, {}, r);
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / repeats / nc;
    out[std::string("ns_per_cell_residual_") + v.name] = ns;
    std::cout << " " << v.name << " " << ns << " ns/cell;";
  }
  std::cout << "\n";
  out["non_physical_updates"] = non_physical;
  std::cout << "  memory " << out["bytes_per_cell"].get<double>() << " bytes per cell; "
            << non_physical << " non-physical updates in the timed stages\n";
  return out;
}

}  // namespace ft::app
