// Free-stream preservation on moving meshes (Thomas & Lombard's GCL test): a uniform Mach 4 stream
// on the capsule mesh, the wall replaced by far-field conditions, under
//   (a) whole-mesh rotation, theta(t) = 10 deg sin(omega t) about the centre of gravity;
//   (b) the body pitching the same way, the interior following by the note's spring analogy;
//   (c) a smooth non-rigid deformation of the interior (body and far field fixed).
// each with the note's explicit scheme and with dual time stepping (BDF2; steps ten times as
// long, a tenth as many, five pseudo-time iterations each).
// After `steps` global time steps the largest relative deviation from the free stream must be
// at most 1e-12; with the GCL treatment switched off (face speeds from the mean vertex velocity at
// the stage's geometry, volumes from the moved cells) it must deviate by at least 1e-6 (negative
// control). The discrete GCL itself (volume change minus swept volume, relative) is recorded at
// every stage (`freetrim verify gcl` reports it alone).
#include <cmath>
#include <functional>
#include <iostream>

#include "case_geometry.hpp"
#include "flow/residual.hpp"
#include "motion/ale_geometry.hpp"
#include "motion/rigid_motion.hpp"
#include "motion/spring_analogy.hpp"
#include "time/dual_time.hpp"
#include "time/runge_kutta.hpp"
#include "verification.hpp"

namespace ft::verify {

namespace {
constexpr double kAmplitude = 10.0 * M_PI / 180.0;

struct MovingRun {
  double max_rel_deviation = 0, max_gcl_residual = 0;
  std::vector<double> history_step, history_deviation;  // deviation against (explicit-length) step, sampled
};

// The largest relative deviation of any conserved variable from the free stream.
double deviation_from(const std::vector<flow::State>& q, const flow::State& ref) {
  double d = 0;
  for (const auto& c : q)
    for (int k = 0; k < 5; ++k) d = std::max(d, std::abs(c[k] - ref[k]) / std::max(1.0, std::abs(ref[k])));
  return d;
}

// Positions of every node at time t, for one kind of motion.
using Motion = std::function<void(double t, std::vector<mesh::Vec3>& x)>;

// The explicit scheme (steps of the CFL condition's dt) or dual time stepping (steps of
// kDualFactor dt, kDualIterations pseudo-time iterations each; steps / kDualFactor of them, so
// the motion covers the same time).
constexpr int kDualFactor = 10, kDualIterations = 5;

MovingRun run_moving(mesh::TetMesh m, const Motion& motion, bool gcl, bool dual, long steps, double dt_cfl) {
  flow::FlowConfig cfg;
  cfg.free_stream = {4.0, 15.0, ReferenceVelocity::FreeStream, cfg.gas};
  cfg.boundary = {flow::BoundaryKind::FarField, flow::BoundaryKind::FarField, flow::BoundaryKind::FarField};
  cfg.order = 2;
  flow::Residual residual(m, cfg);
  motion::AleGeometry ale(m, gcl);
  const flow::State ref = cfg.free_stream.state();
  std::vector<flow::State> q(size_t(m.n_cells()), ref);
  std::vector<double> dt(q.size(), dt_cfl);
  double t = 0;
  MovingRun out;
  const long every = std::max(1L, steps / 200);  // about 200 points of the deviation history
  auto record = [&](long step, bool always) {
    if (!always && step % every != 0 && step != steps) return;
    out.history_step.push_back(double(step));
    out.history_deviation.push_back(deviation_from(q, ref));
  };
  if (dual) {
    // inner_orders 16: every step takes all its iterations (a uniform flow starts converged)
    timestep::DualTime stepper(residual, ale, {kDualFactor * dt_cfl, 0.8, kDualIterations, 16.0});
    std::vector<mesh::Vec3> x;
    for (long s = 0; s < steps / kDualFactor; ++s) {
      t += kDualFactor * dt_cfl;
      motion(t, x);
      stepper.step(q, x, s);
      out.max_gcl_residual = std::max(out.max_gcl_residual, ale.gcl_residual());
      record((s + 1) * kDualFactor, true);  // a tenth as many steps: every one
    }
  } else {
    timestep::RungeKutta4 rk(residual);
    rk.set_moving_mesh(&ale, [&](int, double c, const std::vector<flow::State>&, std::vector<mesh::Vec3>& x) {
      motion(t + c * dt[0], x);
    });
    for (long s = 0; s < steps; ++s) {
      rk.step(q, dt, s);
      t += dt[0];
      out.max_gcl_residual = std::max(out.max_gcl_residual, ale.gcl_residual());
      record(s + 1, false);
    }
  }
  out.max_rel_deviation = deviation_from(q, ref);
  return out;
}
}  // namespace

nlohmann::ordered_json freestream_moving(const Options& opt, bool gcl_only) {
  const std::string level = opt.level.empty() ? "medium" : opt.level;
  const long steps = opt.steps > 0 ? opt.steps : 1000;
  const double threshold = 1e-12, control_threshold = 1e-6, gcl_threshold = 1e-13;
  const io::Case c = io::reference_capsule_case(level);
  const mesh::TetMesh m0 = mesh::TetMesh::build(meshgen::generate_mesh(c), "capsule " + level);
  const mesh::Vec3 cg = c.geometry.center_of_gravity;
  const std::string name = gcl_only ? "gcl" : "freestream-moving";
  std::cout << name << ": uniform Mach 4 stream, " << level << " capsule mesh (" << m0.n_cells()
            << " cells, wall replaced by far field), " << steps << " steps, order 2\n";
  // One period of the pitching in 1000 steps of the CFL condition's step (a shorter run sees part
  // of it, at the same mesh speeds).
  double dt = 0;
  {
    flow::FlowConfig cfg;
    cfg.free_stream = {4.0, 15.0, ReferenceVelocity::FreeStream, cfg.gas};
    flow::Residual r(m0, cfg);
    std::vector<flow::State> q(size_t(m0.n_cells()), cfg.free_stream.state());
    std::vector<double> lambda(q.size()), dts(q.size());
    timestep::time_steps(r, q, 0.8, false, lambda, dts);
    dt = dts[0];
  }
  const double omega = 2 * M_PI / (1000 * dt);
  const std::vector<mesh::Vec3> x0 = m0.x;
  auto theta = [&](double t) { return kAmplitude * std::sin(omega * t); };

  motion::SpringAnalogy springs(m0, motion::SpringModel::Note, mesh::kBody, 4, 0);
  const double r_body = 0.8, r_far = c.mesh.farfield_radius;
  std::vector<std::pair<std::string, Motion>> motions{
      {"whole-mesh rotation", [&](double t, std::vector<mesh::Vec3>& x) { motion::pitch_all(x0, cg, theta(t), x); }},
      {"spring deformation",
       [&](double t, std::vector<mesh::Vec3>& x) {
         const double th = theta(t);
         springs.deform([&](const mesh::Vec3& p) -> mesh::Vec3 { return motion::pitched(p, cg, th) - p; }, x);
       }},
      {"non-rigid interior", [&](double t, std::vector<mesh::Vec3>& x) {
         x.resize(x0.size());
         for (size_t i = 0; i < x0.size(); ++i) {
           const mesh::Vec3& p = x0[i];
           const double r = (p - cg).norm();
           const double w = std::clamp((r - r_body) / 1.0, 0.0, 1.0) * std::clamp((r_far - r) / 1.0, 0.0, 1.0);
           x[i] = p + 0.05 * w *
                          mesh::Vec3(std::sin(omega * t + 2 * p.y()), std::sin(2 * omega * t + 2 * p.z()),
                                     std::cos(omega * t + 2 * p.x()) - 1.0);
         }
       }}};
  nlohmann::ordered_json out{{"name", name},   {"level", level}, {"cells", m0.n_cells()},
                             {"steps", steps}, {"dt", dt},       {"threshold", threshold}};
  double worst = 0, worst_off = 1e300, worst_gcl = 0;
  for (const bool dual : {false, true}) {
    const std::string scheme = dual ? "dual time (BDF2)" : "explicit";
    for (auto& [label, motion] : motions) {
      const MovingRun on = run_moving(m0, motion, true, dual, steps, dt);
      worst = std::max(worst, on.max_rel_deviation);
      worst_gcl = std::max(worst_gcl, on.max_gcl_residual);
      nlohmann::ordered_json row{{"scheme", scheme},
                                 {"motion", label},
                                 {"max_rel_deviation", on.max_rel_deviation},
                                 {"max_gcl_residual", on.max_gcl_residual},
                                 {"history_step", on.history_step},
                                 {"history_deviation", on.history_deviation}};
      std::cout << "  " << scheme << ", " << label << ": max relative deviation " << on.max_rel_deviation
                << ", GCL residual " << on.max_gcl_residual;
      if (!gcl_only) {
        const MovingRun off = run_moving(m0, motion, false, dual, steps, dt);
        worst_off = std::min(worst_off, off.max_rel_deviation);
        row["max_rel_deviation_gcl_off"] = off.max_rel_deviation;
        row["history_deviation_gcl_off"] = off.history_deviation;
        std::cout << "; GCL off: " << off.max_rel_deviation;
      }
      std::cout << "\n" << std::flush;
      out["motions"].push_back(row);
    }
  }
  out["max_gcl_residual"] = worst_gcl;
  if (gcl_only) {
    out["gcl_threshold"] = gcl_threshold;
    out["criterion"] = "GCL residual <= " + criterion_number(gcl_threshold);
    out["measured"] = worst_gcl;
    out["passed"] = worst_gcl <= gcl_threshold;
    std::cout << "  " << (worst_gcl <= gcl_threshold ? "PASSED" : "FAILED") << ": GCL residual " << worst_gcl
              << " (threshold " << gcl_threshold << ")\n";
    return out;
  }
  out["max_rel_deviation"] = worst;
  out["max_rel_deviation_gcl_off"] = worst_off;
  out["control_threshold"] = control_threshold;
  out["criterion"] = "largest relative deviation <= " + criterion_number(threshold) +
                     "; with the GCL off (negative control) >= " + criterion_number(control_threshold) +
                     "; GCL residual <= " + criterion_number(gcl_threshold);
  out["measured"] = {worst, worst_off, worst_gcl};
  out["passed"] = worst <= threshold && worst_off >= control_threshold && worst_gcl <= gcl_threshold;
  std::cout << "  " << (out["passed"].get<bool>() ? "PASSED" : "FAILED") << ": " << worst << " (<= " << threshold
            << "); GCL off at least " << worst_off << " (>= " << control_threshold << "); GCL residual " << worst_gcl
            << " (<= " << gcl_threshold << ")\n";
  return out;
}

}  // namespace ft::verify
