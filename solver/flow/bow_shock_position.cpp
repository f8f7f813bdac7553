#include "flow/bow_shock_position.hpp"

#include <cmath>
#include <limits>

namespace ft::flow {

double shock_distance_upstream(const mesh::TetMesh& m, const std::vector<State>& q, const FreeStream& fs,
                               const Vec3& from, double tube_radius) {
  const double g = fs.gas.gamma, mach = fs.mach;
  const double jump = 1.0 + 2.0 * g * (mach * mach - 1.0) / (g + 1.0);
  const double threshold = fs.pressure() * (1.0 + 0.5 * (jump - 1.0));
  const Vec3 up = -fs.velocity().normalized();
  double farthest = std::numeric_limits<double>::quiet_NaN();
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const Vec3 rel = m.cell_centroid[c] - from;
    const double s = rel.dot(up);
    if (s <= 0.0 || (rel - s * up).norm() > tube_radius) continue;
    if (fs.gas.pressure(q[c]) > threshold && !(s <= farthest)) farthest = s;
  }
  return farthest;
}

Vec3 front_point(const mesh::TetMesh& m, const FreeStream& fs) {
  const Vec3 up = -fs.velocity().normalized();
  Vec3 best(0, 0, 0);
  double most = -std::numeric_limits<double>::infinity();
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
    if (m.boundary_tag[f - m.n_interior_faces] != mesh::kBody) continue;
    for (mesh::Index n : m.face_nodes[f])
      if (m.x[n].dot(up) > most) most = m.x[n].dot(up), best = m.x[n];
  }
  return best;
}

}  // namespace ft::flow
