#include "ale_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace ft::motion {

double swept_volume(const mesh::Vec3& a0, const mesh::Vec3& b0, const mesh::Vec3& c0, const mesh::Vec3& a1,
                    const mesh::Vec3& b1, const mesh::Vec3& c1) {
  const mesh::Vec3 vbar = ((a1 - a0) + (b1 - b0) + (c1 - c0)) / 3.0;
  double v = 0;
  for (double tau : {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)}) {
    const mesh::Vec3 a = a0 + tau * (a1 - a0), b = b0 + tau * (b1 - b0), c = c0 + tau * (c1 - c0);
    v += 0.5 * vbar.dot(0.5 * (b - a).cross(c - a));
  }
  return v;
}

AleGeometry::AleGeometry(mesh::TetMesh& m, bool gcl)
    : mesh_(m), gcl_(gcl), x_n_(m.x), volume_n_(m.volume), volume_k_(m.volume),
      face_speed_(size_t(m.n_faces()), 0.0), swept_(size_t(m.n_faces()), 0.0) {}

void AleGeometry::begin_step() {
  x_n_ = mesh_.x;
  volume_n_ = volume_k_;  // the GCL volumes carry on from step to step
  if (!gcl_) volume_n_ = mesh_.volume;
}

void AleGeometry::restore_start() {
  mesh_.x = x_n_;
  mesh_.update_geometry();
  volume_k_ = volume_n_;  // a retried step starts from level n's GCL volumes
}

void AleGeometry::to_stage(const std::vector<mesh::Vec3>& x_stage, double c, double dt) {
  mesh::TetMesh& m = mesh_;
  m.x = x_stage;
  m.update_geometry();
  const double tau = c * dt;
  node_velocity_.resize(m.x.size());
#pragma omp parallel for schedule(static)
  for (mesh::Index n = 0; n < m.n_nodes(); ++n) node_velocity_[n] = (m.x[n] - x_n_[n]) / tau;
  const mesh::Index nf = m.n_faces(), nc = m.n_cells();
#pragma omp parallel for schedule(static)
  for (mesh::Index f = 0; f < nf; ++f) {
    const auto& fn = m.face_nodes[f];
    const double area = m.face_area[f].norm();
    if (gcl_) {
      swept_[f] = swept_volume(x_n_[fn[0]], x_n_[fn[1]], x_n_[fn[2]], m.x[fn[0]], m.x[fn[1]], m.x[fn[2]]);
      face_speed_[f] = tau > 0 ? swept_[f] / (tau * area) : 0.0;
    } else {  // naive: the mean vertex velocity at this geometry
      const mesh::Vec3 v = ((m.x[fn[0]] - x_n_[fn[0]]) + (m.x[fn[1]] - x_n_[fn[1]]) + (m.x[fn[2]] - x_n_[fn[2]])) / (3.0 * tau);
      face_speed_[f] = tau > 0 ? v.dot(m.face_area[f]) / area : 0.0;
    }
  }
  double worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (mesh::Index cell = 0; cell < nc; ++cell) {
    if (!gcl_) {
      volume_k_[cell] = m.volume[cell];
      continue;
    }
    double v = volume_n_[cell];
    for (mesh::Index f : m.cell_faces[cell]) v += (m.face_owner[f] == cell ? 1.0 : -1.0) * swept_[f];
    volume_k_[cell] = v;
    worst = std::max(worst, std::abs(v - m.volume[cell]) / m.volume[cell]);
  }
  gcl_residual_ = worst;
}

}  // namespace ft::motion
