#include "spring_analogy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ft::motion {

SpringAnalogy::SpringAnalogy(const mesh::TetMesh& m, SpringModel model, int32_t moving_tag, int jacobi_iterations,
                             int stiffness_interval, RigidCore core)
    : mesh_(m),
      model_(model),
      iterations_(jacobi_iterations),
      interval_(stiffness_interval),
      x0_(m.x),
      d_(m.x.size(), mesh::Vec3::Zero()),
      d_next_(m.x.size(), mesh::Vec3::Zero()),
      kind_(m.x.size(), 0),
      near_body_edge_(m.edges.size(), 0) {
  // Boundary nodes are fixed, those on the moving boundary moving (that wins where they meet).
  for (int pass = 0; pass < 2; ++pass)
    for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
      const bool moving = m.boundary_tag[f - m.n_interior_faces] == moving_tag;
      if (pass == 0 && !moving)
        for (mesh::Index n : m.face_nodes[f]) kind_[n] = 2;
      if (pass == 1 && moving)
        for (mesh::Index n : m.face_nodes[f]) kind_[n] = 1;
    }
  if (core.radius > 0)
    for (mesh::Index i = 0; i < m.n_nodes(); ++i)
      if (kind_[i] == 0 && (m.x[i] - core.centre).norm() < core.radius) kind_[i] = 1;
  // Node -> incident edges (CSR), both directions.
  const mesh::Index n = m.n_nodes();
  node_edge_offset_.assign(size_t(n) + 1, 0);
  for (const auto& e : m.edges) ++node_edge_offset_[e[0] + 1], ++node_edge_offset_[e[1] + 1];
  for (mesh::Index i = 0; i < n; ++i) node_edge_offset_[i + 1] += node_edge_offset_[i];
  node_edge_.resize(size_t(node_edge_offset_[n]));
  node_other_.resize(node_edge_.size());
  std::vector<mesh::Index> fill(node_edge_offset_.begin(), node_edge_offset_.end() - 1);
  for (mesh::Index e = 0; e < mesh::Index(m.edges.size()); ++e) {
    const auto [a, b] = m.edges[e];
    node_edge_[fill[a]] = e, node_other_[fill[a]++] = b;
    node_edge_[fill[b]] = e, node_other_[fill[b]++] = a;
  }
  mark_near_body_edges();
  update_stiffness(m.x);
}

void SpringAnalogy::set_distribution(parallel::Distribution* d) {
  distribution_ = d;
  if (!d) return;
  // A node at the piece's edge may be on the body through faces of cells the piece lacks: its
  // owner knows, and the layer's edges and the stiffness follow.
  d->exchange_nodes(kind_);
  mark_near_body_edges();
  update_stiffness(x0_);
}

void SpringAnalogy::mark_near_body_edges() {
  const mesh::TetMesh& m = mesh_;
  std::fill(near_body_edge_.begin(), near_body_edge_.end(), 0);
  // The element layer adjacent to the moving body (or core): every edge of a cell with a moving node.
  auto edge_of = [&](mesh::Index a, mesh::Index b) {
    for (mesh::Index k = node_edge_offset_[a]; k < node_edge_offset_[a + 1]; ++k)
      if (node_other_[k] == b) return node_edge_[k];
    throw std::logic_error("spring analogy: missing edge");
  };
  for (const auto& t : m.cell_nodes) {
    bool touches = false;
    for (mesh::Index v : t) touches |= kind_[v] == 1;
    if (!touches) continue;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) near_body_edge_[edge_of(t[i], t[j])] = 1;
  }
}

void SpringAnalogy::update_stiffness(const std::vector<mesh::Vec3>& x) {
  const mesh::TetMesh& m = mesh_;
  k_.assign(m.edges.size(), 0.0);
  std::vector<double> beta(m.edges.size(), M_PI);
  if (model_ != SpringModel::Linear) {
    // For each cell and each of its 6 edges, the two triangles of the cell that contain the edge:
    // the angle at their third vertex faces the edge (eq. 1's beta is the smallest such angle).
    for (const auto& t : m.cell_nodes)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          mesh::Index e = -1;
          for (mesh::Index k = node_edge_offset_[t[i]]; k < node_edge_offset_[t[i] + 1]; ++k)
            if (node_other_[k] == t[j]) e = node_edge_[k];
          for (int k = 0; k < 4; ++k) {
            if (k == i || k == j) continue;
            const mesh::Vec3 a = x[t[i]] - x[t[k]], b = x[t[j]] - x[t[k]];
            const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
            beta[e] = std::min(beta[e], angle);
          }
        }
  }
  for (size_t e = 0; e < m.edges.size(); ++e) {
    const double l = (x[m.edges[e][1]] - x[m.edges[e][0]]).norm();
    switch (model_) {
      case SpringModel::Linear:
        k_[e] = 1.0 / l;
        break;
      case SpringModel::Torsional:
        k_[e] = spring_stiffness(kPhi, beta[e], l);
        break;
      case SpringModel::Note:
        k_[e] = spring_stiffness(near_body_edge_[e] ? kNearBodyPhi : kPhi, beta[e], l);
        break;
    }
  }
}

void SpringAnalogy::jacobi() {
  const mesh::Index n = mesh_.n_nodes();
  if (distribution_) distribution_->exchange_nodes(d_);  // (the moving nodes another rank knows as such)
  for (int it = 0; it < iterations_; ++it) {
#pragma omp parallel for schedule(static)
    for (mesh::Index i = 0; i < n; ++i) {
      if (kind_[i] != 0) {
        d_next_[i] = d_[i];
        continue;
      }
      mesh::Vec3 s = mesh::Vec3::Zero();
      double ks = 0;
      for (mesh::Index k = node_edge_offset_[i]; k < node_edge_offset_[i + 1]; ++k) {
        const double kij = k_[node_edge_[k]];
        s += kij * d_[node_other_[k]];
        ks += kij;
      }
      d_next_[i] = s / ks;
    }
    d_.swap(d_next_);
    if (distribution_) distribution_->exchange_nodes(d_);
  }
}

void SpringAnalogy::save(base::ArchiveWriter& w) const {
  w.put("springs.solves", solves_);
  w.put("springs.displacement", d_);
  w.put("springs.stiffness", k_);
}

void SpringAnalogy::load(base::ArchiveReader& r) {
  r.get("springs.solves", solves_);
  r.get("springs.displacement", d_, long(d_.size()));
  r.get("springs.stiffness", k_, long(k_.size()));
}

}  // namespace ft::motion
