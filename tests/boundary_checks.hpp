#pragma once
// A generated capsule mesh's boundary, whichever mesher made it: every boundary face tagged body
// or far field, body faces on the body and pointing into it (out of the fluid), far-field faces
// on the sphere and pointing out.
#include <gtest/gtest.h>

#include "case_geometry.hpp"

inline void expect_tagged_boundary_out_of_the_fluid(const ft::mesh::TetMesh& m, const ft::CaseOptions& c) {
  using namespace ft;
  const auto body = meshgen::body_from_case(c);
  const mesh::Vec3 centre = c.geometry.center_of_gravity;
  ASSERT_GT(m.count_boundary_faces(mesh::kBody), 1000);
  ASSERT_GT(m.count_boundary_faces(mesh::kFarField), 500);
  EXPECT_EQ(m.count_boundary_faces(mesh::kBody) + m.count_boundary_faces(mesh::kFarField), m.n_boundary_faces());
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
    const mesh::Vec3& x = m.face_centroid[f];
    if (m.boundary_tag[f - m.n_interior_faces] == mesh::kBody) {
      ASSERT_LT(std::abs(body.signed_distance(x)), 0.01) << "body face " << f;
      ASSERT_LT(m.face_area[f].dot(body.outward_normal(x)), 0.0) << "body face " << f;
    } else {
      ASSERT_NEAR((x - centre).norm(), c.mesh.farfield_radius, 0.05) << "far-field face " << f;
      ASSERT_GT(m.face_area[f].dot(x - centre), 0.0) << "far-field face " << f;
    }
  }
}
