#include "loads.hpp"

#include <cmath>

namespace ft::flow {

Loads body_loads(const mesh::TetMesh& m, const std::vector<double>& face_pressure, const FreeStream& fs, const Vec3& cg,
                 const parallel::Distribution* d) {
  Loads l;
  const double p_inf = fs.pressure();
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
    const mesh::Index b = f - m.n_interior_faces;
    if (m.boundary_tag[b] != mesh::kBody || (d && !d->owned(m.face_owner[f]))) continue;
    const Vec3 df = (face_pressure[b] - p_inf) * m.face_area[f];
    l.force += df;
    l.moment += (m.face_centroid[f] - cg).cross(df);
  }
  if (d) {
    double fm[6] = {l.force.x(), l.force.y(), l.force.z(), l.moment.x(), l.moment.y(), l.moment.z()};
    d->sum(fm, 6);
    l.force = {fm[0], fm[1], fm[2]}, l.moment = {fm[3], fm[4], fm[5]};
  }
  const double qs = fs.dynamic_pressure() * kReferenceArea;
  const double a = fs.alpha_deg * M_PI / 180.0;
  l.ca = l.force.x() / qs;
  l.cn = l.force.z() / qs;
  l.cm = l.moment.y() / qs;  // D = 1
  l.cd = l.ca * std::cos(a) + l.cn * std::sin(a);
  l.cl = l.cn * std::cos(a) - l.ca * std::sin(a);
  return l;
}

}  // namespace ft::flow
