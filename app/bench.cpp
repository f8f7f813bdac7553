// The flow solver's speed, measured and printed (not a timed test): the machine's memory
// bandwidth and arithmetic peak, each residual operator against the roofline they set (its
// streamed bytes and counted flops per cell), one four-stage stage, the LU-SGS solve and a whole
// dual-time step of the production case.
#include "bench.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <memory>

#include "base/seconds_since.hpp"
#include "case_geometry.hpp"
#include "flow/residual.hpp"
#include "io/case_file.hpp"
#include "motion/ale_geometry.hpp"
#include "motion/rigid_motion.hpp"
#include "run/steady.hpp"
#include "run/unsteady.hpp"
#include "time/dual_time.hpp"
#include "time/lu_sgs.hpp"
#include "time/runge_kutta.hpp"

namespace ft::app {

namespace {

using clock = std::chrono::steady_clock;
using base::seconds_since;

// STREAM's triad a = b + s c (McCalpin) on arrays far larger than the caches, best of five, in
// bytes per second with STREAM's count of 24 bytes an element (the write-allocate read of a not
// counted, as STREAM does not).
double triad_bandwidth(int threads) {
  const long n = 1L << 24;  // 3 x 128 MiB
  std::vector<double> a(static_cast<size_t>(n), 0.0), b(static_cast<size_t>(n), 1.0), c(static_cast<size_t>(n), 2.0);
  omp_set_num_threads(threads);
  double best = 1e30;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = clock::now();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
    best = std::min(best, seconds_since(t0));
  }
  if (a[n / 2] != 7.0) throw std::runtime_error("bench: the triad computed the wrong values");
  return 24.0 * double(n) / best;
}

// The arithmetic roof: independent multiply-add chains in double on each thread, compiled as the
// solver is (its kernels are scalar code), best of five, in floating-point operations per second
// (a multiplication and an addition two).
double arithmetic_peak(int threads) {
  constexpr int kChains = 16;
  const long n = 1L << 22;
  omp_set_num_threads(threads);
  double best = 1e30, sink = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = clock::now();
#pragma omp parallel reduction(+ : sink)
    {
      double x[kChains];
      for (int j = 0; j < kChains; ++j) x[j] = 1.0 + 1e-3 * j;
      const double a = 0.999999, b = 1e-7 * (1 + omp_get_thread_num());
      for (long i = 0; i < n; ++i)
        for (int j = 0; j < kChains; ++j) x[j] = x[j] * a + b;
      for (int j = 0; j < kChains; ++j) sink += x[j];
    }
    best = std::min(best, seconds_since(t0));
  }
  if (!std::isfinite(sink)) throw std::runtime_error("bench: the multiply-add chains overflowed");
  return threads * 2.0 * kChains * double(n) / best;
}

// The machine as the speed guard tells machines apart: processor model, cores, memory.
std::string machine_description() {
  std::string model = "unknown processor", line;
  std::ifstream cpu("/proc/cpuinfo");
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  long kib = 0;
  std::ifstream mem("/proc/meminfo");
  while (std::getline(mem, line))
    if (line.rfind("MemTotal:", 0) == 0) kib = std::atol(line.c_str() + 9);
  std::ostringstream out;
  out << model << ", " << omp_get_num_procs() << " cores, " << std::llround(double(kib) / (1024.0 * 1024.0)) << " GiB";
  return out.str();
}

double l1_norm(const std::vector<flow::State>& r) {
  double s = 0.0;
  for (const flow::State& x : r)
    for (double v : x) s += std::abs(v);
  return s;
}

}  // namespace

nlohmann::ordered_json run_bench(const std::string& level, int max_threads, int repeats, const std::string& case_path) {
  const io::Case production_case = io::load_case(case_path);
  mesh::TetMesh m = mesh::TetMesh::build(meshgen::generate_mesh(io::reference_capsule_case(level)), "capsule " + level);
  const double nc = m.n_cells();
  // The note's operator: van Leer, eqs. (8)-(12) with minmod face by face, second order.
  flow::FlowConfig note;
  note.free_stream = {4.0, 15.0, ReferenceVelocity::FreeStream, note.gas};
  note.order = 1;
  // The production operator: the flow keys of the case (the note cases': Venkatakrishnan's
  // limiter cell by cell, the density fade).
  flow::FlowConfig production = run::flow_config_from_case(production_case);
  production.order = 2;
  // A realistic state: 100 first-order iterations from the free stream (bow shock forming).
  std::vector<flow::State> q(size_t(m.n_cells()), note.free_stream.state()), r(q.size());
  std::vector<double> lambda(q.size()), dt(q.size());
  {
    flow::Residual first(m, note);
    timestep::RungeKutta4 rk(first);
    for (long it = 0; it < 100; ++it) {
      timestep::time_steps(first, q, 0.8, true, lambda, dt);
      rk.step(q, dt, it, true);
    }
  }
  note.order = 2;
  nlohmann::ordered_json out{{"name", "bench"},
                             {"level", level},
                             {"cells", m.n_cells()},
                             {"faces", m.n_faces()},
                             {"nodes", m.n_nodes()},
                             {"production_case", case_path},
                             {"machine", machine_description()}};
  std::cout << "benchmark: " << level << " capsule mesh, " << m.n_cells() << " cells, " << m.n_faces() << " faces, "
            << m.n_nodes() << " nodes; production operator: the flow keys of " << case_path
            << "\n  machine: " << out["machine"].get<std::string>() << "\n";

  // A machine figure on 1 .. max_threads threads, printed and kept under key_<N>t (in units of 1e9).
  auto per_thread = [&](const char* what, const char* key, const char* unit, double (*measure)(int)) {
    std::vector<double> value(size_t(max_threads) + 1);
    std::cout << "  " << what << ":";
    for (int t = 1; t <= max_threads; ++t) {
      value[t] = measure(t);
      out[std::string(key) + "_" + std::to_string(t) + "t"] = value[t] / 1e9;
      std::cout << " " << t << " thread(s) " << std::fixed << std::setprecision(1) << value[t] / 1e9 << " " << unit
                << ";";
    }
    std::cout << "\n";
    return value;
  };
  const std::vector<double> bandwidth =
      per_thread("memory bandwidth (STREAM triad, 3 x 128 MiB)", "triad_gb_per_s", "GB/s", triad_bandwidth);
  const std::vector<double> peak =
      per_thread("arithmetic peak (multiply-add chains, as compiled)", "peak_gflop_per_s", "GFLOP/s", arithmetic_peak);

  // Residual operators: the time of one evaluation, on 1 .. max_threads threads, against the
  // roofline: the time the bytes it streams take at the triad's bandwidth, and its flops as a
  // fraction of the arithmetic peak. The operators are timed in turn, one evaluation each, and
  // each figure is the median of its evaluations: a change of this machine's speed while the
  // bench runs (other jobs, another guest on the host) then slows all operators alike and a
  // passing spike not at all, so that their ratios hold on a busy machine.
  struct Operator {
    const char* name;
    flow::FlowConfig config;
  };
  flow::FlowConfig venkat_face = note;
  venkat_face.limiter = flow::Limiter::Venkatakrishnan;
  flow::FlowConfig smooth = production;
  smooth.smooth_limiter = smooth.local_limiter_epsilon = true;
  const Operator operators[] = {
      {"note", note}, {"venkatakrishnan_face", venkat_face}, {"production", production}, {"production_smooth", smooth}};
  constexpr size_t kOperators = std::size(operators);
  std::vector<std::unique_ptr<flow::Residual>> residuals;
  for (const Operator& op : operators) residuals.push_back(std::make_unique<flow::Residual>(m, op.config));
  // median_ns[o][t]: the median evaluation of operator o on t threads, in ns per cell.
  std::vector<std::vector<double>> median_ns(kOperators, std::vector<double>(size_t(max_threads) + 1));
  std::vector<std::vector<flow::State>> r_one_thread(kOperators);
  bool identical = true;
  std::vector<std::vector<double>> samples(kOperators, std::vector<double>(size_t(repeats)));
  for (int t = 1; t <= max_threads; ++t) {
    omp_set_num_threads(t);
    for (size_t o = 0; o < kOperators; ++o) {
      residuals[o]->evaluate(q, {}, r);  // warm-up, and the residual compared across thread counts
      if (t == 1)
        r_one_thread[o] = r;
      else
        identical = identical && r_one_thread[o] == r;
    }
    for (int i = 0; i < repeats; ++i)
      for (size_t o = 0; o < kOperators; ++o) {
        const auto t0 = clock::now();
        residuals[o]->evaluate(q, {}, r);
        samples[o][size_t(i)] = seconds_since(t0) * 1e9 / nc;
      }
    for (size_t o = 0; o < kOperators; ++o) {
      std::vector<double>& x = samples[o];
      std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
      median_ns[o][size_t(t)] = x[x.size() / 2];
    }
  }
  std::cout << "  residual         threads  ns/cell  bytes/cell  bound ns/cell  of bound  flops/cell  GFLOP/s  of peak "
               " speed-up  |R|_1\n";
  for (size_t o = 0; o < kOperators; ++o) {
    const Operator& op = operators[o];
    flow::Residual& residual = *residuals[o];
    const double bytes = residual.streamed_bytes() / nc;
    const flow::Residual::OperationCount count = residual.operation_count(q);
    const double flops = count.flops / nc;  // (NaN: not counted)
    const double ns1 = median_ns[o][1];
    for (int t = 1; t <= max_threads; ++t) {
      const double x = median_ns[o][size_t(t)];
      const double bound = bytes / bandwidth[t] * 1e9;
      const std::string key = std::string(op.name) + "_" + std::to_string(t) + "t";
      out["ns_per_cell_residual_" + key] = x;
      out["bound_ns_per_cell_" + key] = bound;
      std::printf("  %-20s %d %10.1f %10.0f %12.1f %9.2f %11.0f %8.2f %8.2f %9.2f  %.17g\n", t == 1 ? op.name : "", t,
                  x, bytes, bound, bound / x, flops, flops / x, flops / x * 1e9 / peak[t], ns1 / x,
                  l1_norm(r_one_thread[o]));
    }
    out["bytes_per_cell_residual_" + std::string(op.name)] = bytes;
    if (std::isfinite(flops)) out["flops_per_cell_residual_" + std::string(op.name)] = flops;
    if (op.config.scheme != flow::FluxScheme::StegerWarming)
      out["van_leer_sides_" + std::string(op.name)] = {
          {"subsonic", count.subsonic_sides}, {"supersonic", count.supersonic_sides}, {"zero", count.zero_sides}};
    if (max_threads >= 2) out["speedup_2t_" + std::string(op.name)] = ns1 / median_ns[o][2];
  }
  out["identical_across_threads"] = identical;
  std::cout << (identical ? "  residuals identical bit for bit across thread counts\n"
                          : "  residuals DIFFER across thread counts\n");

  // One four-stage stage of the note's operator, as the stepper does it: residual, update,
  // admissibility check.
  {
    flow::Residual residual(m, note);
    std::vector<flow::State> qs = q;
    long non_physical = 0;
    timestep::time_steps(residual, q, 0.8, true, lambda, dt);
    std::cout << "  four-stage stage (note):";
    for (int t = 1; t <= max_threads; ++t) {
      omp_set_num_threads(t);
      const auto t0 = clock::now();
      for (int i = 0; i < repeats; ++i) {
        residual.evaluate(q, {}, r);
#pragma omp parallel for schedule(static)
        for (mesh::Index cell = 0; cell < m.n_cells(); ++cell) {
          const double s = 0.25 * dt[cell] / m.volume[cell];
          for (int v = 0; v < 5; ++v) qs[cell][v] = q[cell][v] - s * r[cell][v];
        }
#pragma omp parallel for reduction(+ : non_physical) schedule(static)
        for (mesh::Index cell = 0; cell < m.n_cells(); ++cell)
          non_physical += !(qs[cell][0] > 0.0) || !(note.gas.pressure(qs[cell]) > 0.0);
      }
      const double ns = seconds_since(t0) * 1e9 / repeats / nc;
      out["ns_per_cell_stage_" + std::to_string(t) + "t"] = ns;
      if (t == 2) out["speedup_2t"] = out["ns_per_cell_stage_1t"].get<double>() / ns;
      std::cout << " " << t << " thread(s) " << std::setprecision(1) << ns << " ns/cell;";
    }
    out["non_physical_updates"] = non_physical;
    std::cout << " " << non_physical << " non-physical updates in the timed stages\n";
  }

  // The LU-SGS solve of one pseudo-time iteration (time/lu_sgs.hpp) on the production residual:
  // its face and cell passes use the threads; its sweeps are serial in one block, and with as many
  // blocks as threads they run on all of them.
  flow::Residual lu_residual(m, production);
  lu_residual.evaluate(q, {}, r);
  const double cfl = run::dual_time_options(production_case).cfl;
  std::vector<int> block_counts{1};
  if (max_threads > 1) block_counts.push_back(max_threads);
  for (int blocks : block_counts) {
    timestep::LuSgs lu(lu_residual, blocks);
    std::vector<flow::State> dq(q.size());
    std::cout << "  LU-SGS solve (production, CFL " << std::setprecision(0) << cfl << ", " << blocks << " block(s)):";
    for (int t = 1; t <= max_threads; ++t) {
      omp_set_num_threads(t);
      const int n = std::max(1, repeats / 4);
      lu.solve(q, r, {}, m.volume, 0.0, cfl, dq);  // warm-up
      const auto t0 = clock::now();
      for (int i = 0; i < n; ++i) lu.solve(q, r, {}, m.volume, 0.0, cfl, dq);
      const double ns = seconds_since(t0) * 1e9 / n / nc;
      out["ns_per_cell_lu_sgs_" + std::to_string(blocks) + "b_" + std::to_string(t) + "t"] = ns;
      std::cout << " " << t << " thread(s) " << std::setprecision(1) << ns << " ns/cell;";
    }
    std::cout << "\n";
  }

  // Whole dual-time steps of the production case on the most threads: the body turned on by
  // 0.05 deg a step, the springs, the ALE geometry, the case's pseudo-time iterations; with the
  // case's LU-SGS blocks and with one block per thread.
  std::vector<int> step_blocks{production_case.dynamics.lu_sgs_blocks};
  if (max_threads != step_blocks[0]) step_blocks.push_back(max_threads);
  const std::vector<mesh::Vec3> x_start = m.x;
  for (int blocks : step_blocks) {
    omp_set_num_threads(max_threads);
    m.x = x_start;
    m.update_geometry();
    flow::Residual residual(m, production);
    motion::SpringAnalogy springs = run::spring_analogy(m, production_case);
    motion::AleGeometry ale(m);
    timestep::DualTimeOptions options = run::dual_time_options(production_case);
    options.lu_sgs_blocks = blocks;
    timestep::DualTime dual(residual, ale, options);
    const mesh::Vec3 cg = production_case.geometry.center_of_gravity;
    std::vector<flow::State> qd = q;
    std::vector<mesh::Vec3> x;
    const int steps = 3;
    double spring_seconds = 0.0;
    long iterations = 0;
    const auto t0 = clock::now();
    for (int n = 0; n < steps; ++n) {
      const double theta = 0.05 * (n + 1) * M_PI / 180.0;
      const auto ts = clock::now();
      residual.set_body_rotation(motion::pitch_rotation(theta));
      springs.deform([&](const mesh::Vec3& p) -> mesh::Vec3 { return motion::pitched(p, cg, theta) - p; }, x);
      spring_seconds += seconds_since(ts);
      iterations += dual.step(qd, x, n);
    }
    const double step = seconds_since(t0) / steps;
    const std::string key = "dual_time_step_" + std::to_string(blocks) + "b";
    out["seconds_per_" + key] = step;
    out["spring_seconds_per_" + key] = spring_seconds / steps;
    out["geometry_seconds_per_" + key] = dual.geometry_seconds() / steps;
    out["inner_iterations_per_" + key] = double(iterations) / steps;
    std::cout << "  dual-time step (production, " << max_threads << " thread(s), " << blocks
              << " LU-SGS block(s)): " << std::setprecision(3) << step << " s (" << double(iterations) / steps
              << " pseudo-time iterations; springs " << spring_seconds / steps << " s, ALE geometry "
              << dual.geometry_seconds() / steps << " s)\n";
  }

  // Memory: the mesh and the solver's arrays per cell (q, r, the four-stage copies q0, q_in, r0,
  // dt, lambda, face fluxes, cell and node primitive values).
  const double solver_bytes = nc * sizeof(flow::State) * 5 + nc * 16 + double(m.n_faces()) * sizeof(flow::State) +
                              double(m.n_cells() + m.n_nodes()) * sizeof(flow::PrimitiveArray);
  out["bytes_per_cell"] = (double(m.memory_bytes()) + solver_bytes) / nc;
  std::cout << "  memory " << std::setprecision(1) << out["bytes_per_cell"].get<double>() << " bytes per cell\n";
  std::cout << std::defaultfloat << std::setprecision(6);
  return out;
}

}  // namespace ft::app
