// Solution-adaptive sizing (meshgen/adaptation.hpp) and the size field the mesher follows
// (meshgen/size_field.hpp), on box meshes: interpolation, file round trip, the recovered
// Hessian, the target count, the bounds and the grading, the body's sizes from a wall scalar;
// and the case key's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "adaptation.hpp"
#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "mesh/box_mesh.hpp"
#include "scratch_folder.hpp"
#include "size_field.hpp"

using namespace ft;

namespace {
mesh::RawMesh box(int n, double perturbation) {
  mesh::BoxMeshSpec s;
  s.nx = s.ny = s.nz = n;
  s.perturbation = perturbation;
  return mesh::box_mesh(s);
}
double linear(const mesh::Vec3& x) { return 0.1 + 0.2 * x.x() + 0.3 * x.y() + 0.1 * x.z(); }
std::string temp_path(const std::string& name) {
  static const test::ScratchFolder scratch("adaptation");
  return (scratch / name).string();
}
}  // namespace

TEST(SizeField, InterpolatesALinearFieldExactlyAndReadsBackTheSame) {
  const mesh::RawMesh raw = box(6, 0.3);
  std::vector<double> h;
  for (const auto& x : raw.nodes) h.push_back(linear(x));
  const meshgen::SizeField field(raw, h, true, "{}", "box");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<mesh::Vec3> points;
  for (int i = 0; i < 200; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  for (const auto& p : points) EXPECT_NEAR(field.at(p), linear(p), 1e-12) << p.transpose();
  // Outside the domain: the value at a point of the boundary cell the walk stopped in, within
  // the field's range there (not extrapolated).
  const double outside = field.at({1.3, 0.5, 0.5});
  EXPECT_GE(outside, linear({1, 0, 0}) - 1e-12);
  EXPECT_LE(outside, linear({1, 1, 1}) + 1e-12);

  const std::string path = temp_path("size_field.bin");
  field.write(path);
  const meshgen::SizeField back = meshgen::SizeField::read(path);
  EXPECT_TRUE(back.refine_only());
  for (const auto& p : points) EXPECT_EQ(back.at(p), field.at(p));
  // A size that is not positive is refused, naming the node.
  h[7] = 0.0;
  try {
    meshgen::SizeField bad(raw, h, false, "{}", "bad box");
    FAIL() << "a zero size was accepted";
  } catch (const mesh::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("bad box: node 7"), std::string::npos) << e.what();
  }
}

TEST(Adaptation, TheRecoveredHessianIsTheCurvatureOfAQuadraticAndZeroForALinearField) {
  const mesh::TetMesh m = mesh::TetMesh::build(box(12, 0.0), "box", false);
  std::vector<double> quadratic, lin;
  for (const auto& c : m.cell_centroid) quadratic.push_back(c.x() * c.x()), lin.push_back(linear(c));
  const auto q = meshgen::node_hessian(m, {quadratic});
  const auto l = meshgen::node_hessian(m, {lin});
  int interior = 0;
  for (mesh::Index n = 0; n < m.n_nodes(); ++n) {
    const auto& x = m.x[size_t(n)];
    if (x.minCoeff() < 0.25 || x.maxCoeff() > 0.75) continue;  // one-sided near the boundary
    ++interior;
    EXPECT_NEAR(q[size_t(n)], 2.0, 1e-9) << x.transpose();
    EXPECT_LT(l[size_t(n)], 1e-9) << x.transpose();
  }
  EXPECT_GT(interior, 100);
}

TEST(Adaptation, SizesMeetTheTargetCountTheBoundsTheGradingAndTheCap) {
  const mesh::TetMesh m = mesh::TetMesh::build(box(14, 0.2), "box", false);
  // A smeared shock at x = 0.5 and the background's bound, coarser towards x = 1.
  std::vector<double> shock, made_with;
  for (const auto& c : m.cell_centroid) {
    shock.push_back(std::tanh((c.x() - 0.5) / 0.05));
    made_with.push_back(0.05 + 0.05 * c.x());
  }
  for (bool coarsen : {true, false}) {
    meshgen::AdaptationOptions opt;
    opt.target_cells = 3.0 * m.n_cells();
    opt.min_size = 0.01, opt.max_size = 0.2, opt.gradation = 0.3, opt.coarsen = coarsen;
    const auto s = meshgen::hessian_sizes(m, meshgen::node_hessian(m, {shock}), made_with, opt);
    EXPECT_NEAR(s.expected_cells / opt.target_cells, 1.0, 1e-3) << "coarsen " << coarsen;
    const std::vector<double> cap = meshgen::cell_to_node_average(m, made_with);
    double at_shock = 1e9, far = 0;
    for (mesh::Index n = 0; n < m.n_nodes(); ++n) {
      const double h = s.node_size[size_t(n)];
      EXPECT_GE(h, opt.min_size - 1e-15);
      EXPECT_LE(h, opt.max_size + 1e-15);
      if (!coarsen) {
        EXPECT_LE(h, cap[size_t(n)] + 1e-15);
      }
      const double x = m.x[size_t(n)].x();
      if (std::abs(x - 0.5) < 0.04) at_shock = std::min(at_shock, h);
      if (x < 0.1) far = std::max(far, h);
    }
    // Refined at the shock: against the smooth region's size, or (refining only) the cap there.
    const double reference = coarsen ? far : 0.05 + 0.05 * 0.5;
    EXPECT_LT(at_shock, 0.6 * reference) << "the shock is not refined (coarsen " << coarsen << ")";
    for (const auto& e : m.edges) {
      const double l = (m.x[size_t(e[0])] - m.x[size_t(e[1])]).norm();
      const double a = s.node_size[size_t(e[0])], b = s.node_size[size_t(e[1])];
      // the cap's own grading is the background's (0.05 per unit length here, below 0.3)
      EXPECT_LE(std::abs(a - b), opt.gradation * l + 1e-12);
    }
  }
}

TEST(Adaptation, BodySizesMeetTheFaceTargetWhereTheWallScalarBendsAndStayOffTheRest) {
  // The face z = 0 is the body; the wall scalar bends across the band 0.3 < x < 0.7 there (a
  // shoulder's expansion) and is all but flat elsewhere.
  mesh::BoxMeshSpec spec;
  spec.nx = spec.ny = spec.nz = 14;
  spec.perturbation = 0.2;
  spec.tag = [](const mesh::Vec3& c) { return int32_t(c.z() < 1e-9 ? mesh::kBody : mesh::kFarField); };
  const mesh::TetMesh m = mesh::TetMesh::build(mesh::box_mesh(spec), "box", false);
  std::vector<double> wall, made_with(size_t(m.n_cells()), 0.08);
  for (const auto& c : m.cell_centroid) wall.push_back(std::tanh((c.x() - 0.5) / 0.08) + 0.1 * c.y());
  const std::vector<double> lambda = meshgen::node_hessian(m, {wall});
  const double min_size = 0.01, target = 3.0;
  long background = 0;
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f)
    background += m.boundary_tag[size_t(f - m.n_interior_faces)] == mesh::kBody;
  const auto b = meshgen::body_sizes(m, lambda, made_with, target * double(background), min_size);
  EXPECT_EQ(b.background_faces, background);
  EXPECT_NEAR(b.expected_faces / (target * double(background)), 1.0, 1e-3);
  double in_band = 1e9, away = 0;
  long on_body = 0;
  for (mesh::Index n = 0; n < m.n_nodes(); ++n) {
    const double h = b.node_size[size_t(n)];
    const auto& x = m.x[size_t(n)];
    if (x.z() > 1e-9) {
      EXPECT_TRUE(std::isinf(h)) << "a node off the body has a body size: " << x.transpose();
      continue;
    }
    ++on_body;
    EXPECT_GE(h, min_size - 1e-15);
    EXPECT_LE(h, 0.08 + 1e-15);  // never above the background's bound
    if (std::abs(x.x() - 0.5) < 0.15) in_band = std::min(in_band, h);
    if (x.x() < 0.15 || x.x() > 0.85) away = std::max(away, h);
  }
  EXPECT_GT(on_body, 100);
  EXPECT_LT(in_band, 0.5 * away) << "the band where the wall scalar bends is not refined more than the flat parts";
  // No more faces than the background has: nothing to refine (the count's negative control).
  const auto none = meshgen::body_sizes(m, lambda, made_with, 0.5 * double(background), min_size);
  EXPECT_EQ(none.nodes_refined, 0);
  // hessian_sizes' node bound carries the body's sizes into the volume through the grading.
  meshgen::AdaptationOptions opt;
  opt.target_cells = 1.0;  // the volume's own indicator asks for nothing
  opt.min_size = min_size, opt.max_size = 0.08, opt.gradation = 0.3, opt.node_bound = b.node_size;
  const auto v = meshgen::hessian_sizes(m, std::vector<double>(size_t(m.n_nodes()), 0.0), made_with, opt);
  for (mesh::Index n = 0; n < m.n_nodes(); ++n) EXPECT_LE(v.node_size[size_t(n)], b.node_size[size_t(n)] + 1e-15);
  EXPECT_GT(v.nodes_graded, 0);
}

TEST(Adaptation, TheSizeFieldKeyNamesItselfAndItsFile) {
  const std::string missing = temp_path("no_such_field.bin");
  const io::Case c =
      io::parse_case(R"({"mesh": {"size_field": ")" + missing + R"("}, "flow": {"reference_velocity": "freestream"}})",
                     "adapted.json");
  try {
    meshgen::mesher_options_from_case(c);
    FAIL() << "a missing size field was accepted";
  } catch (const io::CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("key \"mesh.size_field\""), std::string::npos) << what;
    EXPECT_NE(what.find(missing), std::string::npos) << what;
  }
  try {
    io::parse_case(
        R"({"mesh": {"size_field": "f.bin", "file": "m.ftm"}, "flow": {"reference_velocity": "freestream"}})",
        "both.json");
    FAIL() << "a size field beside a mesh file was accepted";
  } catch (const io::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.size_field"), std::string::npos) << e.what();
  }
}
