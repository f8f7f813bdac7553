#include "case_geometry.hpp"

#include <cmath>
#include <vector>

#include "shapes.hpp"

namespace ft::meshgen {

geom::AxisymmetricBody body_from_case(const io::Case& c) {
  const auto& g = c.geometry;
  if (g.body == "sphere") return geom::make_sphere(g.sphere_radius);
  if (g.body == "cone") return geom::make_sharp_cone(g.sharp_cone_half_angle_deg, g.sharp_cone_length);
  geom::CapsuleParams p;
  p.nose_radius = g.nose_radius;
  p.max_radius = g.max_radius;
  p.shoulder_radius = g.shoulder_radius;
  p.cone_half_angle_deg = g.cone_half_angle_deg;
  p.cone_length = g.cone_length;
  p.aft = g.aft == "flat" ? geom::CapsuleParams::Aft::Flat : geom::CapsuleParams::Aft::TangentSphere;
  try {
    return geom::make_capsule(p);
  } catch (const std::invalid_argument& e) {
    throw io::CaseError(c.source + ": section \"geometry.capsule\": " + e.what());
  }
}

MesherOptions mesher_options_from_case(const io::Case& c) {
  MesherOptions o;
  o.farfield_centre = c.geometry.center_of_gravity;
  o.farfield_radius = c.mesh.farfield_radius;
  o.sizing.wall_size = c.mesh.wall_size;
  o.sizing.growth = c.mesh.growth;
  o.sizing.max_size = c.mesh.max_size;
  o.sizing.farfield_facet_size = c.mesh.farfield_facet_size;
  o.sizing.surface_tolerance = c.mesh.surface_tolerance;
  o.sizing.scale = c.mesh.size_scale;
  o.sliver_bound_deg = c.mesh.sliver_bound_deg;
  return o;
}

BodyFit body_fit(const mesh::TetMesh& m, const geom::AxisymmetricBody& body) {
  BodyFit fit;
  std::vector<char> seen(m.x.size(), 0);
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
    if (m.boundary_tag[f - m.n_interior_faces] != mesh::kBody) continue;
    // Body faces point out of the fluid, into the body: the body's outward normal is -S.
    fit.surface_area += m.face_area[f].norm();
    fit.enclosed_volume -= m.face_centroid[f].dot(m.face_area[f]) / 3.0;
    for (mesh::Index n : m.face_nodes[f]) {
      if (seen[n]) continue;
      seen[n] = 1;
      ++fit.body_vertices;
      fit.max_vertex_error = std::max(fit.max_vertex_error, std::abs(body.signed_distance(m.x[n])));
    }
  }
  return fit;
}

}  // namespace ft::meshgen
