// Mesh motion: the pitch convention, swept volumes and the discrete geometric conservation law,
// free-stream preservation on moving meshes (with the GCL switched off as negative control), and
// the spring analogy.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <random>

#include "flow/residual.hpp"
#include "mesh/box_mesh.hpp"
#include "mesh/quality.hpp"
#include "motion/ale_geometry.hpp"
#include "motion/rigid_motion.hpp"
#include "motion/spring_analogy.hpp"
#include "time/dual_time.hpp"
#include "time/lu_sgs.hpp"
#include "time/runge_kutta.hpp"
#include "dynamics/limit_cycle.hpp"
#include "dynamics/pitch.hpp"

using namespace ft;
using mesh::Vec3;

namespace {
mesh::TetMesh box(int n, double perturbation, bool body_at_x0 = false) {
  mesh::BoxMeshSpec s;
  s.nx = s.ny = s.nz = n;
  s.perturbation = perturbation;
  if (body_at_x0) s.tag = [](const Vec3& c) { return c.x() < 1e-12 ? int32_t(mesh::kBody) : int32_t(mesh::kFarField); };
  return mesh::TetMesh::build(mesh::box_mesh(s), "box");
}

// A smooth non-rigid motion of the interior that vanishes on the box's faces.
Vec3 wobble(const Vec3& x, double t) {
  const double b = std::sin(M_PI * x.x()) * std::sin(M_PI * x.y()) * std::sin(M_PI * x.z());
  return x + 0.04 * b * Vec3(std::sin(2 * t + x.y()), std::cos(3 * t + x.z()), std::sin(t + 2 * x.x()));
}
}  // namespace

TEST(Motion, PitchRaisesTheAngleOfAttack) {
  // The free stream at alpha_0 seen from the body pitched by theta is at alpha_0 + theta.
  const double a0 = 0.2, theta = 0.15;
  const Vec3 v(std::cos(a0), 0, std::sin(a0));
  const Vec3 seen = motion::pitch_rotation(theta).transpose() * v;
  EXPECT_NEAR(std::atan2(seen.z(), seen.x()), a0 + theta, 1e-15);
}

TEST(Motion, SweptVolumeOfATranslationAndTheGclOfAnyMotion) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0.1, 0.2, 0.7);
  EXPECT_NEAR(motion::swept_volume(a, b, c, a + d, b + d, c + d), 0.5 * 0.7, 1e-15);
  // Random smooth deformation of a perturbed box: each cell's volume change is the sum of its
  // faces' swept volumes, to round-off.
  mesh::TetMesh m = box(5, 0.3);
  motion::AleGeometry ale(m);
  const std::vector<Vec3> x0 = m.x;
  std::vector<Vec3> x(x0.size());
  for (int step = 0; step < 5; ++step) {
    ale.begin_step();
    for (double stage : {0.25, 1.0 / 3.0, 0.5, 1.0}) {
      for (size_t i = 0; i < x.size(); ++i) x[i] = wobble(x0[i], 0.3 * (step + stage));
      ale.to_stage(x, stage, 0.3);
      EXPECT_LT(ale.gcl_residual(), 1e-13) << "step " << step << " stage " << stage;
    }
  }
}

namespace {
// Largest relative deviation of q from the uniform state qinf.
double max_deviation(const std::vector<flow::State>& q, const flow::State& qinf) {
  double worst = 0;
  for (const auto& c : q)
    for (int k = 0; k < 5; ++k) worst = std::max(worst, std::abs(c[k] - qinf[k]) / std::max(1.0, std::abs(qinf[k])));
  return worst;
}

// A Mach 4 stream at 10 deg, second order, far field all round.
flow::FlowConfig uniform_stream() {
  flow::FlowConfig cfg;
  cfg.free_stream = {4.0, 10.0, ReferenceVelocity::FreeStream, cfg.gas};
  cfg.order = 2;
  cfg.boundary = {flow::BoundaryKind::FarField, flow::BoundaryKind::FarField, flow::BoundaryKind::FarField};
  return cfg;
}

// Max relative deviation from the free stream after `steps` RK steps on the moving box.
double freestream_deviation(bool gcl, int steps) {
  mesh::TetMesh m = box(5, 0.3);
  const flow::FlowConfig cfg = uniform_stream();
  flow::Residual residual(m, cfg);
  motion::AleGeometry ale(m, gcl);
  timestep::RungeKutta4 rk(residual);
  const std::vector<Vec3> x0 = m.x;
  double t = 0;
  const double dt = 0.02;
  rk.set_moving_mesh(&ale, [&](int, double c, const std::vector<flow::State>&, std::vector<Vec3>& x) {
    x.resize(x0.size());
    for (size_t i = 0; i < x.size(); ++i) x[i] = wobble(x0[i], 5 * (t + c * dt));
  });
  const flow::State qinf = cfg.free_stream.state();
  std::vector<flow::State> q(size_t(m.n_cells()), qinf);
  std::vector<double> dts(q.size(), dt);
  for (int s = 0; s < steps; ++s, t += dt) rk.step(q, dts, s);
  return max_deviation(q, qinf);
}
}  // namespace

TEST(Motion, FreeStreamStaysUniformOnADeformingMeshOnlyWithTheGcl) {
  EXPECT_LT(freestream_deviation(true, 100), 1e-13);
  EXPECT_GT(freestream_deviation(false, 100), 1e-6);  // negative control
}

namespace {
// The same with dual time stepping (BDF2): 30 steps of 0.1, 3 pseudo-time iterations each.
double freestream_deviation_dual(bool gcl, timestep::InnerSolver solver = timestep::InnerSolver::RungeKutta) {
  mesh::TetMesh m = box(5, 0.3);
  const flow::FlowConfig cfg = uniform_stream();
  flow::Residual residual(m, cfg);
  motion::AleGeometry ale(m, gcl);
  timestep::DualTime dual(residual, ale,
                          {0.1, solver == timestep::InnerSolver::LuSgs ? 100.0 : 0.8, 3, 16.0, true, solver});
  const std::vector<Vec3> x0 = m.x;
  const flow::State qinf = cfg.free_stream.state();
  std::vector<flow::State> q(size_t(m.n_cells()), qinf);
  std::vector<Vec3> x(x0.size());
  double worst_gcl = 0;
  for (int s = 1; s <= 30; ++s) {
    for (size_t i = 0; i < x.size(); ++i) x[i] = wobble(x0[i], 5 * 0.1 * s);
    EXPECT_EQ(dual.step(q, x, s), 3);
    EXPECT_EQ(ale.bdf2_step(), s > 1);  // the first step is backward Euler
    worst_gcl = std::max(worst_gcl, ale.gcl_residual());
  }
  if (gcl) {
    EXPECT_LT(worst_gcl, 1e-13);
  }
  return max_deviation(q, qinf);
}
}  // namespace

TEST(Motion, DualTimeKeepsTheFreeStreamOnADeformingMeshOnlyWithTheGcl) {
  EXPECT_LT(freestream_deviation_dual(true), 1e-13);
  EXPECT_GT(freestream_deviation_dual(false), 1e-6);  // negative control
  EXPECT_LT(freestream_deviation_dual(true, timestep::InnerSolver::LuSgs), 1e-13);
  EXPECT_GT(freestream_deviation_dual(false, timestep::InnerSolver::LuSgs), 1e-6);
}

// A smooth density disturbance convected by the Mach 4 stream on a deforming box: one dual-time
// step of 0.1 with 10 pseudo-time iterations. LU-SGS at CFL 100 brings the unsteady residual down
// more than 2.5 orders (3.1), two orders further than the four-stage scheme at CFL 0.8 (0.6).
// A NaN in one cell's residual spreads through both sweeps to the cells before it; the error
// names the cell where it began, not the lowest one it reached.
TEST(Motion, LuSgsNamesTheCellWhereANonFiniteResidualBegan) {
  const mesh::TetMesh m = box(4, 0.0);
  flow::Residual residual(m, uniform_stream());
  timestep::LuSgs lu(residual);
  std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
  std::vector<flow::State> r(q.size(), flow::State{}), dq(q.size());
  const mesh::Index origin = m.n_cells() / 2;
  r[origin][0] = NAN;
  lu.solve(q, r, {}, m.volume, 0.0, 10.0, dq);
  ASSERT_FALSE(std::isfinite(dq[0][0]));  // it reached cell 0
  try {
    lu.apply(q, dq, 0, nullptr);
    FAIL() << "no error";
  } catch (const timestep::NonPhysicalState& e) {
    EXPECT_EQ(e.cell, origin);
    EXPECT_NE(std::string(e.what()).find("cell " + std::to_string(origin) + " at"), std::string::npos) << e.what();
  }
  r[origin][0] = 0.0;  // negative control: all finite, no error
  lu.solve(q, r, {}, m.volume, 0.0, 10.0, dq);
  EXPECT_NO_THROW(lu.apply(q, dq, 0, nullptr));
}

TEST(Motion, LuSgsConvergesTheDualTimeIterations) {
  auto drop = [](timestep::InnerSolver solver, double cfl, int threads, std::vector<flow::State>& q, int blocks = 1) {
    mesh::TetMesh m = box(6, 0.3);
    flow::FlowConfig cfg = uniform_stream();
    cfg.limiter = flow::Limiter::Venkatakrishnan;
    flow::Residual residual(m, cfg);
    motion::AleGeometry ale(m);
    timestep::DualTime dual(residual, ale, {0.1, cfl, 10, 16.0, false, solver, blocks});
    q.resize(size_t(m.n_cells()));
    for (mesh::Index c = 0; c < m.n_cells(); ++c) {
      flow::Primitive w = cfg.free_stream.primitive();
      const Vec3& x = m.cell_centroid[c];
      w.rho *= 1.0 + 0.2 * std::sin(M_PI * x.x()) * std::sin(M_PI * x.y()) * std::sin(M_PI * x.z());
      q[c] = cfg.gas.conserved(w);
    }
    std::vector<Vec3> x(m.x.size());
    for (size_t i = 0; i < x.size(); ++i) x[i] = wobble(m.x[i], 0.5);
    omp_set_num_threads(threads);
    EXPECT_EQ(dual.step(q, x, 0), 10);
    omp_set_num_threads(2);
    return std::log10(dual.first_residual() / dual.last_residual());
  };
  std::vector<flow::State> q1, q2, q_rk;
  const double lu = drop(timestep::InnerSolver::LuSgs, 100.0, 1, q1);
  const double rk = drop(timestep::InnerSolver::RungeKutta, 0.8, 2, q_rk);
  EXPECT_GT(lu, 2.5) << "LU-SGS " << lu << " orders, RK4 " << rk;
  EXPECT_GT(lu, rk + 2.0) << "LU-SGS " << lu << " orders, RK4 " << rk;
  drop(timestep::InnerSolver::LuSgs, 100.0, 2, q2);
  EXPECT_EQ(q1, q2);  // the sweeps are serial: the same bits on any number of threads
  // Four blocks sweeping on their own: the couplings across them are left out, so the
  // iterations differ from the one sweep's, converge nearly as far, and give the same bits on
  // one thread as on two.
  std::vector<flow::State> b1, b2;
  const double blocks = drop(timestep::InnerSolver::LuSgs, 100.0, 1, b1, 4);
  drop(timestep::InnerSolver::LuSgs, 100.0, 2, b2, 4);
  EXPECT_EQ(b1, b2);
  EXPECT_NE(b1, q1);
  EXPECT_GT(blocks, lu - 1.0) << "4 blocks " << blocks << " orders, one sweep " << lu;
  EXPECT_GT(blocks, rk + 1.0) << "4 blocks " << blocks << " orders, RK4 " << rk;
}

// The BDF2 face speeds sum to the BDF2 volume derivative: sum_f a_t |S_f| over a cell equals
// (3 V^(n+1) - 4 V^n + V^(n-1)) / (2 dt) with the GCL volumes, to round-off.
TEST(Motion, Bdf2FaceSpeedsSumToTheVolumeDerivative) {
  mesh::TetMesh m = box(4, 0.3);
  motion::AleGeometry ale(m);
  const std::vector<Vec3> x0 = m.x;
  std::vector<Vec3> x(x0.size());
  const double dt = 0.07;
  for (int s = 1; s <= 3; ++s) {
    for (size_t i = 0; i < x.size(); ++i) x[i] = wobble(x0[i], 3.0 * s * dt);
    ale.begin_step();
    ale.to_level(x, dt, true);
    double worst = 0;
    for (mesh::Index c = 0; c < m.n_cells(); ++c) {
      double sum = 0;
      for (mesh::Index f : m.cell_faces[c])
        sum += (m.face_owner[f] == c ? 1.0 : -1.0) * ale.face_speed()[f] * m.face_area[f].norm();
      const double vn1 = ale.volume_stage()[c], vn = ale.volume_start()[c], vp = ale.volume_previous()[c];
      const double rate = ale.bdf2_step() ? (3 * vn1 - 4 * vn + vp) / (2 * dt) : (vn1 - vn) / dt;
      worst = std::max(worst, std::abs(sum - rate) * dt / vn1);
    }
    EXPECT_LT(worst, 1e-13) << "step " << s;
  }
}

// The dual-time pitch step: a free undamped-by-air oscillator with a linear moment converges at
// second order to the exact solution.
TEST(Motion, PitchStepIsSecondOrder) {
  const dynamics::PitchParameters p{0.1, 0.03, 0.5, M_PI / 4, 1.0};
  const double k = 0.12;  // Cm = -k theta: M = -k q S D theta
  auto run = [&](double dt) {
    dynamics::PitchState s{0.1, 0.0};
    double cm_prev = -k * s.theta;
    for (int n = 0; n < int(std::lround(2.0 / dt)); ++n) {
      const double cm = -k * s.theta;
      s = dynamics::pitch_step(s, dt, cm, cm_prev, p);
      cm_prev = cm;
    }
    return s.theta;
  };
  // exact: I th'' + c th' + K th = 0, K = k q S D
  const double K = k * 0.5 * M_PI / 4, wn = std::sqrt(K / 0.1), z = 0.03 / (2 * std::sqrt(K * 0.1));
  const double wd = wn * std::sqrt(1 - z * z);
  const double exact = 0.1 * std::exp(-z * wn * 2.0) * (std::cos(wd * 2.0) + z * wn / wd * std::sin(wd * 2.0));
  const double e1 = std::abs(run(0.02) - exact), e2 = std::abs(run(0.01) - exact);
  EXPECT_GT(std::log2(e1 / e2), 1.8);
}

// The settling band: on a decaying oscillation about 20 deg it holds only once the swing over the
// window is below the band, and its mean is then the centre, not the phase the run stopped at;
// eq. 13 on the same signal holds at an instant where Cm is small and flat. A restored criterion
// continues exactly.
TEST(Motion, SettlingBandStopsOnTheMeanNotMidSwing) {
  const double w = 0.7, lambda = 0.08, dt = 0.2;
  auto alpha = [&](double t) { return 20.0 + 2.0 * std::exp(-lambda * t) * std::cos(w * t); };
  auto cm = [&](double t) { return -2e-3 * (alpha(t) - 20.0) + 1e-3 * std::exp(-lambda * t); };  // a lag
  dynamics::TrimSettings band{true, 5, 1e-4, 5e-5, 20.0, 0.2};
  dynamics::TrimSettings eq13 = band;
  eq13.band = false;
  eq13.rate_tol = 2e-3, eq13.cm_tol = 4e-4;
  dynamics::TrimCriterion cb(band), ce(eq13);
  double t_band = NAN, t_eq13 = NAN;
  std::unique_ptr<dynamics::TrimCriterion> copy;
  for (int n = 1; n <= 2000 && std::isnan(t_band); ++n) {
    const double t = n * dt;
    if (cb.add(t, cm(t), alpha(t))) t_band = t;
    if (ce.add(t, cm(t), alpha(t)) && std::isnan(t_eq13)) t_eq13 = t;
    if (t < 20.0) {
      EXPECT_TRUE(std::isnan(cb.band_mean_deg()));
    }
    if (copy) copy->add(t, cm(t), alpha(t));
    if (n == 100) {  // a checkpoint: the restored copy goes on exactly as the original
      std::vector<double> ts, cms, bt, ba;
      cb.samples(ts, cms, bt, ba);
      copy = std::make_unique<dynamics::TrimCriterion>(band);
      copy->restore(ts, cms, cb.rate(), bt, ba);
    }
  }
  ASSERT_TRUE(copy);
  EXPECT_EQ(copy->band_mean_deg(), cb.band_mean_deg());
  EXPECT_EQ(copy->band_width_deg(), cb.band_width_deg());
  EXPECT_EQ(copy->rate(), cb.rate());
  ASSERT_FALSE(std::isnan(t_band));
  // The swing over the last 20 time units: 2 (e^(-lambda (t - 20)) + e^(-lambda t)) at most.
  EXPECT_LE(cb.band_width_deg(), 0.2);
  EXPECT_GT(4.0 * std::exp(-lambda * (t_band - 20.0 - 2 * M_PI / w)), 0.2);  // not long after it could have
  EXPECT_NEAR(cb.band_mean_deg(), 20.0, 0.02);
  // Eq. 13 held much earlier, where alpha was still far from 20.
  ASSERT_FALSE(std::isnan(t_eq13));
  EXPECT_LT(t_eq13, t_band - 10.0);
  EXPECT_GT(std::abs(alpha(t_eq13) - 20.0), 0.1);
}

// A stationary limit cycle (note case 1 on the medium mesh: alpha 23.83 +- 0.28 deg, period
// 12.4) is found after four periods, its mean the cycle's centre to the sampling's accuracy
// (an anharmonic part shifts the mean, not the centre of the extremes: the mean is what is asked
// for); a decaying oscillation of the same period (the negative control) is never stationary; a
// restored detector continues exactly.
TEST(Motion, LimitCycleIsFoundWhereItIsStationaryOnly) {
  const double w = 2 * M_PI / 12.4, dt = 0.2;
  auto run = [&](double lambda, double* t_found, dynamics::LimitCycle& lc, dynamics::LimitCycle* restored_at_300) {
    std::unique_ptr<dynamics::LimitCycle> copy;
    for (int n = 1; n <= 1500; ++n) {
      const double t = n * dt, e = std::exp(-lambda * t);
      const double alpha = 23.83 + 0.28 * e * std::cos(w * t) + 0.05 * e * std::cos(2 * w * t);
      const double omega = -0.28 * e * (w * std::sin(w * t) + lambda * std::cos(w * t)) -
                           0.05 * e * (2 * w * std::sin(2 * w * t) + lambda * std::cos(2 * w * t));
      const bool found = lc.add(t, alpha, omega * M_PI / 180);
      if (copy) {
        EXPECT_EQ(copy->add(t, alpha, omega * M_PI / 180), found);
      }
      if (found && std::isnan(*t_found)) *t_found = t;
      if (n == 300 && restored_at_300) {
        copy = std::make_unique<dynamics::LimitCycle>(dynamics::LimitCycleSettings{});
        copy->restore(lc.samples());
      }
    }
    if (copy && restored_at_300) *restored_at_300 = *copy;
  };
  dynamics::LimitCycle cycle({}), decaying({}), restored({});
  double t_cycle = NAN, t_decaying = NAN;
  run(0.0, &t_cycle, cycle, &restored);
  run(0.02, &t_decaying, decaying, nullptr);
  ASSERT_FALSE(std::isnan(t_cycle));
  EXPECT_LT(t_cycle, 5.5 * 12.4);  // four periods and the first turning point
  EXPECT_NEAR(cycle.mean_deg(), 23.83, 2e-3);
  EXPECT_NEAR(cycle.period(), 12.4, 0.05);
  EXPECT_GT(cycle.amplitude_deg(), 0.2);
  EXPECT_TRUE(std::isnan(t_decaying));  // 2 % a time unit: a quarter of the swing goes per period
  EXPECT_EQ(restored.mean_deg(), cycle.mean_deg());
  EXPECT_EQ(restored.amplitude_deg(), cycle.amplitude_deg());
}

TEST(Motion, SpringsFollowTheBodyAndKeepTheMeshValid) {
  const mesh::TetMesh m = box(6, 0.2, /*body_at_x0=*/true);
  for (auto model : {motion::SpringModel::Linear, motion::SpringModel::Torsional, motion::SpringModel::Note}) {
    motion::SpringAnalogy springs(m, model, mesh::kBody, 200, 0);
    std::vector<Vec3> x;
    // No body motion: the mesh stays as it is.
    springs.deform([](const Vec3&) -> Vec3 { return Vec3::Zero(); }, x);
    for (mesh::Index i = 0; i < m.n_nodes(); ++i) ASSERT_EQ(x[i], m.x[i]);
    // The face x = 0 pushed in by 0.1: the interior follows, monotonically in between (each
    // Jacobi value is a weighted mean), and no cell inverts.
    springs.deform([](const Vec3&) -> Vec3 { return Vec3(0.1, 0, 0); }, x);
    for (mesh::Index i = 0; i < m.n_nodes(); ++i) {
      const double d = x[i].x() - m.x[i].x();
      ASSERT_GE(d, -1e-15);
      ASSERT_LE(d, 0.1 + 1e-15);
    }
    mesh::TetMesh moved = m;
    moved.x = x;
    moved.update_geometry();
    EXPECT_GT(mesh::mesh_quality(moved).min_volume, 0.0);
  }
}

TEST(Motion, RigidCoreTurnsWithTheBodyAndTheSpringsTakeUpTheRest) {
  // The face x = 0 is the body. A turn about (0, 0.5, 0.5) by 5 deg: with a rigid core of radius
  // 0.45 every node within it moves exactly as the body's (the cells there keep their shape: the
  // edge lengths are unchanged to round-off), nodes outside follow by the springs (they move, and
  // less than a rigid turn would move them), the far-field nodes stay and no cell inverts. Without
  // the core (the negative control) the core's edges change length.
  const mesh::TetMesh m = box(6, 0.2, /*body_at_x0=*/true);
  const Vec3 centre(0.0, 0.5, 0.5);
  const double theta = 5.0 * M_PI / 180.0;
  auto turn = [&](const Vec3& p) -> Vec3 { return motion::pitched(p, centre, theta) - p; };
  auto core_edge_change = [&](double radius, std::vector<Vec3>& x) {
    motion::SpringAnalogy springs(m, motion::SpringModel::Note, mesh::kBody, 200, 0, {centre, radius});
    springs.deform(turn, x);
    double worst = 0;
    for (const auto& e : m.edges)
      if ((m.x[e[0]] - centre).norm() < 0.45 && (m.x[e[1]] - centre).norm() < 0.45)
        worst = std::max(worst, std::abs((x[e[0]] - x[e[1]]).norm() - (m.x[e[0]] - m.x[e[1]]).norm()));
    return worst;
  };
  std::vector<Vec3> with_core, without;
  EXPECT_LT(core_edge_change(0.45, with_core), 1e-14);
  EXPECT_GT(core_edge_change(0.0, without), 1e-4);
  bool outside_moved = false;
  for (mesh::Index i = 0; i < m.n_nodes(); ++i) {
    const double r = (m.x[i] - centre).norm();
    const double moved = (with_core[i] - m.x[i]).norm(), rigid = turn(m.x[i]).norm();
    if (r < 0.45)
      EXPECT_NEAR(moved, rigid, 1e-14);
    else if (m.x[i].x() > 1e-12 && m.x[i].maxCoeff() < 1 - 1e-12 && m.x[i].minCoeff() > 1e-12)
      outside_moved |= moved > 1e-6 && moved < rigid;
  }
  EXPECT_TRUE(outside_moved);
  mesh::TetMesh moved = m;
  moved.x = with_core;
  moved.update_geometry();
  EXPECT_GT(mesh::mesh_quality(moved).min_volume, 0.0);
}
