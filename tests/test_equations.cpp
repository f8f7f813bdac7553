// The note's equations one by one, each against a value worked out by hand or against its own
// definition on a small case: eq. 1 (spring stiffness) on one tetrahedron, eq. 2 (the springs'
// equilibrium by Jacobi iterations) on a box, eq. 9 (the reconstruction's increment) exact for a
// linear field, eqs. 10-12 (minmod) values and symmetry, eq. 13 (the trim criterion) on a
// synthetic signal. docs/method.md maps each equation to its function and these tests.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynamics/pitch.hpp"
#include "flow/reconstruction.hpp"
#include "mesh/box_mesh.hpp"
#include "motion/spring_analogy.hpp"

using namespace ft;

namespace {
// The corner tetrahedron O, e_x, e_y, e_z, its face z = 0 on the body.
mesh::TetMesh corner_tetrahedron() {
  mesh::RawMesh r;
  r.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  r.tets = {{0, 1, 2, 3}};
  r.boundary_faces = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  r.boundary_tags = {mesh::kBody, mesh::kFarField, mesh::kFarField, mesh::kFarField};
  return mesh::TetMesh::build(r, "corner tetrahedron");
}
}  // namespace

// Eq. 1 on the corner tetrahedron: the unit edges face 45-degree angles in both their triangles,
// the sqrt(2) edges 90 degrees (a right triangle) and 60 (the equilateral face), so
// K = phi / (pi / 4) and phi / 2 / (pi / 3); phi = 5 in the layer touching the body (all of it
// here), 1 for the torsional reference model; the linear model 1 / l.
TEST(Equations, Eq1StiffnessOfTheCornerTetrahedron) {
  const mesh::TetMesh m = corner_tetrahedron();
  ASSERT_EQ(m.edges.size(), 6u);
  for (auto model : {motion::SpringModel::Note, motion::SpringModel::Torsional, motion::SpringModel::Linear}) {
    const motion::SpringAnalogy springs(m, model, mesh::kBody, 10, 1000);
    const double phi = model == motion::SpringModel::Note ? motion::kNearBodyPhi : motion::kPhi;
    for (size_t e = 0; e < m.edges.size(); ++e) {
      const double l = (m.x[m.edges[e][1]] - m.x[m.edges[e][0]]).norm();
      const bool unit = std::abs(l - 1.0) < 1e-12;
      ASSERT_TRUE(unit || std::abs(l - std::sqrt(2.0)) < 1e-12);
      const double expected = model == motion::SpringModel::Linear ? 1.0 / l
                              : unit                               ? phi / (M_PI / 4)
                                                                   : phi * 0.5 / (M_PI / 3);
      EXPECT_NEAR(springs.stiffness()[e], expected, 1e-13 * expected) << "edge " << e << ", length " << l;
    }
  }
}

// Eq. 2: the body face of a box moved, the far field fixed; enough Jacobi iterations leave every
// free node in equilibrium, sum_j K_ij (d_j - d_i) = 0 (relative to sum_j K_ij |d_j|), and the
// displacement inside within the body's (a weighted mean never leaves its neighbours' range).
// Negative control: two iterations are far from it.
TEST(Equations, Eq2JacobiIterationsReachTheSpringsEquilibrium) {
  mesh::BoxMeshSpec s;
  s.nx = s.ny = s.nz = 5;
  s.perturbation = 0.2;
  s.tag = [](const mesh::Vec3& c) { return c.x() < 1e-12 ? int32_t(mesh::kBody) : int32_t(mesh::kFarField); };
  const mesh::TetMesh m = mesh::TetMesh::build(mesh::box_mesh(s), "box");
  const mesh::Vec3 shift(0.0, 0.0, 0.02);
  auto worst_imbalance = [&](int iterations) {
    motion::SpringAnalogy springs(m, motion::SpringModel::Note, mesh::kBody, iterations, 1000);
    std::vector<mesh::Vec3> x = m.x;
    springs.deform([&](const mesh::Vec3&) -> mesh::Vec3 { return shift; }, x);
    std::vector<mesh::Vec3> force(x.size(), mesh::Vec3::Zero());
    std::vector<double> scale(x.size(), 0.0);
    for (size_t e = 0; e < m.edges.size(); ++e) {
      const auto [a, b] = m.edges[e];
      const double k = springs.stiffness()[e];
      const mesh::Vec3 da = x[a] - m.x[a], db = x[b] - m.x[b];
      force[a] += k * (db - da), force[b] += k * (da - db);
      scale[a] += k * shift.norm(), scale[b] += k * shift.norm();
    }
    std::vector<char> boundary(x.size(), 0);
    for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f)
      for (mesh::Index n : m.face_nodes[f]) boundary[n] = 1;
    double worst = 0.0;
    int free_nodes = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      if (boundary[i]) continue;
      ++free_nodes;
      worst = std::max(worst, force[i].norm() / scale[i]);
      const mesh::Vec3 d = x[i] - m.x[i];
      EXPECT_LE(d.z(), shift.z() * (1 + 1e-12));
      EXPECT_GE(d.z(), -1e-15);
    }
    EXPECT_GT(free_nodes, 10);
    return worst;
  };
  EXPECT_LT(worst_imbalance(3000), 1e-9);
  EXPECT_GT(worst_imbalance(2), 1e-3);
}

// Eq. 9 in one tetrahedron: for nodal values of a linear field the mean is the field at the
// centroid and each face's increment the field's change from the centroid to that face's
// centroid, to round-off; a quadratic field is not reproduced (negative control).
TEST(Equations, Eq9IsExactForALinearField) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  mesh::Vec3 x[4];
  for (auto& p : x) p = {u(rng), u(rng), u(rng)};
  flow::PrimitiveArray a;
  std::array<mesh::Vec3, 5> g;
  for (int v = 0; v < 5; ++v) a[v] = u(rng), g[v] = {u(rng), u(rng), u(rng)};
  for (bool quadratic : {false, true}) {
    auto field = [&](const mesh::Vec3& p) {
      flow::PrimitiveArray w;
      for (int v = 0; v < 5; ++v) w[v] = a[v] + g[v].dot(p) + (quadratic ? p.squaredNorm() : 0.0);
      return w;
    };
    flow::PrimitiveArray w[4];
    for (int i = 0; i < 4; ++i) w[i] = field(x[i]);
    const flow::PrimitiveArray* const p[4] = {&w[0], &w[1], &w[2], &w[3]};
    const flow::PrimitiveArray mean = flow::node_mean(p);
    const mesh::Vec3 centroid = (x[0] + x[1] + x[2] + x[3]) / 4.0;
    double worst = 0.0;
    for (int k = 0; k < 4; ++k) {
      const mesh::Vec3 face_centroid = (x[(k + 1) % 4] + x[(k + 2) % 4] + x[(k + 3) % 4]) / 3.0;
      const flow::PrimitiveArray delta = flow::face_increment(mean, w[k]);
      const flow::PrimitiveArray wf = field(face_centroid), wc = field(centroid);
      for (int v = 0; v < 5; ++v) worst = std::max(worst, std::abs(delta[v] - (wf[v] - wc[v])));
    }
    if (quadratic) {
      EXPECT_GT(worst, 1e-3);
    } else {
      EXPECT_LT(worst, 1e-14);
      const flow::PrimitiveArray wc = field(centroid);
      for (int v = 0; v < 5; ++v) EXPECT_NEAR(mean[v], wc[v], 1e-14);
    }
  }
}

// Eqs. 10-12: minmod takes the smaller magnitude where both arguments share a sign, zero where
// they differ or one vanishes; it is symmetric and odd; and the limited face value
// w_i + minmod(delta, w_j - w_i) never leaves [min(w_i, w_j), max(w_i, w_j)] (no new extremum).
TEST(Equations, Eqs10To12MinmodValuesSymmetryAndBounds) {
  EXPECT_EQ(flow::minmod(2.0, 3.0), 2.0);
  EXPECT_EQ(flow::minmod(3.0, 2.0), 2.0);
  EXPECT_EQ(flow::minmod(-2.0, -3.0), -2.0);
  EXPECT_EQ(flow::minmod(2.0, -3.0), 0.0);
  EXPECT_EQ(flow::minmod(-2.0, 3.0), 0.0);
  EXPECT_EQ(flow::minmod(0.0, 3.0), 0.0);
  EXPECT_EQ(flow::minmod(3.0, 0.0), 0.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 10000; ++i) {
    const double x = u(rng), y = u(rng), wi = u(rng), wj = u(rng);
    EXPECT_EQ(flow::minmod(x, y), flow::minmod(y, x));
    EXPECT_EQ(flow::minmod(-x, -y), -flow::minmod(x, y));
    EXPECT_LE(std::abs(flow::minmod(x, y)), std::min(std::abs(x), std::abs(y)));
    const double face = wi + flow::minmod(x, wj - wi);
    EXPECT_GE(face, std::min(wi, wj) - 1e-15);
    EXPECT_LE(face, std::max(wi, wj) + 1e-15);
  }
}

// Eq. 13 on a decaying moment: it holds first at the step where, over the last `window` steps,
// the moment's rate and the moment itself are both within their tolerances, found here from
// the definition.
TEST(Equations, Eq13HoldsAtTheFirstStepWithSmallRateAndMoment) {
  const double dt = 0.2;
  auto cm = [](double t) { return 2e-3 * std::exp(-0.15 * t) * std::cos(0.9 * t); };
  dynamics::TrimSettings s;
  s.band = false, s.window = 5, s.rate_tol = 1e-4, s.cm_tol = 5e-5;
  dynamics::TrimCriterion criterion(s);
  int first_criterion = -1, first_definition = -1;
  for (int n = 1; n <= 2000; ++n) {
    const double t = n * dt;
    if (criterion.add(t, cm(t), 20.0) && first_criterion < 0) first_criterion = n;
    if (n > s.window && first_definition < 0) {
      const double rate = (cm(t) - cm(t - s.window * dt)) / (s.window * dt);
      if (std::abs(rate) <= s.rate_tol && std::abs(cm(t)) <= s.cm_tol) first_definition = n;
    }
  }
  ASSERT_GT(first_definition, s.window);
  EXPECT_EQ(first_criterion, first_definition);
  EXPECT_LT(first_definition, 2000);
}
