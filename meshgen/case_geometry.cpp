#include "case_geometry.hpp"

#include <cmath>
#include <vector>

#include "shapes.hpp"

namespace ft::meshgen {

namespace {
geom::AxisymmetricBody whole_body_from_case(const io::Case& c) {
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
}  // namespace

geom::AxisymmetricBody body_from_case(const io::Case& c) {
  geom::AxisymmetricBody body = whole_body_from_case(c);
  if (!c.mesh.outflow_plane_x) return body;
  const double x = *c.mesh.outflow_plane_x;
  if (!(x > body.x_min() && x < body.x_max()))
    throw io::CaseError(c.source + ": key \"mesh.outflow_plane_x\": the plane x = " + std::to_string(x) +
                        " must cut the body (x between " + std::to_string(body.x_min()) + " and " +
                        std::to_string(body.x_max()) + ")");
  const double dx = x - c.geometry.center_of_gravity.x();
  if (!(std::abs(dx) < 0.9 * c.mesh.farfield_radius))
    throw io::CaseError(c.source + ": key \"mesh.outflow_plane_x\": the plane x = " + std::to_string(x) +
                        " must cut the far-field sphere well inside (|x - x_cg| < 0.9 mesh.farfield_radius)");
  return body.clipped_at(x);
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
  o.outflow_plane_x = c.mesh.outflow_plane_x;
  o.sizing.refine_centre = c.mesh.refine_centre;
  o.sizing.refine_radius = c.mesh.refine_radius;
  o.sizing.refine_size = c.mesh.refine_size;
  return o;
}

ExactDomain exact_domain(const geom::AxisymmetricBody& body, const MesherOptions& opt) {
  const double R = opt.farfield_radius;
  ExactDomain e{body.surface_area(), body.volume(), 4.0 / 3.0 * M_PI * R * R * R - body.volume()};
  if (opt.outflow_plane_x) {
    const double r_cut = body.radius_at_cut(*opt.outflow_plane_x - 1e-12);
    e.body_area -= M_PI * r_cut * r_cut;
    const double h = opt.farfield_centre.x() + R - *opt.outflow_plane_x;  // the cap's height
    e.fluid_volume -= M_PI * h * h * (3 * R - h) / 3.0;
  }
  return e;
}

BodyFit body_fit(const mesh::TetMesh& m, const geom::AxisymmetricBody& body, const MesherOptions& opt) {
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
  if (opt.outflow_plane_x) {  // the disc x = x_cut, outward normal +x: x A / 3
    const double x = *opt.outflow_plane_x, r = body.radius_at_cut(x - 1e-12);
    fit.enclosed_volume += x * M_PI * r * r / 3.0;
  }
  return fit;
}

}  // namespace ft::meshgen
