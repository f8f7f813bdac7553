#include "reconstruction.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

namespace ft::flow {

NodalAverage::NodalAverage(const mesh::TetMesh& m, int32_t wall_tag, Weights weights, bool clip, bool conserved)
    : mesh_(m),
      weight_(m.node_cells.size()),
      weights_(weights),
      clip_(clip),
      conserved_(conserved) {
  compute_weights();
  // Wall nodes, the wall faces, and each node's place in the wall list.
  wall_index_.assign(size_t(m.n_nodes()), -1);
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
    if (m.boundary_tag[f - m.n_interior_faces] != wall_tag) continue;
    wall_face_.push_back(f);
    for (mesh::Index n : m.face_nodes[f]) wall_index_[n] = 0;
  }
  for (mesh::Index n = 0; n < m.n_nodes(); ++n)
    if (wall_index_[n] == 0) {
      wall_index_[n] = mesh::Index(wall_node_.size());
      wall_node_.push_back(n);
    }
  wall_normal_.resize(wall_node_.size());
  compute_wall_normals();
}

void NodalAverage::compute_weights() {
  const mesh::TetMesh& m = mesh_;
  auto inverse_distance = [&](mesh::Index k0, mesh::Index k1, mesh::Index n) {
    for (mesh::Index k = k0; k < k1; ++k) weight_[k] = 1.0 / (m.cell_centroid[m.node_cells[k]] - m.x[n]).norm();
  };
  long clipped_nodes = 0;
#pragma omp parallel for schedule(static) reduction(+ : clipped_nodes)
  for (mesh::Index n = 0; n < m.n_nodes(); ++n) {
    const mesh::Index k0 = m.node_cell_offset[n], k1 = m.node_cell_offset[n + 1];
    if (weights_ == Weights::PseudoLaplacian) {
      Vec3 r = Vec3::Zero();
      Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
      for (mesh::Index k = k0; k < k1; ++k) {
        const Vec3 d = m.cell_centroid[m.node_cells[k]] - m.x[n];
        r += d;
        inertia += d * d.transpose();
      }
      const Vec3 lambda = inertia.ldlt().solve(-r);
      bool clipped = false;
      double sum = 0;
      for (mesh::Index k = k0; k < k1; ++k) {
        const double w = 1.0 + lambda.dot(m.cell_centroid[m.node_cells[k]] - m.x[n]);
        weight_[k] = clip_ ? std::clamp(w, 0.0, 2.0) : w;
        clipped |= weight_[k] != w;
        sum += weight_[k];
      }
      clipped_nodes += clipped;
      // A stencil too small to fix lambda (a box corner with one or two cells): inverse distance.
      if (!(sum > 1e-12) || !lambda.allFinite() || k1 - k0 < 4) inverse_distance(k0, k1, n);
    } else {
      inverse_distance(k0, k1, n);
    }
    double sum = 0;
    for (mesh::Index k = k0; k < k1; ++k) sum += weight_[k];
    for (mesh::Index k = k0; k < k1; ++k) weight_[k] /= sum;
  }
  clipped_nodes_ = clipped_nodes;
}

// Area-weighted mean of the normals of the wall faces around each wall node, unit length.
void NodalAverage::compute_wall_normals() {
  const mesh::TetMesh& m = mesh_;
  std::fill(wall_normal_.begin(), wall_normal_.end(), Vec3::Zero());
  for (mesh::Index f : wall_face_)
    for (mesh::Index n : m.face_nodes[f]) wall_normal_[size_t(wall_index_[n])] += m.face_area[f];
  for (Vec3& v : wall_normal_) v.normalize();
}

void NodalAverage::follow_mesh(const std::vector<Vec3>& node_velocity) {
  compute_weights();       // from the moved mesh's centroids
  compute_wall_normals();  // and face areas; no allocation after the first call
  wall_velocity_.resize(wall_node_.size());
  for (size_t i = 0; i < wall_node_.size(); ++i) wall_velocity_[i] = node_velocity[wall_node_[i]];
}

void NodalAverage::evaluate(const std::vector<PrimitiveArray>& cell, std::vector<PrimitiveArray>& node,
                            mesh::Index nodes) const {
  const mesh::TetMesh& m = mesh_;
  if (nodes < 0) nodes = m.n_nodes();
#pragma omp parallel for schedule(static)
  for (mesh::Index n = 0; n < nodes; ++n) {
    PrimitiveArray s{0, 0, 0, 0, 0};
    for (mesh::Index k = m.node_cell_offset[n]; k < m.node_cell_offset[n + 1]; ++k) {
      const PrimitiveArray& w = cell[m.node_cells[k]];
      for (int v = 0; v < 5; ++v) s[v] += weight_[k] * w[v];
    }
    node[n] = s;
  }
  // Slip wall: no velocity through the wall at its nodes, relative to the wall if it moves (for
  // conserved values: no momentum rho (u - x_t) through it).
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < wall_node_.size(); ++i) {
    if (wall_node_[i] >= nodes) continue;
    PrimitiveArray& w = node[wall_node_[i]];
    const Vec3& nw = wall_normal_[i];
    double un = w[1] * nw.x() + w[2] * nw.y() + w[3] * nw.z();
    if (!wall_velocity_.empty()) un -= (conserved_ ? w[0] : 1.0) * wall_velocity_[i].dot(nw);
    w[1] -= un * nw.x();
    w[2] -= un * nw.y();
    w[3] -= un * nw.z();
  }
}

}  // namespace ft::flow
