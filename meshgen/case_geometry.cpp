#include "case_geometry.hpp"

#include <cmath>
#include <vector>

#include "bow_shock.hpp"
#include "shapes.hpp"

namespace ft::meshgen {

namespace {
geom::CapsuleParams capsule_params(const CaseOptions& c) {
  const auto& g = c.geometry;
  geom::CapsuleParams p;
  p.nose_radius = g.nose_radius;
  p.max_radius = g.max_radius;
  p.shoulder_radius = g.shoulder_radius;
  p.cone_half_angle_deg = g.cone_half_angle_deg;
  p.cone_length = g.cone_length;
  p.aft = g.aft == AftClosure::Flat ? geom::CapsuleParams::Aft::Flat : geom::CapsuleParams::Aft::TangentSphere;
  return p;
}

geom::AxisymmetricBody whole_body_from_case(const CaseOptions& c) {
  const auto& g = c.geometry;
  if (g.body == Body::Sphere) return geom::make_sphere(g.sphere_radius);
  if (g.body == Body::Cone) return geom::make_sharp_cone(g.sharp_cone_half_angle_deg, g.sharp_cone_length);
  try {
    return geom::make_capsule(capsule_params(c));
  } catch (const std::invalid_argument& e) {
    throw io::CaseError(c.source + ": section \"geometry.capsule\": " + e.what());
  }
}
}  // namespace

geom::AxisymmetricBody body_from_case(const CaseOptions& c) {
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

MesherOptions mesher_options_from_case(const CaseOptions& c) {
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
  o.odt_iterations = c.mesh.odt_iterations;
  o.outflow_plane_x = c.mesh.outflow_plane_x;
  o.sizing.refine_centre = c.mesh.refine_centre;
  o.sizing.refine_radius = c.mesh.refine_radius;
  o.sizing.refine_size = c.mesh.refine_size;
  if (!c.mesh.size_field.empty()) {
    try {
      o.sizing.field = std::make_shared<const SizeField>(SizeField::read(c.mesh.size_field));
    } catch (const std::exception& e) {
      throw io::CaseError(c.source + ": key \"mesh.size_field\": " + e.what());
    }
  }
  if (const auto arc = shoulder_arc(c); arc && c.mesh.shoulder_edges > 0) {
    // shoulder_edges edges along the arc at scale 1: a Mesh_3 bound kEdgeOverBound times shorter.
    RefinementZone z;
    z.name = "shoulder";
    z.profile = {*arc};
    z.size = arc->length() / (c.mesh.shoulder_edges * kEdgeOverBound);
    z.growth = c.mesh.shoulder_growth;
    o.sizing.zones.push_back(z);
  }
  if (c.mesh.shock_band_size > 0) {
    // The sphere touches the body's front point; the stream, along (cos a, 0, sin a) in body axes,
    // turns about the sphere's centre, and the shock with it: one zone every 2.5 deg or less.
    const BowShock shock{c.mesh.shock_nose_radius, c.flow.mach};
    const geom::AxisymmetricBody body = body_from_case(c);
    const Eigen::Vector3d centre(body.x_min() + shock.radius, 0, 0);
    const double a0 = c.mesh.shock_alpha_min_deg, a1 = c.mesh.shock_alpha_max_deg;
    const int n = std::max(1, int(std::ceil((a1 - a0) / 2.5)));
    const auto meridian = shock.meridian(c.mesh.shock_band_radius, 0.5 * c.mesh.shock_band_size);
    for (int i = 0; i <= n; ++i) {
      const double a = (a0 + (a1 - a0) * i / n) * M_PI / 180.0;
      RefinementZone z;
      z.name = "bow shock";
      z.axis = Eigen::Vector3d(std::cos(a), 0, std::sin(a));
      z.origin = centre - (shock.radius + shock.standoff()) * z.axis;
      z.profile = meridian;
      z.size = c.mesh.shock_band_size;
      z.growth = c.mesh.shock_band_growth;
      o.sizing.zones.push_back(z);
      if (a1 == a0) break;
    }
  }
  return o;
}

std::optional<geom::ProfileSegment> shoulder_arc(const CaseOptions& c) {
  if (c.geometry.body != Body::Capsule) return std::nullopt;
  try {
    return geom::capsule_shoulder(capsule_params(c));
  } catch (const std::invalid_argument& e) {
    throw io::CaseError(c.source + ": section \"geometry.capsule\": " + e.what());
  }
}

std::optional<double> shoulder_edges_along(const mesh::TetMesh& m, const CaseOptions& c) {
  const auto arc = shoulder_arc(c);
  if (!arc) return std::nullopt;
  // The body triangles' edges whose ends both lie on the arc's span (each inner edge is met
  // twice, which leaves the mean as it is).
  auto on_arc = [&](const Eigen::Vector3d& p) {
    const geom::Vec2 q = geom::meridional(p);
    const double t = arc->closest(q);
    return t > 0.0 && t < 1.0 && (q - arc->point(t)).norm() < 0.1 * arc->radius;
  };
  double sum = 0;
  long n = 0;
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
    if (m.boundary_tag[f - m.n_interior_faces] != mesh::kBody) continue;
    const auto& v = m.face_nodes[f];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = m.x[v[k]];
      const Eigen::Vector3d& b = m.x[v[(k + 1) % 3]];
      if (!on_arc(a) || !on_arc(b)) continue;
      sum += (a - b).norm();
      ++n;
    }
  }
  if (n == 0) return 0.0;
  return arc->length() / (sum / double(n));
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
