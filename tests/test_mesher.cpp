// The CGAL mesher's contract on the reference capsule: counts near the note's mesh, quality,
// body fit, tags and orientation, volume, level ratios, and bit-for-bit determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numeric>

#include "boundary_checks.hpp"
#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "mesh/quality.hpp"

using namespace ft;

namespace {
io::Case capsule_case(const std::string& level) { return io::reference_capsule_case(level); }

struct Meshed {
  mesh::RawMesh raw;
  mesh::TetMesh mesh;
};

// Each level is meshed once for all tests.
const Meshed& meshed(const std::string& level) {
  static std::map<std::string, Meshed> cache;
  auto it = cache.find(level);
  if (it == cache.end()) {
    const io::Case c = capsule_case(level);
    mesh::RawMesh raw = meshgen::generate_mesh(c);
    mesh::TetMesh m = mesh::TetMesh::build(raw, level);
    it = cache.emplace(level, Meshed{std::move(raw), std::move(m)}).first;
  }
  return it->second;
}
}  // namespace

TEST(Mesher, IsDeterministicBitForBit) {
  const io::Case c = capsule_case("coarse");
  const mesh::RawMesh again = meshgen::generate_mesh(c);
  const mesh::RawMesh& first = meshed("coarse").raw;
  ASSERT_EQ(first.nodes.size(), again.nodes.size());
  EXPECT_EQ(first.nodes, again.nodes);
  EXPECT_EQ(first.tets, again.tets);
  EXPECT_EQ(first.boundary_faces, again.boundary_faces);
  EXPECT_EQ(first.boundary_tags, again.boundary_tags);
}

TEST(Mesher, MediumIsCloseToTheNotesMesh) {
  const mesh::TetMesh& m = meshed("medium").mesh;
  EXPECT_NEAR(m.n_nodes() / 19970.0, 1.0, 0.15) << m.n_nodes() << " nodes";
  EXPECT_NEAR(m.n_cells() / 104868.0, 1.0, 0.15) << m.n_cells() << " cells";
}

TEST(Mesher, MediumQualityAndBodyFit) {
  const io::Case c = capsule_case("medium");
  const auto body = meshgen::body_from_case(c);
  const mesh::TetMesh& m = meshed("medium").mesh;
  const mesh::QualitySummary q = mesh::mesh_quality(m);
  EXPECT_GE(q.min_dihedral_deg, 12.0);
  EXPECT_LE(q.max_dihedral_deg, 170.0);
  EXPECT_GT(q.min_radius_ratio, 0.05);
  EXPECT_GT(q.min_volume, 0.0);
  EXPECT_EQ(m.reoriented_cells, 0);
  const meshgen::BodyFit fit = meshgen::body_fit(m, body, meshgen::mesher_options_from_case(c));
  EXPECT_LE(fit.max_vertex_error, 1e-3);
  EXPECT_NEAR(fit.surface_area / body.surface_area(), 1.0, 5e-3);
  EXPECT_NEAR(fit.enclosed_volume / body.volume(), 1.0, 5e-3);
}

TEST(Mesher, MediumVolumeAndClosedCells) {
  const io::Case c = capsule_case("medium");
  const auto body = meshgen::body_from_case(c);
  const mesh::TetMesh& m = meshed("medium").mesh;
  const double R = c.mesh.farfield_radius;
  const double exact = 4.0 / 3.0 * M_PI * R * R * R - body.volume();
  const double total = std::accumulate(m.volume.begin(), m.volume.end(), 0.0);
  EXPECT_NEAR(total / exact, 1.0, 5e-3) << "mesh " << total << ", analytic " << exact;
  double worst = 0;
  for (mesh::Index cell = 0; cell < m.n_cells(); ++cell) {
    mesh::Vec3 sum = mesh::Vec3::Zero();
    double scale = 0;
    for (mesh::Index f : m.cell_faces[cell]) {
      sum += (m.face_owner[f] == cell ? 1.0 : -1.0) * m.face_area[f];
      scale = std::max(scale, m.face_area[f].norm());
    }
    worst = std::max(worst, sum.norm() / scale);
  }
  EXPECT_LT(worst, 1e-13);
}

TEST(Mesher, BoundaryIsTaggedAndPointsOutOfTheFluid) {
  expect_tagged_boundary_out_of_the_fluid(meshed("coarse").mesh, capsule_case("coarse"));
}

TEST(Mesher, EachLevelAboutDoublesTheCells) {
  const double coarse = meshed("coarse").mesh.n_cells();
  const double medium = meshed("medium").mesh.n_cells();
  const double fine = meshed("fine").mesh.n_cells();
  EXPECT_NEAR(medium / coarse, 2.0, 0.4) << coarse << " -> " << medium;
  EXPECT_NEAR(fine / medium, 2.0, 0.4) << medium << " -> " << fine;
}

TEST(Mesher, OutflowPlaneCutsTheDomainThroughACone) {
  const io::Case c = io::parse_case(R"({"geometry": {"body": "cone", "cone": {"half_angle_deg": 20, "length": 1.0},
      "center_of_gravity": [0.5, 0, 0]}, "flow": {"reference_velocity": "freestream"},
      "mesh": {"level": "coarse", "farfield_radius": 2.0, "outflow_plane_x": 0.9, "wall_size": 0.03,
               "growth": 0.15, "max_size": 0.3, "farfield_facet_size": 0.25}})",
                                    "cut_cone.json");
  const auto body = meshgen::body_from_case(c);
  const auto opt = meshgen::mesher_options_from_case(c);
  const mesh::TetMesh m = mesh::TetMesh::build(meshgen::generate_mesh(c), "cut cone");
  double max_x = -1e300, plane_area = 0;
  for (const auto& x : m.x) max_x = std::max(max_x, x.x());
  EXPECT_LE(max_x, 0.9 + 1e-7);
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f)
    if (std::abs(m.face_centroid[f].x() - 0.9) < 1e-6) {
      EXPECT_EQ(m.boundary_tag[f - m.n_interior_faces], mesh::kFarField);
      plane_area += m.face_area[f].norm();
    }
  // The plane's annulus between the cone and the sphere (less the segments the rim's chords cut off).
  const double r_cut = 0.9 * std::tan(20 * M_PI / 180), rim2 = 4.0 - 0.4 * 0.4;
  EXPECT_NEAR(plane_area / (M_PI * (rim2 - r_cut * r_cut)), 1.0, 0.03);
  const meshgen::BodyFit fit = meshgen::body_fit(m, body, opt);
  const meshgen::ExactDomain exact = meshgen::exact_domain(body, opt);
  EXPECT_LE(fit.max_vertex_error, 1e-6);
  EXPECT_NEAR(fit.surface_area / exact.body_area, 1.0, 5e-3);
  EXPECT_NEAR(fit.enclosed_volume / exact.body_volume, 1.0, 5e-3);
  double fluid = 0;
  for (double v : m.volume) fluid += v;
  EXPECT_NEAR(fluid / exact.fluid_volume, 1.0, 0.02);
}

// The shoulder zone gives the shoulder arc the edges asked for, divided by the level's scale (at a
// scale above the coarse level's, to keep the test short: the coarse level with 21 edges is
// measured in docs/findings, 18.4 edges and 13.7 deg); without it the wall size spans the arc with
// a few edges.
TEST(Mesher, ShoulderZoneSpansTheArcWithTheEdgesAskedFor) {
  const io::Case c = io::parse_case(R"({"mesh": {"level": "custom", "size_scale": 2.0, "shoulder_edges": 24,
      "shoulder_growth": 0.4}, "flow": {"reference_velocity": "freestream"}})",
                                    "shoulder.json");
  const mesh::TetMesh m = mesh::TetMesh::build(meshgen::generate_mesh(c), "shoulder zone");
  const double along = *meshgen::shoulder_edges_along(m, c);
  EXPECT_GE(along, 24 / 2.0);
  EXPECT_LE(along, 1.6 * 24 / 2.0);
  const double without = *meshgen::shoulder_edges_along(meshed("coarse").mesh, capsule_case("coarse"));
  EXPECT_LT(without, 5.0);
}

// ODT smoothing (mesh.odt_iterations) runs a fixed number of sweeps with no time limit, so the
// mesh stays the same bits from run to run; it moves the vertices (the mesh differs from the
// unsmoothed one, the negative control) and leaves valid cells. Whether it lifts the
// worst cell depends on the level (docs/findings: 15.0 deg on the resolved study's levels, not at
// this scale), which the mesh study's verdict checks.
TEST(Mesher, OdtSmoothingIsDeterministicAndMovesTheVertices) {
  auto smoothed = [](int sweeps) {
    return meshgen::generate_mesh(
        io::parse_case(R"({"mesh": {"level": "custom", "size_scale": 3.0, "odt_iterations": )" +
                           std::to_string(sweeps) + R"(}, "flow": {"reference_velocity": "freestream"}})",
                       "odt.json"));
  };
  const mesh::RawMesh a = smoothed(5), b = smoothed(5), none = smoothed(0);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_NE(a.nodes, none.nodes);
  const mesh::TetMesh m = mesh::TetMesh::build(a, "odt");
  const mesh::QualitySummary q = mesh::mesh_quality(m);
  EXPECT_GT(q.min_volume, 0.0);
  EXPECT_GE(q.min_dihedral_deg, 5.0);
  std::cout << m.n_cells() << " cells, min dihedral " << q.min_dihedral_deg << " deg after 5 sweeps\n";
}
