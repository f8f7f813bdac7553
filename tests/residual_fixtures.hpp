#pragma once
// What the residual's tests share: a perturbed box of tetrahedra with the body tag on its x = 0
// face, a rough state for the limiter to work on, and the largest componentwise difference of
// two residuals (or states).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "flow/gas.hpp"
#include "flow/residual.hpp"
#include "mesh/box_mesh.hpp"
#include "mesh/tet_mesh.hpp"

inline ft::mesh::TetMesh perturbed_box() {
  using namespace ft;
  mesh::BoxMeshSpec s;
  s.nx = s.ny = s.nz = 6;
  s.perturbation = 0.3;
  s.tag = [](const mesh::Vec3& c) { return c.x() < 1e-12 ? int32_t(mesh::kBody) : int32_t(mesh::kFarField); };
  return mesh::TetMesh::build(mesh::box_mesh(s), "box");
}

inline double largest_difference(const std::vector<ft::flow::State>& x, const std::vector<ft::flow::State>& y) {
  double d = 0;
  for (size_t c = 0; c < x.size(); ++c)
    for (int k = 0; k < 5; ++k) d = std::max(d, std::abs(x[c][k] - y[c][k]));
  return d;
}

// The free stream of cfg perturbed at random by 5 %, and behind a plane a jump to a third of its
// speed and twice its pressure (a shock-like front).
inline std::vector<ft::flow::State> rough_state(const ft::mesh::TetMesh& m, const ft::flow::FlowConfig& cfg) {
  using namespace ft;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  const flow::PrimitiveArray w_inf = flow::to_primitive(cfg.gas, cfg.free_stream.state());
  std::vector<flow::State> q(size_t(m.n_cells()));
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    flow::PrimitiveArray w = w_inf;
    if (m.cell_centroid[size_t(c)].dot(mesh::Vec3(1, 0.3, 0.2)) < 0.55) w[1] /= 3, w[2] /= 3, w[3] /= 3, w[4] *= 2;
    for (double& v : w) v *= 1 + u(rng);
    q[size_t(c)] = flow::to_conserved(cfg.gas, w);
  }
  return q;
}
