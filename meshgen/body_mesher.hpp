#pragma once
// Tetrahedral mesh of the fluid region between an axisymmetric body and a spherical far field
// (optionally cut by an outflow plane x = const),
// by CGAL Mesh_3 (implemented in one translation unit, cgal_mesher.cpp, the only one that
// includes CGAL). Boundary triangles are tagged body / farfield and oriented out of the fluid.
#include <optional>
#include <string>

#include "axisymmetric_body.hpp"
#include "mesh/raw_mesh.hpp"

namespace ft::meshgen {

// Mesh size h(p) = scale * min(max_size, wall_size + growth * d(p)), d the distance to the body.
// Sizes are Mesh_3's bounds: the radius of a facet's surface Delaunay ball and of a cell's
// circumsphere (edges come out about 1.5 times longer).
// Optionally no larger than refine_size inside the ball (refine_centre, refine_radius): local
// refinement, e.g. round a bow shock.
struct Sizing {
  double wall_size = 0.028, growth = 0.17, max_size = 0.5;
  Eigen::Vector3d refine_centre{0, 0, 0};
  double refine_radius = 0, refine_size = 0;  // radius 0: none; the size scales with scale
  double farfield_facet_size = 0.3;   // facet size bound on the far-field sphere at scale 1
  double surface_tolerance = 0.0015;  // facet-to-body distance at scale 1 (scales with scale^2)
  double scale = 1.0;
  double at_distance(double d) const;
  double at(const Eigen::Vector3d& p, double d) const;  // at point p, distance d from the body
};

struct MesherOptions {
  Eigen::Vector3d farfield_centre{0, 0, 0};  // the centre of gravity
  double farfield_radius = 5.0;
  Sizing sizing;
  double sliver_bound_deg = 15.0;  // perturbation + exudation target (no time limit: deterministic)
  // Cut the domain at the plane x = this (an outflow boundary, tagged far field). The body must
  // then be the one clipped at the plane (AxisymmetricBody::clipped_at), whose cut circle is a
  // feature.
  std::optional<double> outflow_plane_x;
};

struct MesherTimings {
  double refine_seconds = 0, optimise_seconds = 0, extract_seconds = 0;
  size_t boundary_faces_off_surface = 0;  // boundary faces Mesh_3 did not put in its surface
  std::string cache_file;  // generate_mesh: the mesh cache's file it was read from (else empty)
};

mesh::RawMesh mesh_fluid_domain(const geom::AxisymmetricBody& body, const MesherOptions& opt,
                                MesherTimings* timings = nullptr);

}  // namespace ft::meshgen
