// The solver's mesh data structures: closed cells, positive volumes, consistent adjacency,
// renumbering for locality, and clear errors for invalid meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "mesh/box_mesh.hpp"
#include "mesh/quality.hpp"
#include "mesh/tet_mesh.hpp"

using namespace ft::mesh;

namespace {
RawMesh perturbed_box(int n = 6) {
  BoxMeshSpec s;
  s.nx = s.ny = s.nz = n;
  s.perturbation = 0.2;  // (0.3 tangles a 10^3 box: TetMesh::build refuses it)
  s.tag = [](const Vec3& c) { return c.x() < 1e-12 ? int32_t(kBody) : int32_t(kFarField); };
  return box_mesh(s);
}

std::string build_error(RawMesh raw) {
  try {
    TetMesh::build(std::move(raw), "test.msh");
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(TetMesh, CountsAndTopologyOfABox) {
  const int n = 5;
  const TetMesh m = TetMesh::build(perturbed_box(n), "box");
  EXPECT_EQ(m.n_cells(), 6 * n * n * n);
  EXPECT_EQ(m.n_nodes(), (n + 1) * (n + 1) * (n + 1));
  EXPECT_EQ(m.n_boundary_faces(), 12 * n * n);
  EXPECT_EQ(2 * m.n_interior_faces + m.n_boundary_faces(), 4 * m.n_cells());
  EXPECT_EQ(m.count_boundary_faces(kBody), 2 * n * n);
  // Euler characteristic of a ball: V - E + F - C = 1.
  EXPECT_EQ(m.n_nodes() - Index(m.edges.size()) + m.n_faces() - m.n_cells(), 1);
}

TEST(TetMesh, EveryCellIsClosedAndPositive) {
  const TetMesh m = TetMesh::build(perturbed_box(), "box");
  double total = 0, worst = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    ASSERT_GT(m.volume[c], 0.0) << "cell " << c;
    total += m.volume[c];
    Vec3 sum = Vec3::Zero();
    double scale = 0;
    for (Index f : m.cell_faces[c]) {
      ASSERT_GE(f, 0);
      const double sign = m.face_owner[f] == c ? 1.0 : -1.0;
      ASSERT_TRUE(m.face_owner[f] == c || m.face_neighbour[f] == c);
      sum += sign * m.face_area[f];
      scale = std::max(scale, m.face_area[f].norm());
    }
    worst = std::max(worst, sum.norm() / scale);
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_NEAR(total, 1.0, 1e-13);
}

TEST(TetMesh, FaceAreaVectorsPointOutOfTheOwner) {
  const TetMesh m = TetMesh::build(perturbed_box(), "box");
  for (Index f = 0; f < m.n_faces(); ++f) {
    const Vec3 out = m.face_centroid[f] - m.cell_centroid[m.face_owner[f]];
    ASSERT_GT(out.dot(m.face_area[f]), 0.0) << "face " << f;
    if (f < m.n_interior_faces)
      ASSERT_LT(m.face_owner[f], m.face_neighbour[f]);
    else
      ASSERT_EQ(m.face_neighbour[f], -1);
  }
  // Boundary faces are sorted by tag, then owner.
  EXPECT_TRUE(std::is_sorted(m.boundary_tag.begin(), m.boundary_tag.end()));
}

TEST(TetMesh, AdjacencyIsConsistent) {
  const TetMesh m = TetMesh::build(perturbed_box(), "box");
  ASSERT_EQ(Index(m.node_cell_offset.size()), m.n_nodes() + 1);
  for (Index n = 0; n < m.n_nodes(); ++n)
    for (Index k = m.node_cell_offset[n]; k < m.node_cell_offset[n + 1]; ++k) {
      const auto& t = m.cell_nodes[m.node_cells[k]];
      ASSERT_NE(std::find(t.begin(), t.end(), n), t.end());
    }
  EXPECT_EQ(m.node_cell_offset.back(), 4 * m.n_cells());
  EXPECT_TRUE(std::is_sorted(m.edges.begin(), m.edges.end()));
  EXPECT_EQ(std::adjacent_find(m.edges.begin(), m.edges.end()), m.edges.end());
}

TEST(TetMesh, ReorientsNegativeCellsAndCountsThem) {
  RawMesh raw = perturbed_box(3);
  for (size_t c = 0; c < raw.tets.size(); c += 2) std::swap(raw.tets[c][0], raw.tets[c][1]);
  const TetMesh m = TetMesh::build(raw, "box");
  EXPECT_EQ(m.reoriented_cells, Index((raw.tets.size() + 1) / 2));
  for (double v : m.volume) EXPECT_GT(v, 0.0);
}

// Nodes moved through a face of their cells: each cell still has positive volume once
// reoriented, but two of them overlap across a face. Refused, naming both cells.
TEST(TetMesh, ATangledMeshIsRefused) {
  BoxMeshSpec s;
  s.nx = s.ny = s.nz = 10;
  s.perturbation = 0.3;
  const std::string e = build_error(box_mesh(s));
  EXPECT_NE(e.find("the mesh is tangled"), std::string::npos) << e;
  EXPECT_NE(e.find("cells "), std::string::npos) << e;
  s.perturbation = 0.2;
  EXPECT_EQ(build_error(box_mesh(s)), "");
}

TEST(TetMesh, RenumberingImprovesLocality) {
  RawMesh raw = perturbed_box(10);
  std::mt19937 rng(5);
  std::shuffle(raw.tets.begin(), raw.tets.end(), rng);
  auto spread = [](const TetMesh& m) {
    double s = 0;
    for (Index f = 0; f < m.n_interior_faces; ++f) s += m.face_neighbour[f] - m.face_owner[f];
    return s / m.n_interior_faces;
  };
  const TetMesh plain = TetMesh::build(raw, "box", false);
  const TetMesh sorted = TetMesh::build(raw, "box", true);
  EXPECT_EQ(plain.n_faces(), sorted.n_faces());
  const double vp = std::accumulate(plain.volume.begin(), plain.volume.end(), 0.0);
  const double vs = std::accumulate(sorted.volume.begin(), sorted.volume.end(), 0.0);
  EXPECT_NEAR(vp, vs, 1e-12);
  EXPECT_LT(spread(sorted), 0.1 * spread(plain))
      << "mean owner-neighbour distance " << spread(sorted) << " vs " << spread(plain);
}

TEST(TetMesh, RoundTripsThroughTheInterchangeForm) {
  const TetMesh a = TetMesh::build(perturbed_box(4), "box");
  const TetMesh b = TetMesh::build(a.to_raw(), "again");
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.cell_nodes, b.cell_nodes);
  EXPECT_EQ(a.face_nodes, b.face_nodes);
  EXPECT_EQ(a.boundary_tag, b.boundary_tag);
}

TEST(TetMesh, InvalidMeshesGetErrorsThatNameTheProblem) {
  RawMesh raw = perturbed_box(3);
  RawMesh bad = raw;
  bad.tets[7][2] = 100000;
  EXPECT_NE(build_error(bad).find("cell 7 refers to node 100000"), std::string::npos) << build_error(bad);
  bad = raw;
  bad.nodes[3].y() = std::nan("");
  EXPECT_NE(build_error(bad).find("node 3 has a non-finite coordinate"), std::string::npos);
  bad = raw;
  bad.tets[4][3] = bad.tets[4][0];
  EXPECT_NE(build_error(bad).find("cell 4 repeats node"), std::string::npos);
  bad = raw;
  bad.nodes[bad.tets[0][3]] = (bad.nodes[bad.tets[0][0]] + bad.nodes[bad.tets[0][1]] + bad.nodes[bad.tets[0][2]]) / 3.0;
  EXPECT_NE(build_error(bad).find("is degenerate"), std::string::npos) << build_error(bad);
  bad = raw;
  bad.boundary_faces.resize(bad.boundary_faces.size() - 3);
  bad.boundary_tags.resize(bad.boundary_tags.size() - 3);
  const std::string untagged = build_error(bad);
  EXPECT_NE(untagged.find("3 boundary faces carry no boundary tag"), std::string::npos) << untagged;
  EXPECT_NE(untagged.find("test.msh"), std::string::npos);
  bad = raw;
  bad.tets.push_back(bad.tets[0]);  // a third cell on the faces of cell 0
  std::swap(bad.tets.back()[0], bad.tets.back()[1]);
  const std::string dup = build_error(bad);
  EXPECT_NE(dup.find("not manifold"), std::string::npos) << dup;
  bad = raw;
  const auto& t = bad.tets[0];
  bad.boundary_faces.push_back({t[0], t[1], t[2]});  // an interior face, tagged
  bad.boundary_tags.push_back(kBody);
  const std::string interior = build_error(bad);
  EXPECT_TRUE(interior.find("is not on the boundary") != std::string::npos ||
              interior.find("listed twice") != std::string::npos)
      << interior;
  bad = raw;
  bad.tets.clear();
  EXPECT_NE(build_error(bad).find("no tetrahedra"), std::string::npos);
}

TEST(Quality, RegularTetAndSlivers) {
  const double s = 1.0 / std::sqrt(2.0);
  const TetQuality reg = tet_quality({1, 0, -s}, {-1, 0, -s}, {0, 1, s}, {0, -1, s});
  EXPECT_NEAR(reg.min_dihedral_deg, std::acos(1.0 / 3.0) * 180 / M_PI, 1e-10);
  EXPECT_NEAR(reg.max_dihedral_deg, reg.min_dihedral_deg, 1e-10);
  EXPECT_NEAR(std::abs(reg.radius_ratio), 1.0, 1e-12);
  // A sliver: four nearly coplanar points on a square.
  const TetQuality sliver = tet_quality({0, 0, 0}, {1, 0, 0}, {1, 1, 0.01}, {0, 1, 0});
  EXPECT_LT(sliver.min_dihedral_deg, 2.0);
  EXPECT_GT(sliver.max_dihedral_deg, 178.0);
  EXPECT_LT(std::abs(sliver.radius_ratio), 0.05);
  // The box mesh's Kuhn tets: all dihedral angles 45, 60 or 90 degrees.
  BoxMeshSpec b;
  const QualitySummary q = mesh_quality(TetMesh::build(box_mesh(b), "box"));
  EXPECT_NEAR(q.min_dihedral_deg, 45.0, 1e-9);
  EXPECT_NEAR(q.max_dihedral_deg, 90.0, 1e-9);
}
