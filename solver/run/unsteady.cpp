#include "unsteady.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "dynamics/pitch.hpp"
#include "flow/loads.hpp"
#include "motion/ale_geometry.hpp"
#include "motion/rigid_motion.hpp"
#include "motion/spring_analogy.hpp"
#include "time/runge_kutta.hpp"

namespace ft::run {

namespace {
constexpr double kDeg = M_PI / 180.0;
using clock = std::chrono::steady_clock;
double since(clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); }
}  // namespace

UnsteadyResult run_unsteady(flow::Residual& residual, mesh::TetMesh& m, std::vector<flow::State>& q,
                            const io::Case& c, const std::function<void(const UnsteadyRow&)>& row) {
  const auto t_start = clock::now();
  const auto& fs = residual.config().free_stream;
  const mesh::Vec3 cg = c.geometry.center_of_gravity;
  const bool free = c.dynamics.mode == "free";
  const bool rigid = c.dynamics.mesh_motion == "rigid";
  const dynamics::PitchParameters pitch{c.dynamics.inertia, c.dynamics.damping, fs.dynamic_pressure(),
                                        flow::kReferenceArea, 1.0};
  const double amplitude = c.dynamics.prescribed_amplitude_deg * kDeg, w = c.dynamics.prescribed_omega;
  const std::vector<mesh::Vec3> x0 = m.x;
  motion::SpringAnalogy springs(m, motion::spring_model_from_name(c.dynamics.spring_model), mesh::kBody,
                                c.dynamics.spring_iterations, c.dynamics.stiffness_interval);
  motion::AleGeometry ale(m);
  timestep::RungeKutta4 rk(residual);
  std::vector<double> p_wall, lambda(q.size()), dt(q.size());

  // Loads of state s on the mesh as it is: Cm (about the centre of gravity, invariant under the
  // pitch), CA and CN in the turned body axes.
  auto loads = [&](const std::vector<flow::State>& s, double theta) {
    residual.boundary_pressure(s, p_wall);
    flow::Loads l = flow::body_loads(m, p_wall, fs, cg);
    const mesh::Vec3 fb = motion::pitch_rotation(theta).transpose() * l.force;
    l.ca = fb.x() / (fs.dynamic_pressure() * flow::kReferenceArea);
    l.cn = fb.z() / (fs.dynamic_pressure() * flow::kReferenceArea);
    return l;
  };
  auto place = [&](double theta, std::vector<mesh::Vec3>& x) {
    if (rigid) {
      motion::pitch_all(x0, cg, theta, x);
    } else {
      springs.deform([&](const mesh::Vec3& p) -> mesh::Vec3 { return motion::pitched(p, cg, theta) - p; }, x);
    }
  };

  dynamics::PitchState s{0.0, free ? 0.0 : amplitude * w}, s0, stage;  // theta(0) = 0 in both modes
  double t = 0, omega_prev = 0, cm_prev = 0, motion_seconds = 0;
  flow::Loads l = loads(q, 0.0);
  rk.set_moving_mesh(&ale, [&](int k, double ck, const std::vector<flow::State>& q_in, std::vector<mesh::Vec3>& x) {
    const auto t0 = clock::now();
    if (k == 0) {
      s0 = s;
      omega_prev = s.omega;
      cm_prev = l.cm;
    } else if (free) {
      cm_prev = loads(q_in, stage.theta).cm;  // the moment of stage k-1
      omega_prev = stage.omega;
    }
    if (free) {
      stage = dynamics::pitch_stage(s0, ck, dt[0], cm_prev, omega_prev, pitch);
    } else {
      const double tk = t + ck * dt[0];
      stage = {amplitude * std::sin(w * tk), amplitude * w * std::cos(w * tk)};
    }
    place(stage.theta, x);
    motion_seconds += std::chrono::duration<double>(clock::now() - t0).count();
  });
  dynamics::TrimCriterion criterion(c.dynamics.trim_window, c.dynamics.trim_rate_tol, c.dynamics.trim_cm_tol);
  UnsteadyResult out;
  for (long n = 0; n < c.dynamics.max_steps; ++n) {
    timestep::time_steps(residual, q, c.flow.cfl, false, lambda, dt);
    rk.step(q, dt, n);
    s = stage;  // the last stage (c = 1) is the new level
    t += dt[0];
    for (mesh::Index k = 0; k < m.n_cells(); ++k)
      if (!(m.volume[k] > 0)) {
        std::ostringstream e;
        const auto& x = m.cell_centroid[k];
        e << "mesh motion inverted cell " << k << " at (" << x.x() << ", " << x.y() << ", " << x.z() << ") at alpha "
          << c.flow.alpha_deg + s.theta / kDeg << " deg, step " << n + 1;
        throw MeshInverted(e.str());
      }
    l = loads(q, s.theta);
    const bool met = free && criterion.add(t, l.cm);
    out.max_gcl_residual = std::max(out.max_gcl_residual, ale.gcl_residual());
    out.steps = n + 1;
    out.t = t;
    out.alpha_deg = c.flow.alpha_deg + s.theta / kDeg;
    out.cm = l.cm;
    const bool fields_now = c.dynamics.fields_every > 0 && (n + 1) % c.dynamics.fields_every == 0;
    if (row && (n % c.dynamics.history_every == 0 || met || fields_now))
      row({n + 1, t, out.alpha_deg, s.omega, l.cm, l.ca, l.cn, criterion.rate(), met, ale.gcl_residual()});
    if (met) {
      out.stopped_by = "criterion";
      break;
    }
  }
  if (out.stopped_by.empty()) out.stopped_by = "max_steps";
  out.wall_seconds = since(t_start);
  out.motion_seconds = motion_seconds;
  out.flow_seconds = out.wall_seconds - motion_seconds;
  return out;
}

}  // namespace ft::run
