#include "residual.hpp"

#include <omp.h>

namespace ft::flow {

Residual::Residual(const mesh::TetMesh& mesh, FlowConfig config)
    : mesh_(mesh), config_(std::move(config)), q_inf_(config_.free_stream.state()),
      face_flux_(size_t(mesh.n_faces())) {}

State Residual::boundary_flux(mesh::Index f, const State& qi, const Vec3& n, double a_t) const {
  const int32_t tag = mesh_.boundary_tag[f - mesh_.n_interior_faces];
  switch (config_.boundary[tag]) {
    case BoundaryKind::SlipWall: {
      const double p = config_.gas.pressure(qi);
      return {0.0, p * n.x(), p * n.y(), p * n.z(), p * a_t};
    }
    case BoundaryKind::FarField:
      return split_flux(config_.scheme, config_.gas, qi, q_inf_, n, a_t);
    case BoundaryKind::Exact:
      return split_flux(config_.scheme, config_.gas, qi, config_.exact(mesh_.face_centroid[f]), n, a_t);
  }
  return {};
}

void Residual::evaluate(const std::vector<State>& q, const std::vector<double>& face_speed,
                        std::vector<State>& r) {
  const mesh::TetMesh& m = mesh_;
  const mesh::Index nf = m.n_faces(), ni = m.n_interior_faces, nc = m.n_cells();
  const bool moving = !face_speed.empty();
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (mesh::Index f = 0; f < nf; ++f) {
      const double area = m.face_area[f].norm();
      const Vec3 n = m.face_area[f] / area;
      const double a_t = moving ? face_speed[f] : 0.0;
      const State& ql = q[m.face_owner[f]];
      const State flux = f < ni ? split_flux(config_.scheme, config_.gas, ql, q[m.face_neighbour[f]], n, a_t)
                                : boundary_flux(f, ql, n, a_t);
      for (int k = 0; k < 5; ++k) face_flux_[f][k] = flux[k] * area;
    }
#pragma omp for schedule(static)
    for (mesh::Index c = 0; c < nc; ++c) {
      State sum{0, 0, 0, 0, 0};
      for (mesh::Index f : m.cell_faces[c]) {
        const double sign = m.face_owner[f] == c ? 1.0 : -1.0;
        for (int k = 0; k < 5; ++k) sum[k] += sign * face_flux_[f][k];
      }
      r[c] = sum;
    }
  }
}

void Residual::boundary_pressure(const std::vector<State>& q, std::vector<double>& p) const {
  const mesh::Index ni = mesh_.n_interior_faces;
  p.resize(size_t(mesh_.n_boundary_faces()));
  for (mesh::Index f = ni; f < mesh_.n_faces(); ++f) p[f - ni] = config_.gas.pressure(q[mesh_.face_owner[f]]);
}

void Residual::spectral_radius(const std::vector<State>& q, const std::vector<double>& face_speed,
                               std::vector<double>& lambda) const {
  const mesh::TetMesh& m = mesh_;
  const bool moving = !face_speed.empty();
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const Primitive w = config_.gas.primitive(q[c]);
    const double sound = config_.gas.sound_speed(w.rho, w.p);
    double sum = 0;
    for (mesh::Index f : m.cell_faces[c]) {
      const double area = m.face_area[f].norm();
      const double a_t = moving ? face_speed[f] : 0.0;
      sum += (std::abs(w.u.dot(m.face_area[f]) / area - a_t) + sound) * area;
    }
    lambda[c] = sum;
  }
}

}  // namespace ft::flow
