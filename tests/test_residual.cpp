// The residual on fixed meshes: a uniform state on a closed mesh has zero residual, and a free
// stream at any angle stays uniform to round-off (the wall replaced by far-field conditions).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "flow/loads.hpp"
#include "flow/residual.hpp"
#include "flow/total_enthalpy.hpp"
#include "mesh/box_mesh.hpp"
#include "residual_fixtures.hpp"
#include "time/runge_kutta.hpp"

using namespace ft;

namespace {

flow::FlowConfig far_field_everywhere(flow::FluxScheme scheme, double alpha) {
  flow::FlowConfig c;
  c.scheme = scheme;
  c.free_stream = {4.0, alpha, ReferenceVelocity::FreeStream, c.gas};
  c.boundary = {flow::BoundaryKind::FarField, flow::BoundaryKind::FarField, flow::BoundaryKind::FarField};
  return c;
}

// Second order with Venkatakrishnan's limiter, one factor per cell (the note cases' scope).
flow::FlowConfig cell_scope_venkatakrishnan(double alpha) {
  flow::FlowConfig c = far_field_everywhere(flow::FluxScheme::VanLeer, alpha);
  c.order = 2;
  c.limiter = flow::Limiter::Venkatakrishnan;
  c.cell_limiter = true;
  return c;
}

double max_rel_deviation(const std::vector<flow::State>& q, const flow::State& ref) {
  double worst = 0;
  for (const auto& s : q)
    for (int k = 0; k < 5; ++k) worst = std::max(worst, std::abs(s[k] - ref[k]) / std::max(1.0, std::abs(ref[k])));
  return worst;
}
}  // namespace

TEST(Residual, UniformStateHasZeroResidual) {
  const mesh::TetMesh m = perturbed_box();
  for (auto scheme : {flow::FluxScheme::VanLeer, flow::FluxScheme::StegerWarming}) {
    flow::Residual res(m, far_field_everywhere(scheme, 17.0));
    std::vector<flow::State> q(size_t(m.n_cells()), res.config().free_stream.state()), r(q.size());
    res.evaluate(q, {}, r);
    double worst = 0;
    for (mesh::Index c = 0; c < m.n_cells(); ++c)
      for (int k = 0; k < 5; ++k) worst = std::max(worst, std::abs(r[c][k]) / m.face_area[m.cell_faces[c][0]].norm());
    EXPECT_LT(worst, 1e-14);
  }
}

TEST(Residual, FreeStreamStaysUniformOverManySteps) {
  const mesh::TetMesh m = perturbed_box();
  for (double alpha : {0.0, 23.0, -140.0, 60.0}) {
    flow::FlowConfig cfg = far_field_everywhere(flow::FluxScheme::VanLeer, alpha);
    cfg.order = alpha == 0.0 ? 1 : 2;
    cfg.limiter = alpha == 23.0   ? flow::Limiter::None
                  : alpha == 60.0 ? flow::Limiter::Venkatakrishnan
                                  : flow::Limiter::Minmod;
    flow::Residual res(m, cfg);
    const flow::State ref = res.config().free_stream.state();
    std::vector<flow::State> q(size_t(m.n_cells()), ref);
    timestep::RungeKutta4 rk(res);
    std::vector<double> lambda(q.size()), dt(q.size());
    for (long it = 0; it < 200; ++it) {
      timestep::time_steps(res, q, 0.8, true, lambda, dt);
      rk.step(q, dt, it);
    }
    EXPECT_LT(max_rel_deviation(q, ref), 1e-13) << "alpha " << alpha;
  }
}

TEST(Residual, ResultsDoNotDependOnTheThreadCount) {
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig cfg = far_field_everywhere(flow::FluxScheme::VanLeer, 10.0);
  cfg.boundary[mesh::kBody] = flow::BoundaryKind::SlipWall;
  cfg.order = 2;
  flow::Residual res(m, cfg);
  std::vector<flow::State> q(size_t(m.n_cells()), cfg.free_stream.state()), r1(q.size()), r2(q.size());
  for (mesh::Index c = 0; c < m.n_cells(); ++c) q[c][0] *= 1.0 + 0.1 * std::sin(double(c));
  omp_set_num_threads(1);
  res.evaluate(q, {}, r1);
  omp_set_num_threads(2);
  res.evaluate(q, {}, r2);
  EXPECT_EQ(r1, r2);
}

TEST(Residual, WallOfAStillGasFeelsOnlyItsPressure) {
  // A gas at rest against a slip wall: the wall faces carry p S and nothing else, so the loads
  // are the pressure integral: with p = p_inf they vanish.
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig cfg = far_field_everywhere(flow::FluxScheme::StegerWarming, 0.0);
  cfg.boundary[mesh::kBody] = flow::BoundaryKind::SlipWall;
  flow::Residual res(m, cfg);
  const flow::State still = cfg.gas.conserved({1.0, flow::Vec3::Zero(), 2.0});
  std::vector<flow::State> q(size_t(m.n_cells()), still);
  std::vector<double> p;
  res.boundary_pressure(q, p);
  for (double v : p) EXPECT_DOUBLE_EQ(v, 2.0);
  flow::FreeStream at_rest = cfg.free_stream;
  const flow::Loads l = flow::body_loads(m, p, at_rest, {0.5, 0.5, 0.5});
  // The body patch is the face x = 0 of the unit box: force (p - p_inf) * (-1, 0, 0) * 1.
  EXPECT_NEAR(l.force.x(), -(2.0 - at_rest.pressure()), 1e-13);
  EXPECT_NEAR(l.force.y(), 0.0, 1e-13);
}

TEST(Residual, SecondOrderOfAUniformStateIsTheFirstOrderResidual) {
  // A uniform state has zero reconstruction increments (eq. 9), so both orders agree.
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig c1 = far_field_everywhere(flow::FluxScheme::StegerWarming, 5.0), c2 = c1;
  c2.order = 2;
  c2.limiter = flow::Limiter::None;
  flow::Residual r1(m, c1), r2(m, c2);
  std::vector<flow::State> q(size_t(m.n_cells()), c1.free_stream.state()), a(q.size()), b(q.size());
  r1.evaluate(q, {}, a);
  r2.evaluate(q, {}, b);
  for (mesh::Index c = 0; c < m.n_cells(); ++c)
    for (int k = 0; k < 5; ++k) ASSERT_NEAR(a[c][k], b[c][k], 1e-14);
  EXPECT_EQ(r2.fallback_faces(), 0);
}

TEST(Residual, ReconstructionFadesWhereTheInternalEnergyVanishes) {
  // A linear density field at the free-stream velocity and pressure: second order differs from
  // first order. The same field ten times faster (internal-energy fraction far below the fade's
  // lower bound) gives the first-order residual exactly.
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig c1 = far_field_everywhere(flow::FluxScheme::VanLeer, 0.0), c2 = c1;
  c2.order = 2;
  flow::Residual r1(m, c1), r2(m, c2);
  auto field = [&](double speed_factor) {
    std::vector<flow::State> q(size_t(m.n_cells()));
    for (mesh::Index c = 0; c < m.n_cells(); ++c) {
      flow::Primitive w = c1.free_stream.primitive();
      w.rho = 1.0 + 0.3 * m.cell_centroid[c].x();
      w.u *= speed_factor;
      q[c] = c1.gas.conserved(w);
    }
    return q;
  };
  std::vector<flow::State> a(size_t(m.n_cells())), b(a.size());
  for (double factor : {1.0, 10.0}) {
    const auto q = field(factor);
    r1.evaluate(q, {}, a);
    r2.evaluate(q, {}, b);
    const double diff = largest_difference(a, b);
    if (factor == 1.0)
      EXPECT_GT(diff, 1e-4);
    else
      EXPECT_LT(diff, 1e-12);  // round-off of the primitive round trip
  }
}

TEST(Residual, DensityFadeGivesFirstOrderInTheNearVacuumOnly) {
  // A linear density field at the free-stream velocity and pressure, scaled: at the free stream's
  // density the density fade (0.02 rho_inf) leaves the second-order residual as it is, at a
  // hundredth of it (below the fade's lower bound in every cell) it gives the first-order
  // residual; without the fade that field is second order (the negative control).
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig c1 = far_field_everywhere(flow::FluxScheme::VanLeer, 0.0), c2 = c1, c3 = c1;
  c2.order = c3.order = 2;
  c3.density_fade = 0.02;
  flow::Residual r1(m, c1), r2(m, c2), r3(m, c3);
  auto field = [&](double scale) {
    std::vector<flow::State> q(size_t(m.n_cells()));
    for (mesh::Index c = 0; c < m.n_cells(); ++c) {
      flow::Primitive w = c1.free_stream.primitive();
      w.rho = scale * (1.0 + 0.3 * m.cell_centroid[c].x());
      q[c] = c1.gas.conserved(w);
    }
    return q;
  };
  std::vector<flow::State> a(size_t(m.n_cells())), b(a.size()), f(a.size());
  const auto dense = field(1.0), thin = field(0.01);
  r2.evaluate(dense, {}, b);
  r3.evaluate(dense, {}, f);
  EXPECT_EQ(largest_difference(b, f), 0.0);
  r1.evaluate(thin, {}, a);
  r2.evaluate(thin, {}, b);
  r3.evaluate(thin, {}, f);
  EXPECT_GT(largest_difference(a, b), 1e-7);
  EXPECT_LT(largest_difference(a, f), 1e-14);
}

TEST(Reconstruction, NodalWeightsFollowAMovingMeshAndStayExactForLinearFields) {
  // The pseudo-Laplacian average reproduces a linear field at every node whose weights are not
  // clipped. After a smooth non-affine deformation (an affine one keeps the old weights exact,
  // a rigid turn too) weights kept from the undeformed mesh do not (the negative control); weights
  // that follow the mesh (NodalAverage::follow_mesh, which Residual::set_wall_motion calls) do.
  mesh::BoxMeshSpec spec;
  spec.nx = spec.ny = spec.nz = 6;  // regular: no interior node's weights are clipped
  mesh::TetMesh m = mesh::TetMesh::build(mesh::box_mesh(spec), "box");
  const std::vector<mesh::Vec3> x0 = m.x;
  flow::NodalAverage stale(m, -1), moving(m, -1);
  for (auto& x : m.x) {
    const mesh::Vec3 p = x;  // boundary nodes stay; the interior bends
    x += 0.08 * std::sin(M_PI * p.x()) * std::sin(M_PI * p.y()) * std::sin(M_PI * p.z()) *
         mesh::Vec3(std::cos(2.0 * p.z()), 1.0, p.x());
  }
  m.update_geometry();
  moving.follow_mesh(std::vector<mesh::Vec3>(m.x.size(), mesh::Vec3::Zero()));
  const mesh::Vec3 a(0.7, -1.3, 2.1);
  std::vector<flow::PrimitiveArray> cell(size_t(m.n_cells())), node_stale, node_moving;
  for (mesh::Index c = 0; c < m.n_cells(); ++c) cell[c] = {1.0 + a.dot(m.cell_centroid[c]), 0, 0, 0, 1};
  node_stale.resize(m.x.size()), node_moving.resize(m.x.size());
  stale.evaluate(cell, node_stale);
  moving.evaluate(cell, node_moving);
  double err_stale = 0, err_moving = 0;
  auto inside = [](const mesh::Vec3& p) { return p.minCoeff() > 1e-9 && p.maxCoeff() < 1.0 - 1e-9; };
  for (mesh::Index n = 0; n < m.n_nodes(); ++n) {
    if (!inside(x0[n])) continue;  // box corners and edges have too few cells (inverse distance)
    const double exact = 1.0 + a.dot(m.x[n]);
    err_stale = std::max(err_stale, std::abs(node_stale[n][0] - exact));
    err_moving = std::max(err_moving, std::abs(node_moving[n][0] - exact));
  }
  EXPECT_LT(err_moving, 1e-12);
  EXPECT_GT(err_stale, 1e-4);
}

TEST(Limiter, CellScopeKeepsTheCellsAheadOfAJumpFromExpanding) {
  // The free stream at Mach 4 along x carries a density jump (1 to 4 at x = 0.5, the pressure
  // uniform: a contact). One small forward-Euler step from it: with the limiter scoped to the
  // cell (Barth & Jespersen's bound by all neighbours) no cell ahead of the jump falls below the
  // upstream density; limited face by face (eqs. 10-12, the negative control) the cells next to
  // the jump keep their increment towards it, their outflow grows and they expand.
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig face = far_field_everywhere(flow::FluxScheme::VanLeer, 0.0), cell = face;
  face.order = cell.order = 2;
  face.limiter = cell.limiter = flow::Limiter::Minmod;
  cell.cell_limiter = true;
  std::vector<flow::State> q(size_t(m.n_cells()));
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    flow::Primitive w = face.free_stream.primitive();
    if (m.cell_centroid[c].x() > 0.5) w.rho = 4.0;
    q[c] = face.gas.conserved(w);
  }
  auto lowest_density_ahead = [&](const flow::FlowConfig& config) {
    flow::Residual r(m, config);
    std::vector<flow::State> res(q.size());
    r.evaluate(q, {}, res);
    const double dt = 0.01;  // CFL about 0.1 on the 6^3 box
    double lowest = 1e300;
    for (mesh::Index c = 0; c < m.n_cells(); ++c)
      if (m.cell_centroid[c].x() < 0.5) lowest = std::min(lowest, q[c][0] - dt * res[c][0] / m.volume[c]);
    return lowest;
  };
  EXPECT_GT(lowest_density_ahead(cell), 1.0 - 1e-12);
  EXPECT_LT(lowest_density_ahead(face), 1.0 - 1e-3);
}

// The scheme commutes with a rigid rotation of the whole problem when the velocity is limited as
// a vector, or by components in the body's axes (which turn with the problem): the residual of a rough state (a density
// jump, a swirl, random noise, so that every limiter is active) with the stream turned by alpha on a mesh, against the
// residual of the same problem turned back by alpha (the mesh rotated, the stream along x, the velocities rotated),
// rotated forward again. Limited component by component in the mesh's axes (the negative
// control) the two differ in the limiter's switches: by orders of magnitude more than round-off.
TEST(Limiter, VelocityLimitingCommutesWithARotation) {
  mesh::BoxMeshSpec spec;
  spec.nx = spec.ny = spec.nz = 6;
  spec.perturbation = 0.3;
  spec.tag = [](const mesh::Vec3& c) { return c.x() < 1e-12 ? int32_t(mesh::kBody) : int32_t(mesh::kFarField); };
  const mesh::RawMesh raw = mesh::box_mesh(spec);
  const double alpha = 23.0;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(-alpha * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  ASSERT_LT((turn * Eigen::Vector3d::UnitX() -
             flow::FreeStream(4.0, alpha, ReferenceVelocity::FreeStream, flow::Gas{}).velocity().normalized())
                .norm(),
            1e-15);
  mesh::RawMesh raw_back = raw;  // the problem turned back: the stream along x
  for (auto& x : raw_back.nodes) x = turn.transpose() * x;
  // Not renumbered: the same cells, nodes and faces in the same order on both meshes.
  const mesh::TetMesh m = mesh::TetMesh::build(raw, "box", false),
                      m_back = mesh::TetMesh::build(raw_back, "box", false);

  flow::FlowConfig cfg;
  cfg.free_stream = {4.0, alpha, ReferenceVelocity::FreeStream, cfg.gas};
  cfg.order = 2;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  std::vector<flow::State> q(size_t(m.n_cells())), q_back(q.size());
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const Eigen::Vector3d x = m.cell_centroid[c];
    flow::Primitive w = cfg.free_stream.primitive();
    w.rho *= (x.x() + 0.3 * x.z() > 0.5 ? 3.0 : 1.0) * (1.0 + noise(random));
    w.u += w.u.norm() * Eigen::Vector3d(noise(random) - (x.y() - 0.5), x.x() - 0.5 + noise(random), noise(random));
    w.p *= 1.0 + noise(random);
    q[c] = cfg.gas.conserved(w);
    w.u = turn.transpose() * w.u;
    q_back[c] = cfg.gas.conserved(w);
  }
  enum class Velocity { Components, Vector, BodyAxes };
  auto deviation = [&](flow::Limiter limiter, bool cell_scope, Velocity velocity) {
    flow::FlowConfig a = cfg, b = cfg;
    a.limiter = b.limiter = limiter;
    a.cell_limiter = b.cell_limiter = cell_scope;
    a.vector_limiter = b.vector_limiter = velocity == Velocity::Vector;
    a.body_axes_limiter = b.body_axes_limiter = velocity == Velocity::BodyAxes;
    b.free_stream = {4.0, 0.0, ReferenceVelocity::FreeStream, cfg.gas};
    flow::Residual ra(m, a), rb(m_back, b);
    rb.set_body_rotation(turn.transpose());  // the body turned back with the problem
    std::vector<flow::State> r(q.size()), r_back(q.size());
    ra.evaluate(q, {}, r);
    rb.evaluate(q_back, {}, r_back);
    double worst = 0, scale = 0;
    for (mesh::Index c = 0; c < m.n_cells(); ++c) {
      const Eigen::Vector3d mom = turn * Eigen::Vector3d(r_back[c][1], r_back[c][2], r_back[c][3]);
      const flow::State turned{r_back[c][0], mom.x(), mom.y(), mom.z(), r_back[c][4]};
      for (int k = 0; k < 5; ++k)
        worst = std::max(worst, std::abs(turned[k] - r[c][k])), scale = std::max(scale, std::abs(r[c][k]));
    }
    return worst / scale;
  };
  // Primitive variables reconstructed, and the note's conserved ones (the momentum turns as the
  // velocity does).
  for (bool conserved : {false, true})
    for (auto limiter : {flow::Limiter::Minmod, flow::Limiter::Venkatakrishnan})
      for (bool cell_scope : {false, true}) {
        cfg.conserved_reconstruction = conserved;
        const double vector = deviation(limiter, cell_scope, Velocity::Vector),
                     body = deviation(limiter, cell_scope, Velocity::BodyAxes),
                     components = deviation(limiter, cell_scope, Velocity::Components);
        std::cout << (conserved ? "conserved, " : "primitive, ") << (cell_scope ? "cell" : "face") << " scope, "
                  << (limiter == flow::Limiter::Minmod ? "minmod" : "Venkatakrishnan") << ": relative deviation "
                  << vector << " (vector), " << body << " (body axes), " << components << " (components)\n";
        EXPECT_LT(vector, 1e-13) << (cell_scope ? "cell" : "face") << " scope, limiter " << int(limiter);
        EXPECT_LT(body, 1e-13) << (cell_scope ? "cell" : "face") << " scope, limiter " << int(limiter);
        EXPECT_GT(components, 1e3 * std::max(vector, body))
            << (cell_scope ? "cell" : "face") << " scope, limiter " << int(limiter);
      }
  EXPECT_LT(deviation(flow::Limiter::None, false, Velocity::Components),
            1e-13);  // no limiter: nothing depends on the axes
}

TEST(Limiter, VenkatakrishnanIsSmoothWhereMinmodHasKinks) {
  const double d = 0.3;  // the unlimited increment
  // eps = 0: a linear field on a regular mesh (neighbour difference 2 d) is not limited, d against d
  // gives 3/4, a neighbour on the other side gives 0, and the face value stays within the neighbour.
  EXPECT_DOUBLE_EQ(flow::venkatakrishnan(d, 2 * d, 0.0), d);
  EXPECT_DOUBLE_EQ(flow::venkatakrishnan(d, d, 0.0), 0.75 * d);
  EXPECT_DOUBLE_EQ(flow::venkatakrishnan(d, -d, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(flow::venkatakrishnan(-d, -2 * d, 0.0), -d);
  for (double x : {0.01, 0.1, 0.3, 0.6, 3.0, 30.0}) EXPECT_LE(flow::venkatakrishnan(d, x, 0.0), x);
  // Differences small against eps are not limited (smooth extrema are not clipped).
  EXPECT_NEAR(flow::venkatakrishnan(d, -d, 1e4 * d * d), d, 1e-3 * d);
  // One-sided slopes in the neighbour difference where minmod switches (x = d): minmod's jump
  // from 0 to 1 (the negative control), Venkatakrishnan's agree.
  const double h = 1e-6;
  auto slopes = [&](auto f) { return std::pair{(f(d) - f(d - h)) / h, (f(d + h) - f(d)) / h}; };
  const auto mm = slopes([&](double x) { return flow::minmod(d, x); });
  const auto vk = slopes([&](double x) { return flow::venkatakrishnan(d, x, 1e-4); });
  EXPECT_NEAR(mm.first, 1.0, 1e-6);
  EXPECT_NEAR(mm.second, 0.0, 1e-6);
  EXPECT_NEAR(vk.first, vk.second, 1e-4);
}

TEST(Limiter, LocalEpsilonKeepsNearVacuumFacesPositive) {
  // A gas at rest whose density and pressure vary cell to cell over four decades below the free
  // stream's (log-uniform noise: cells at local minima beside neighbours a hundred times denser).
  // Venkatakrishnan's epsilon from the free stream's scale lets face values pass the neighbours'
  // bound by more than a near-vacuum cell's whole pressure: faces reconstruct a negative density
  // or pressure and fall back to first order (the negative control). With the local scale
  // (FlowConfig::local_limiter_epsilon) none does, at face scope as at cell scope, and where the
  // gas is as dense as the free stream or more the two scales give residuals of the same size.
  const mesh::TetMesh m = perturbed_box();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> decades(-4.0, 0.0);
  flow::FlowConfig base = far_field_everywhere(flow::FluxScheme::VanLeer, 0.0);
  base.order = 2;
  base.limiter = flow::Limiter::Venkatakrishnan;
  auto field = [&](double floor) {
    std::vector<flow::State> q(size_t(m.n_cells()));
    for (auto& s : q) {
      flow::Primitive w = base.free_stream.primitive();
      w.u = mesh::Vec3::Zero();  // at rest: no internal-energy fade
      w.rho *= floor * std::pow(10.0, decades(rng));
      w.p *= floor * std::pow(10.0, decades(rng));
      s = base.gas.conserved(w);
    }
    return q;
  };
  const auto thin = field(1.0), dense = field(1e4);  // dense: 1 to 1e4 times the free stream's
  for (bool cell_scope : {false, true}) {
    flow::FlowConfig inf = base, local = base;
    inf.cell_limiter = local.cell_limiter = cell_scope;
    local.local_limiter_epsilon = true;
    flow::Residual r_inf(m, inf), r_local(m, local);
    std::vector<flow::State> a(thin.size()), b(thin.size());
    r_inf.evaluate(thin, {}, a);
    r_local.evaluate(thin, {}, b);
    std::cout << (cell_scope ? "cell" : "face") << " scope: faces at first order " << r_inf.fallback_faces()
              << " (free-stream scale), " << r_local.fallback_faces() << " (local)";
    EXPECT_GT(r_inf.fallback_faces(), 0) << "cell scope " << cell_scope;
    EXPECT_EQ(r_local.fallback_faces(), 0) << "cell scope " << cell_scope;
    r_inf.evaluate(dense, {}, a);
    r_local.evaluate(dense, {}, b);
    double norm = 0;
    for (const auto& s : a) norm = std::max(norm, std::abs(s[0]));
    std::cout << "; dense gas: residuals differ by " << largest_difference(a, b) / norm << " of the largest\n";
    EXPECT_LT(largest_difference(a, b), 0.1 * norm) << "cell scope " << cell_scope;
  }
}

TEST(Limiter, SmoothMinimumOfTheFacesKeepsFirstAndSecondOrderWhereTheSharpOneDoes) {
  // The cell's factor from its faces' (FlowConfig::smooth_limiter): 1 where every face needs 1
  // (a smooth flow keeps second order), 0 where one face needs 0 (first order at an extremum,
  // as with the sharp minimum), and otherwise between the smallest and 4^(1/16) times it.
  const int p = flow::kFaceFactorPower;
  const double ones[4] = {1, 1, 1, 1}, one_zero[4] = {1, 0.7, 0.0, 0.9};
  EXPECT_DOUBLE_EQ(flow::smooth_min_nonnegative(ones, 4, p), 1.0);
  EXPECT_EQ(flow::smooth_min_nonnegative(one_zero, 4, p), 0.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> factor(1e-3, 1.1);
  for (int i = 0; i < 1000; ++i) {
    const double x[4] = {factor(rng), factor(rng), factor(rng), factor(rng)};
    const double lo = *std::min_element(x, x + 4), m = flow::smooth_min_nonnegative(x, 4, p);
    EXPECT_GE(m, lo * (1 - 1e-14));
    EXPECT_LE(m, std::pow(4.0, 1.0 / p) * lo * (1 + 1e-14));
  }
}

TEST(Limiter, SmoothSwitchesLeaveNoKinkInTheResidual) {
  // Along a straight path through state space, q(t) = q0 + t dq, the cell-scope limiter's sharp
  // switches (which neighbour is the largest, which face needs the smallest factor) put kinks in
  // R(t): there the second difference (R(t + h) - 2 R(t) + R(t - h)) / h^2 grows like 1 / h,
  // everywhere else it tends to R''. On a grid of spacing h over the path, its largest value
  // then grows eightfold from h to h / 8 with the sharp switches (the negative control) and stays
  // as it was with FlowConfig::smooth_limiter's.
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig base = cell_scope_venkatakrishnan(10.0);
  base.local_limiter_epsilon = true;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  std::vector<flow::State> q0(size_t(m.n_cells())), dq(q0.size());
  for (size_t c = 0; c < q0.size(); ++c) {
    flow::Primitive w = base.free_stream.primitive(), d = w;
    w.rho *= 1.0 + 0.2 * noise(rng);
    w.p *= 1.0 + 0.2 * noise(rng);
    w.u *= 1.0 + 0.2 * noise(rng);
    q0[c] = base.gas.conserved(w);
    d.rho *= 1.0 + 0.2 * noise(rng);
    d.p *= 1.0 + 0.2 * noise(rng);
    d.u *= 1.0 + 0.2 * noise(rng);
    const flow::State other = base.gas.conserved(d);
    for (int k = 0; k < 5; ++k) dq[c][k] = other[k] - q0[c][k];
  }
  auto largest_second_difference = [&](flow::Residual& res, double h) {
    std::vector<flow::State> q(q0.size());
    std::vector<std::vector<flow::State>> r;
    const int n = int(std::lround(0.1 / h));
    for (int i = -1; i <= n + 1; ++i) {
      for (size_t c = 0; c < q.size(); ++c)
        for (int k = 0; k < 5; ++k) q[c][k] = q0[c][k] + i * h * dq[c][k];
      r.emplace_back(q.size());
      res.evaluate(q, {}, r.back());
    }
    double worst = 0;
    for (size_t i = 1; i + 1 < r.size(); ++i)
      for (size_t c = 0; c < q.size(); ++c)
        for (int k = 0; k < 5; ++k)
          worst = std::max(worst, std::abs(r[i + 1][c][k] - 2 * r[i][c][k] + r[i - 1][c][k]) / (h * h));
    return worst;
  };
  for (bool vector : {false, true}) {
    double growth[2];
    for (bool smooth : {false, true}) {
      flow::FlowConfig cfg = base;
      cfg.vector_limiter = vector;
      cfg.smooth_limiter = smooth;
      flow::Residual res(m, cfg);
      const double coarse = largest_second_difference(res, 0.01), fine = largest_second_difference(res, 0.00125);
      growth[smooth] = fine / coarse;
      std::cout << (vector ? "vector" : "components") << (smooth ? ", smooth" : ", sharp")
                << " switches: largest second difference " << coarse << " (h 0.01), " << fine << " (h 0.00125), growth "
                << growth[smooth] << "\n";
    }
    EXPECT_GT(growth[0], 4.0) << "the sharp switches' kinks (negative control), vector " << vector;
    EXPECT_LT(growth[1], 1.5) << "the smooth switches, vector " << vector;
  }
}

TEST(Residual, ReleasedHeldCellsLeaveNoTraceInTheOperator) {
  // Cells held at first order change the operator (their faces take cell values); released, the
  // residual is bit for bit a fresh one's, whatever was held before.
  const mesh::TetMesh m = perturbed_box();
  const flow::FlowConfig cfg = cell_scope_venkatakrishnan(10.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);
  std::vector<flow::State> q(size_t(m.n_cells()));
  for (auto& s : q) {
    flow::Primitive w = cfg.free_stream.primitive();
    w.rho *= 1.0 + noise(rng);
    w.p *= 1.0 + noise(rng);
    s = cfg.gas.conserved(w);
  }
  flow::Residual fresh(m, cfg), held(m, cfg);
  std::vector<flow::State> r_fresh(q.size()), r_held(q.size());
  fresh.evaluate(q, {}, r_fresh);
  held.set_fallback_cells({0, 5, 17, m.n_cells() - 1}, q);
  held.end_fallback_step();
  EXPECT_EQ(held.first_order_cells(), 4);
  held.evaluate(q, {}, r_held);
  EXPECT_GT(largest_difference(r_fresh, r_held), 1e-6) << "held cells change the operator";
  EXPECT_EQ(held.release_held_cells(), 4);
  EXPECT_EQ(held.first_order_cells(), 0);
  held.evaluate(q, {}, r_held);
  EXPECT_EQ(largest_difference(r_fresh, r_held), 0.0);
}

TEST(TotalEnthalpy, IsTheFreeStreamsInAUniformStreamAndFindsTheCellThatIsNot) {
  const mesh::TetMesh m = perturbed_box();
  const flow::FreeStream fs = far_field_everywhere(flow::FluxScheme::VanLeer, 15.0).free_stream;
  std::vector<flow::State> q(size_t(m.n_cells()), fs.state());
  flow::TotalEnthalpyDeviation d = flow::total_enthalpy_deviation(m, q, fs);
  EXPECT_NEAR(d.max_ratio, 1.0, 1e-14);
  EXPECT_NEAR(d.min_ratio, 1.0, 1e-14);
  EXPECT_EQ(d.cells_off_10_percent, 0);
  // A hot cell of a hundredth of the density at the free stream's pressure and velocity: H is
  // (gamma p / (gamma - 1) / rho + |u|^2 / 2), far above H_inf; a cooler one a little below.
  const mesh::Index hot = m.n_cells() / 3, cool = m.n_cells() / 2;
  flow::Primitive w = fs.primitive();
  w.rho = 0.01;
  q[size_t(hot)] = fs.gas.conserved(w);
  w.rho = 1.2;
  q[size_t(cool)] = fs.gas.conserved(w);
  d = flow::total_enthalpy_deviation(m, q, fs);
  EXPECT_EQ(d.worst_cell, hot);
  EXPECT_GT(d.max_ratio, 10.0);
  EXPECT_LT(d.min_ratio, 1.0);
  EXPECT_GT(d.min_ratio, 0.9);
  EXPECT_EQ(d.cells_off_100_percent, 1);
  EXPECT_EQ(d.cells_off_10_percent, 1);  // the cool cell is off by less than 10 %
}

// The face loops compiled per setting (Residual::FaceMode) against the generic one, which the
// limiter's recording evaluation takes with the same face values: the same residual, bit for bit.
TEST(Residual, CompiledFaceLoopsGiveTheGenericLoopsResidual) {
  const mesh::TetMesh m = perturbed_box();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int setting = 0; setting < 3; ++setting) {
    flow::FlowConfig c = far_field_everywhere(flow::FluxScheme::VanLeer, 12.0);
    c.order = 2;
    c.limiter = setting == 0 ? flow::Limiter::Minmod : flow::Limiter::Venkatakrishnan;
    c.cell_limiter = setting == 2;
    std::vector<flow::State> q(size_t(m.n_cells()), c.free_stream.state()), fast(q.size()), generic(q.size());
    for (auto& s : q)
      for (double& v : s) v *= 1.0 + jitter(rng);
    for (bool held : {false, true}) {  // also with cells held at first order
      flow::Residual residual(m, c);
      if (held) {
        residual.set_fallback_cells({0, 7, 30, m.n_cells() - 1}, q);
        residual.end_fallback_step();
      }
      residual.evaluate(q, {}, fast);
      residual.freeze_limiter();
      residual.evaluate(q, {}, generic);  // records: the generic loop
      ASSERT_TRUE(residual.limiter_frozen());
      EXPECT_EQ(fast, generic) << "setting " << setting << (held ? ", cells held" : "");
      EXPECT_GT(largest_difference(fast, std::vector<flow::State>(q.size(), flow::State{})), 1e-6);
    }
  }
}

// The operation count's van Leer branches at a uniform stream along x at Mach 4: a face side is
// supersonic (towards the face) or contributes nothing where |4 n_x| >= 1, subsonic otherwise.
TEST(Residual, OperationCountTakesVanLeersBranchOnEachFaceSide) {
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig c = far_field_everywhere(flow::FluxScheme::VanLeer, 0.0);
  const std::vector<flow::State> q(size_t(m.n_cells()), c.free_stream.state());
  long subsonic = 0, supersonic = 0, zero = 0;
  for (mesh::Index f = 0; f < m.n_faces(); ++f) {
    const double mach_n = 4.0 * m.face_area[f].normalized().x();
    for (double sgn : {1.0, -1.0}) (sgn * mach_n >= 1.0 ? supersonic : sgn * mach_n <= -1.0 ? zero : subsonic)++;
  }
  flow::Residual first(m, c);
  const flow::Residual::OperationCount count1 = first.operation_count(q);
  EXPECT_EQ(count1.subsonic_sides, subsonic);
  EXPECT_EQ(count1.supersonic_sides, supersonic);
  EXPECT_EQ(count1.zero_sides, zero);
  EXPECT_GT(subsonic, 0);
  EXPECT_GT(supersonic, 0);
  c.order = 2;
  c.limiter = flow::Limiter::Minmod;
  const double minmod = flow::Residual(m, c).operation_count(q).flops;
  c.limiter = flow::Limiter::Venkatakrishnan;
  const double venkat = flow::Residual(m, c).operation_count(q).flops;
  EXPECT_GT(minmod, count1.flops);
  EXPECT_GT(venkat, minmod);
  c.cell_limiter = c.smooth_limiter = true;
  EXPECT_TRUE(std::isnan(flow::Residual(m, c).operation_count(q).flops));  // the smooth limiter's powers: not counted
}
