#include "adaptation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>

namespace ft::meshgen {

std::vector<double> cell_to_node_average(const mesh::TetMesh& m, const std::vector<double>& cell) {
  std::vector<double> node(size_t(m.n_nodes()), 0.0);
  for (mesh::Index n = 0; n < m.n_nodes(); ++n) {
    double sum = 0, vol = 0;
    for (mesh::Index k = m.node_cell_offset[size_t(n)]; k < m.node_cell_offset[size_t(n) + 1]; ++k) {
      const mesh::Index c = m.node_cells[size_t(k)];
      sum += m.volume[size_t(c)] * cell[size_t(c)];
      vol += m.volume[size_t(c)];
    }
    node[size_t(n)] = sum / vol;
  }
  return node;
}

namespace {
// J^-T for a cell, J's columns the edges x_k - x_0: grad f = J^-T (f_k - f_0), k = 1..3, for f
// linear in the cell.
Eigen::Matrix3d inverse_transposed_jacobian(const mesh::TetMesh& m, mesh::Index c) {
  const auto& n = m.cell_nodes[size_t(c)];
  Eigen::Matrix3d j;
  for (int k = 1; k < 4; ++k) j.col(k - 1) = m.x[size_t(n[size_t(k)])] - m.x[size_t(n[0])];
  return j.inverse().transpose();
}

// lambda per node for one scalar per cell.
std::vector<double> node_hessian_magnitude(const mesh::TetMesh& m, const std::vector<double>& f_cell) {
  const size_t nc = size_t(m.n_cells());
  const std::vector<double> f = cell_to_node_average(m, f_cell);
  std::vector<Eigen::Matrix3d> jit(nc);
  std::vector<double> grad[3];
  for (auto& g : grad) g.assign(nc, 0.0);
  for (size_t c = 0; c < nc; ++c) {
    jit[c] = inverse_transposed_jacobian(m, mesh::Index(c));
    const auto& n = m.cell_nodes[c];
    const Eigen::Vector3d df(f[size_t(n[1])] - f[size_t(n[0])], f[size_t(n[2])] - f[size_t(n[0])],
                             f[size_t(n[3])] - f[size_t(n[0])]);
    const Eigen::Vector3d g = jit[c] * df;
    for (int d = 0; d < 3; ++d) grad[d][c] = g[d];
  }
  std::vector<double> node_grad[3];
  for (int d = 0; d < 3; ++d) node_grad[d] = cell_to_node_average(m, grad[d]);
  std::vector<double> lambda(nc);
  for (size_t c = 0; c < nc; ++c) {
    const auto& n = m.cell_nodes[c];
    Eigen::Matrix3d dg;  // row k-1: the gradient's change along edge k
    for (int k = 1; k < 4; ++k)
      for (int d = 0; d < 3; ++d) dg(k - 1, d) = node_grad[d][size_t(n[size_t(k)])] - node_grad[d][size_t(n[0])];
    const Eigen::Matrix3d h = jit[c] * dg;
    const Eigen::Matrix3d sym = 0.5 * (h + h.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(sym, Eigen::EigenvaluesOnly);
    lambda[c] = eig.eigenvalues().cwiseAbs().maxCoeff();
  }
  return cell_to_node_average(m, lambda);
}

// The smallest h_j over sources i of h_i + g d(i, j), d the path length along edges (Dijkstra).
void grade(const mesh::TetMesh& m, const std::vector<mesh::Index>& offset, const std::vector<mesh::Index>& adjacent,
           const std::vector<double>& length, double g, std::vector<double>& h) {
  using Item = std::pair<double, mesh::Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (mesh::Index n = 0; n < m.n_nodes(); ++n) queue.emplace(h[size_t(n)], n);
  while (!queue.empty()) {
    const auto [hn, n] = queue.top();
    queue.pop();
    if (hn > h[size_t(n)]) continue;
    for (mesh::Index k = offset[size_t(n)]; k < offset[size_t(n) + 1]; ++k) {
      const mesh::Index j = adjacent[size_t(k)];
      const double candidate = hn + g * length[size_t(k)];
      if (candidate < h[size_t(j)]) {
        h[size_t(j)] = candidate;
        queue.emplace(candidate, j);
      }
    }
  }
}

// The logarithm x in [lo, hi] of the scale at which count(exp(x)), which falls as x grows, meets
// the target (to 1e-4, by bisection): lo where even lo's sizes give no more than the target, hi
// where hi's give it or more.
template <class Count>
double log_scale_for(double lo, double hi, double target, const Count& count) {
  if (count(std::exp(lo)) <= target) return lo;
  if (!(count(std::exp(hi)) < target)) return hi;
  double x = hi;
  for (int it = 0; it < 60; ++it) {
    x = 0.5 * (lo + hi);
    const double n = count(std::exp(x));
    if (std::abs(n / target - 1) < 1e-4) break;
    (n > target ? lo : hi) = x;
  }
  return x;
}
}  // namespace

std::vector<double> node_hessian(const mesh::TetMesh& m, const std::vector<std::vector<double>>& fs) {
  if (fs.empty()) throw std::invalid_argument("adaptation: no flow given");
  std::vector<double> largest(size_t(m.n_nodes()), 0.0);
  for (const auto& f : fs) {
    if (f.size() != size_t(m.n_cells()))
      throw std::invalid_argument("adaptation: a flow's scalar has not one value per cell");
    const std::vector<double> lambda = node_hessian_magnitude(m, f);
    for (size_t n = 0; n < largest.size(); ++n) largest[n] = std::max(largest[n], lambda[n]);
  }
  return largest;
}

AdaptedSizes hessian_sizes(const mesh::TetMesh& m, const std::vector<double>& lambda,
                           const std::vector<double>& made_with, const AdaptationOptions& opt) {
  if (!(opt.target_cells > 0) || !(opt.min_size > 0) || !(opt.max_size >= opt.min_size) || !(opt.gradation > 0))
    throw std::invalid_argument(
        "adaptation: the target cells, the sizes and the gradation must be positive, "
        "with min_size <= max_size");
  const size_t nn = size_t(m.n_nodes()), nc = size_t(m.n_cells());
  if (!opt.node_bound.empty() && opt.node_bound.size() != nn)
    throw std::invalid_argument("adaptation: the node bound has not one value per node");
  AdaptedSizes out;
  double bound_integral = 0;
  for (size_t c = 0; c < nc; ++c) bound_integral += m.volume[c] / std::pow(made_with[c], 3);
  out.calibration = double(nc) / bound_integral;

  // Node adjacency from the edges, with the lengths.
  std::vector<mesh::Index> offset(nn + 1, 0), adjacent(2 * m.edges.size());
  std::vector<double> length(2 * m.edges.size());
  for (const auto& e : m.edges) ++offset[size_t(e[0]) + 1], ++offset[size_t(e[1]) + 1];
  for (size_t n = 0; n < nn; ++n) offset[n + 1] += offset[n];
  {
    std::vector<mesh::Index> fill(offset.begin(), offset.end() - 1);
    for (const auto& e : m.edges) {
      const double l = (m.x[size_t(e[0])] - m.x[size_t(e[1])]).norm();
      adjacent[size_t(fill[size_t(e[0])])] = e[1], length[size_t(fill[size_t(e[0])]++)] = l;
      adjacent[size_t(fill[size_t(e[1])])] = e[0], length[size_t(fill[size_t(e[1])]++)] = l;
    }
  }

  // h = clip(s lambda^(-e/3)) with e = 3p / (2p + 3), graded; s such that the expected count is
  // the target.
  const double e = std::isinf(opt.error_norm) ? 1.5 : 3 * opt.error_norm / (2 * opt.error_norm + 3);
  std::vector<double> shape(nn);
  double shape_min = std::numeric_limits<double>::infinity(), shape_max = 0;
  for (size_t n = 0; n < nn; ++n) {
    const double l = lambda[n];
    shape[n] = l > 0 ? std::pow(l, -e / 3) : std::numeric_limits<double>::infinity();
    if (l > 0) shape_min = std::min(shape_min, shape[n]), shape_max = std::max(shape_max, shape[n]);
  }
  std::vector<double> cap(nn, opt.max_size);
  if (!opt.coarsen) {
    const std::vector<double> bound = cell_to_node_average(m, made_with);
    for (size_t n = 0; n < nn; ++n) cap[n] = std::clamp(bound[n], opt.min_size, opt.max_size);
  }
  std::vector<double> h(nn);
  auto sizes_for = [&](double s) {
    // The flow's sizes graded, then capped (the cap, a mesher's size field, has its own grading).
    for (size_t n = 0; n < nn; ++n) h[n] = std::clamp(s * shape[n], opt.min_size, opt.max_size);
    if (!opt.node_bound.empty())
      for (size_t n = 0; n < nn; ++n) h[n] = std::min(h[n], opt.node_bound[n]);
    grade(m, offset, adjacent, length, opt.gradation, h);
    for (size_t n = 0; n < nn; ++n) h[n] = std::min(h[n], cap[n]);
    double integral = 0;
    for (size_t c = 0; c < nc; ++c) {
      double mean = 0;
      for (mesh::Index n : m.cell_nodes[c]) mean += 0.25 / std::pow(h[size_t(n)], 3);
      integral += m.volume[c] * mean;
    }
    return out.calibration * integral;
  };
  double lo = std::log(opt.min_size / shape_max), hi = std::log(opt.max_size / shape_min);
  if (!(shape_max > 0)) lo = hi = std::log(opt.max_size);  // a uniform flow: nothing to refine
  const double s = log_scale_for(lo, hi, opt.target_cells, sizes_for);
  out.expected_cells = sizes_for(std::exp(s));
  for (size_t n = 0; n < nn; ++n) {
    const double raw = std::exp(s) * shape[n];
    out.nodes_at_min += raw <= opt.min_size;
    out.nodes_at_max += raw >= cap[n];
    const double bound = opt.node_bound.empty() ? cap[n] : std::min(cap[n], opt.node_bound[n]);
    out.nodes_graded += h[n] < std::min(std::clamp(raw, opt.min_size, opt.max_size), bound);
  }
  out.node_size = h;
  return out;
}

BodySizes body_sizes(const mesh::TetMesh& m, const std::vector<double>& lambda, const std::vector<double>& made_with,
                     double target_faces, double min_size) {
  if (!(target_faces > 0) || !(min_size > 0))
    throw std::invalid_argument("adaptation: the body's faces and the smallest size must be positive");
  const size_t nn = size_t(m.n_nodes());
  if (lambda.size() != nn || made_with.size() != size_t(m.n_cells()))
    throw std::invalid_argument("adaptation: the body's indicator has not one value per node");
  const std::vector<double> cap = cell_to_node_average(m, made_with);
  std::vector<mesh::Index> faces;  // the body's boundary faces
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f)
    if (m.boundary_tag[size_t(f - m.n_interior_faces)] == mesh::kBody) faces.push_back(f);
  if (faces.empty()) throw std::invalid_argument("adaptation: the mesh has no body faces");
  BodySizes out;
  out.background_faces = long(faces.size());
  // The integral over the body of h^-2 with h linear on each face: the mean of its nodes' h^-2.
  auto integral = [&](const std::vector<double>& h) {
    double sum = 0;
    for (mesh::Index f : faces) {
      double mean = 0;
      for (mesh::Index n : m.face_nodes[size_t(f)]) mean += 1.0 / (3 * h[size_t(n)] * h[size_t(n)]);
      sum += m.face_area[size_t(f)].norm() * mean;
    }
    return sum;
  };
  out.calibration = double(faces.size()) / integral(cap);
  std::vector<char> on_body(nn, 0);
  for (mesh::Index f : faces)
    for (mesh::Index n : m.face_nodes[size_t(f)]) on_body[size_t(n)] = 1;
  std::vector<double> h(nn, std::numeric_limits<double>::infinity());
  auto sizes_for = [&](double c) {  // c: the size where lambda is 1
    for (size_t n = 0; n < nn; ++n)
      if (on_body[n])
        h[n] = std::clamp(lambda[n] > 0 ? c / std::sqrt(lambda[n]) : cap[n], std::min(min_size, cap[n]), cap[n]);
    return out.calibration * integral(h);
  };
  // c between "every node at the smallest size" and "every node at its cap".
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t n = 0; n < nn; ++n)
    if (on_body[n] && lambda[n] > 0)
      lo = std::min(lo, std::log(std::min(min_size, cap[n]) * std::sqrt(lambda[n]))),
      hi = std::max(hi, std::log(cap[n] * std::sqrt(lambda[n])));
  if (!(lo <= hi)) lo = hi = 0;  // no node with a curvature: nothing to refine
  const double c = log_scale_for(lo, hi, target_faces, sizes_for);
  out.expected_faces = sizes_for(std::exp(c));
  for (size_t n = 0; n < nn; ++n) out.nodes_refined += on_body[n] && h[n] < cap[n];
  out.node_size = h;
  return out;
}

}  // namespace ft::meshgen
