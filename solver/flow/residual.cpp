#include "residual.hpp"

#include <omp.h>

#include <algorithm>

namespace ft::flow {

namespace {
// rho e / rho E from primitive (rho, u, v, w, p).
double internal_energy_fraction(const Gas& gas, const PrimitiveArray& w) {
  const double u2 = w[1] * w[1] + w[2] * w[2] + w[3] * w[3];
  return 1.0 / (1.0 + 0.5 * (gas.gamma - 1.0) * w[0] * u2 / w[4]);
}

int32_t wall_tag(const FlowConfig& c) {
  for (int32_t t = 0; t < int32_t(c.boundary.size()); ++t)
    if (c.boundary[t] == BoundaryKind::SlipWall) return t;
  return -1;
}
}  // namespace

Residual::Residual(const mesh::TetMesh& mesh, FlowConfig config)
    : mesh_(mesh), config_(std::move(config)), q_inf_(config_.free_stream.state()),
      eps_inf_(internal_energy_fraction(config_.gas, to_primitive(config_.gas, q_inf_))), rho_inf_(q_inf_[0]),
      face_flux_(size_t(mesh.n_faces())), owner_local_(size_t(mesh.n_faces())),
      neighbour_local_(size_t(mesh.n_faces()), -1), nodal_(mesh, wall_tag(config_)) {
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c)
    for (int k = 0; k < 4; ++k) {
      const mesh::Index f = mesh.cell_faces[c][k];
      (mesh.face_owner[f] == c ? owner_local_ : neighbour_local_)[f] = int8_t(k);
    }
  set_order(config_.order);
  {
    const double k3 = config_.limiter_k * config_.limiter_k * config_.limiter_k;
    const double rho = q_inf_[0], u = config_.free_stream.speed(), p = config_.free_stream.pressure();
    eps_scale2_ = {k3 * rho * rho, k3 * u * u, k3 * u * u, k3 * u * u, k3 * p * p};
    scale_ = {rho, u, u, u, p};
  }
  // Nodes on exact-solution boundaries take the exact value (consistent with the condition).
  std::vector<char> exact(size_t(mesh.n_nodes()), 0);
  for (mesh::Index f = mesh.n_interior_faces; f < mesh.n_faces(); ++f)
    if (config_.boundary[mesh.boundary_tag[f - mesh.n_interior_faces]] == BoundaryKind::Exact)
      for (mesh::Index n : mesh.face_nodes[f]) exact[n] = 1;
  for (mesh::Index n = 0; n < mesh.n_nodes(); ++n)
    if (exact[n]) {
      exact_nodes_.push_back(n);
      exact_node_values_.push_back(to_primitive(config_.gas, config_.exact(mesh.x[n])));
    }
  if (config_.source) {
    source_volume_.resize(size_t(mesh.n_cells()));
    for (mesh::Index c = 0; c < mesh.n_cells(); ++c) {
      source_volume_[c] = config_.source(mesh.cell_centroid[c]);
      for (double& v : source_volume_[c]) v *= mesh.volume[c];
    }
  }
}

void Residual::set_fallback_cells(const std::vector<mesh::Index>& cells, const std::vector<State>& base) {
  first_order_cell_.resize(size_t(mesh_.n_cells()), kSecondOrder);
  fallback_base_ = &base;
  for (mesh::Index c : cells) {
    if (first_order_cell_[c] == kFallback) continue;
    first_order_count_ += first_order_cell_[c] == kSecondOrder;
    first_order_cell_[c] = kFallback;
    fallback_now_.push_back(c);
  }
}

void Residual::end_fallback_step() {
  for (mesh::Index c : fallback_now_) first_order_cell_[c] = kHeld;
  fallback_now_.clear();
}

long Residual::release_held_cells() {
  long released = 0;
  for (char& kind : first_order_cell_)
    if (kind == kHeld) kind = kSecondOrder, ++released;
  first_order_count_ -= released;
  return released;
}

void Residual::set_body_rotation(const Eigen::Matrix3d& r) {
  body_rotation_ = r;
  body_turned_ = config_.body_axes_limiter && !r.isIdentity(0.0);
}

void Residual::set_order(int order) {
  config_.order = order;
  if (order == 2) {
    cell_w_.resize(size_t(mesh_.n_cells()));
    fade_.resize(size_t(mesh_.n_cells()));
    if (config_.cell_limiter) cell_phi_.resize(size_t(mesh_.n_cells()));
    node_w_.resize(size_t(mesh_.n_nodes()));
  }
}

void Residual::prepare(const std::vector<State>& q) {
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < mesh_.n_cells(); ++c) {
    cell_w_[c] = to_primitive(config_.gas, q[c]);
    const double e = internal_energy_fraction(config_.gas, cell_w_[c]) / eps_inf_;
    const bool smooth = config_.smooth_limiter;
    double fade = fade_ramp((e - kFadeZero) / (kFadeFull - kFadeZero), smooth);
    if (config_.density_fade > 0.0) {
      const double rho = cell_w_[c][0] / rho_inf_, lo = config_.density_fade, hi = kDensityFadeSpan * lo;
      const double density = fade_ramp((rho - lo) / (hi - lo), smooth);
      fade = smooth ? fade * density : std::min(fade, density);  // a product has no kink
    }
    fade_[c] = fade;
  }
  nodal_.evaluate(cell_w_, node_w_);
  for (size_t i = 0; i < exact_nodes_.size(); ++i) node_w_[exact_nodes_[i]] = exact_node_values_[i];
  if (body_turned_) {  // the velocities in the body's axes: u_body = R^T u (turned back on the faces)
    const Eigen::Matrix3d to_body = body_rotation_.transpose();
#pragma omp parallel for schedule(static)
    for (mesh::Index c = 0; c < mesh_.n_cells(); ++c) turn_velocity(to_body, cell_w_[c]);
#pragma omp parallel for schedule(static)
    for (mesh::Index n = 0; n < mesh_.n_nodes(); ++n) turn_velocity(to_body, node_w_[n]);
  }
  if (config_.cell_limiter && config_.limiter != Limiter::None && freeze_state_ != Freeze::Frozen)
    config_.smooth_limiter ? limit_cells_smooth() : limit_cells();
}

Vec3 Residual::increment_velocity(mesh::Index c, int k) const {
  return {increment(c, k, 1), increment(c, k, 2), increment(c, k, 3)};
}

double Residual::increment(mesh::Index c, int k, int v) const {
  const auto& t = mesh_.cell_nodes[c];
  return ((node_w_[t[(k + 1) & 3]][v] + node_w_[t[(k + 2) & 3]][v] + node_w_[t[(k + 3) & 3]][v]) / 3.0 -
          node_w_[t[k]][v]) / 4.0;  // eq. (9)
}

double Residual::epsilon2(int v, mesh::Index c, double local_min) const {
  double eps2 = eps_scale2_[v] * mesh_.volume[c];
  if (config_.local_limiter_epsilon && (v == 0 || v == 4)) {
    const double s = scale_[v], local = s * local_min / (s + local_min);  // s_inf m / (s_inf + m)
    eps2 *= local * local / (s * s);
  }
  return eps2;
}

double Residual::limited_increment(double delta, double bound, int v, mesh::Index c, double local_min) const {
  if (config_.limiter == Limiter::Minmod) return minmod(delta, bound);
  return venkatakrishnan(delta, bound, epsilon2(v, c, local_min));
}

void Residual::limit_cells() {
  const bool vector = config_.vector_limiter;
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < mesh_.n_cells(); ++c) {
    const PrimitiveArray& wc = cell_w_[c];
    PrimitiveArray lo = wc, hi = wc;
    double radius = 0.0;  // the velocity: the largest |u_j - u_c| of the neighbours
    for (int k = 0; k < 4; ++k) {
      const PrimitiveArray w = neighbour_w(c, k);
      for (int v = 0; v < 5; ++v) lo[v] = std::min(lo[v], w[v]), hi[v] = std::max(hi[v], w[v]);
      if (vector) radius = std::max(radius, velocity_difference(w, wc).norm());
    }
    PrimitiveArray phi{1, 1, 1, 1, 1};
    for (int k = 0; k < 4; ++k) {
      for (int v = 0; v < 5; ++v) {
        if (vector && v >= 1 && v <= 3) continue;
        const double delta = increment(c, k, v);
        if (delta == 0.0) continue;
        phi[v] = std::min(phi[v], limited_increment(delta, (delta > 0.0 ? hi[v] : lo[v]) - wc[v], v, c, lo[v]) / delta);
      }
      if (!vector) continue;
      // The velocity as one vector: its increment's length against the ball round u_c that holds
      // the neighbours' velocities, one factor for the three components (rotation-invariant).
      const double length = increment_velocity(c, k).norm();
      if (length > 0.0) phi[1] = std::min(phi[1], limited_increment(length, radius, 1, c, 0.0) / length);
    }
    if (vector) phi[2] = phi[3] = phi[1];
    cell_phi_[c] = phi;
  }
}

void Residual::limit_cells_smooth() {
  const bool vector = config_.vector_limiter;
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < mesh_.n_cells(); ++c) {
    const PrimitiveArray& wc = cell_w_[c];
    std::array<PrimitiveArray, 4> nb;
    for (int k = 0; k < 4; ++k) nb[k] = neighbour_w(c, k);
    // The neighbours' range, widened smoothly by the variable's own eps (its width).
    PrimitiveArray lo = wc, hi = wc, eps2{};
    for (int v = 0; v < 5; ++v) {
      if (vector && v >= 1 && v <= 3) continue;
      double local_min = 0.0;
      if (config_.local_limiter_epsilon && (v == 0 || v == 4)) {
        const double x[5] = {wc[v], nb[0][v], nb[1][v], nb[2][v], nb[3][v]};
        local_min = smooth_min_nonnegative(x, 5, kLocalScalePower);
      }
      eps2[v] = epsilon2(v, c, local_min);
      const double width = std::sqrt(eps2[v]);
      for (int k = 0; k < 4; ++k) hi[v] = smooth_max(hi[v], nb[k][v], width), lo[v] = smooth_min(lo[v], nb[k][v], width);
    }
    // The velocity ball's radius: a smooth maximum of the neighbours' smoothed distances
    // sqrt(|u_j - u_c|^2 + w^2), w the velocity's eps.
    double radius = 0.0;
    if (vector) {
      eps2[1] = epsilon2(1, c, 0.0);
      const double width = std::sqrt(eps2[1]);
      for (int k = 0; k < 4; ++k) {
        const double d = std::sqrt(velocity_difference(nb[k], wc).squaredNorm() + eps2[1]);
        radius = k == 0 ? d : smooth_max(radius, d, width);
      }
    }
    std::array<PrimitiveArray, 4> face_phi;
    for (auto& p : face_phi) p.fill(1.0);
    for (int k = 0; k < 4; ++k) {
      for (int v = 0; v < 5; ++v) {
        if (vector && v >= 1 && v <= 3) continue;
        const double delta = increment(c, k, v);
        face_phi[k][v] = venkatakrishnan_factor_smooth(delta, hi[v] - wc[v], wc[v] - lo[v], eps2[v]);
      }
      if (!vector) continue;
      const double length = increment_velocity(c, k).norm();
      face_phi[k][1] = length > 0.0 ? venkatakrishnan(length, radius, eps2[1]) / length : 1.0;
    }
    PrimitiveArray phi;
    for (int v = 0; v < 5; ++v) {
      if (vector && (v == 2 || v == 3)) continue;  // the velocity's one factor, phi[1]
      const double x[4] = {face_phi[0][v], face_phi[1][v], face_phi[2][v], face_phi[3][v]};
      phi[v] = smooth_min_nonnegative(x, 4, kFaceFactorPower);
    }
    if (vector) phi[2] = phi[3] = phi[1];
    cell_phi_[c] = phi;
  }
}

void Residual::freeze_limiter() {
  if (freeze_state_ != Freeze::Off) return;
  phi_.assign(2 * size_t(mesh_.n_faces()), {1, 1, 1, 1, 1});
  freeze_state_ = Freeze::Recording;
}

PrimitiveArray Residual::face_value(mesh::Index c, int k, const PrimitiveArray& w_other, mesh::Index f,
                                    int side) const {
  const PrimitiveArray& wc = cell_w_[c];
  const double fade = fade_[c];
  // Face scope, the velocity as one vector: its increment's length against the part of the
  // difference to the neighbour along it (eqs. 10-12 for the component along the increment;
  // rotation-invariant), one factor for the three components.
  double velocity_phi = 1.0;
  const bool face_vector = config_.vector_limiter && !config_.cell_limiter && config_.limiter != Limiter::None &&
                           freeze_state_ != Freeze::Frozen;
  if (face_vector) {
    const Vec3 d = increment_velocity(c, k);
    const double length = d.norm();
    if (length > 0.0) velocity_phi = limited_increment(length, velocity_difference(w_other, wc).dot(d) / length, 1, c, 0.0) / length;
  }
  PrimitiveArray out;
  for (int v = 0; v < 5; ++v) {
    const double delta = increment(c, k, v);
    if (config_.limiter == Limiter::None) {
      out[v] = wc[v] + fade * delta;
    } else if (freeze_state_ == Freeze::Frozen) {
      out[v] = wc[v] + fade * double(phi_[2 * size_t(f) + side][v]) * delta;
    } else {
      const double limited = config_.cell_limiter                    ? cell_phi_[c][v] * delta
                             : face_vector && v >= 1 && v <= 3       ? velocity_phi * delta
                                                                     : limited_increment(delta, w_other[v] - wc[v], v, c,
                                                                                         std::min(wc[v], w_other[v]));  // eqs. (10)-(12)
      out[v] = wc[v] + fade * limited;
      if (freeze_state_ == Freeze::Recording)
        phi_[2 * size_t(f) + side][v] = delta != 0.0 ? float(limited / delta) : 1.0f;
    }
  }
  return out;
}

PrimitiveArray Residual::neighbour_w(mesh::Index c, int k) const {
  const mesh::Index f = mesh_.cell_faces[c][k];
  const mesh::Index j = mesh_.face_owner[f] == c ? mesh_.face_neighbour[f] : mesh_.face_owner[f];
  return j >= 0 ? cell_w_[j] : boundary_neighbour(f);
}

PrimitiveArray Residual::boundary_neighbour(mesh::Index f) const {
  const auto& fn = mesh_.face_nodes[f];
  PrimitiveArray out;
  for (int v = 0; v < 5; ++v) out[v] = (node_w_[fn[0]][v] + node_w_[fn[1]][v] + node_w_[fn[2]][v]) / 3.0;
  return out;
}

bool Residual::face_states(mesh::Index f, const std::vector<State>& q, State& ql, State& qr) const {
  const mesh::Index o = mesh_.face_owner[f], nb = mesh_.face_neighbour[f];
  if (first_order_count_ > 0) {
    const char kind = std::max<char>(first_order_cell_[o], nb >= 0 ? first_order_cell_[nb] : char(kSecondOrder));
    if (kind != kSecondOrder) {
      const std::vector<State>& base = kind == kFallback ? *fallback_base_ : q;
      ql = base[o];
      if (nb >= 0) qr = base[nb];
      return config_.order == 1;
    }
  }
  if (config_.order == 1) {
    ql = q[o];
    if (nb >= 0) qr = q[nb];
    return true;
  }
  const PrimitiveArray other = nb >= 0 ? cell_w_[nb] : boundary_neighbour(f);
  // A face state must be physical (Gas::admissible: also finite, and a pressure above round-off).
  auto physical = [this](const PrimitiveArray& w) {
    return std::isfinite(w[1] + w[2] + w[3]) && config_.gas.admissible(w[0], w[4], w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  };
  PrimitiveArray wl = face_value(o, owner_local_[f], other, f, 0);
  bool ok = physical(wl);
  PrimitiveArray wr{};
  if (nb >= 0) {
    wr = face_value(nb, neighbour_local_[f], cell_w_[o], f, 1);
    ok = ok && physical(wr);
  }
  if (!ok) {  // keep the face states physical: first order here
    ql = q[o];
    if (nb >= 0) qr = q[nb];
    return false;
  }
  if (body_turned_) {  // back from the body's axes
    turn_velocity(body_rotation_, wl);
    if (nb >= 0) turn_velocity(body_rotation_, wr);
  }
  ql = to_conserved(config_.gas, wl);
  if (nb >= 0) qr = to_conserved(config_.gas, wr);
  return true;
}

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
  if (config_.order == 2) prepare(q);
  long fallbacks = 0;
#pragma omp parallel
  {
#pragma omp for schedule(static) reduction(+ : fallbacks)
    for (mesh::Index f = 0; f < nf; ++f) {
      const double area = m.face_area[f].norm();
      const Vec3 n = m.face_area[f] / area;
      const double a_t = moving ? face_speed[f] : 0.0;
      State ql, qr;
      if (!face_states(f, q, ql, qr)) ++fallbacks;
      const State flux = f < ni ? split_flux(config_.scheme, config_.gas, ql, qr, n, a_t)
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
      if (!source_volume_.empty())
        for (int k = 0; k < 5; ++k) sum[k] -= source_volume_[c][k];
      r[c] = sum;
    }
  }
  fallbacks_ = fallbacks;
  if (freeze_state_ == Freeze::Recording && config_.order == 2) freeze_state_ = Freeze::Frozen;
}

void Residual::save(io::CheckpointWriter& w) const {
  w.put("residual.first_order_cell", first_order_cell_);
  w.put("residual.first_order_count", first_order_count_);
  w.put("residual.freeze_state", freeze_state_);
  w.put("residual.phi", phi_);
}

void Residual::load(io::CheckpointReader& r) {
  r.get_empty_or("residual.first_order_cell", first_order_cell_, mesh_.n_cells());  // empty until a first fallback
  r.get("residual.first_order_count", first_order_count_);
  if (first_order_count_ < 0 || first_order_count_ > mesh_.n_cells())
    r.bad("residual.first_order_count", std::to_string(first_order_count_) + " cells of " + std::to_string(mesh_.n_cells()));
  r.get("residual.freeze_state", freeze_state_);
  if (freeze_state_ != Freeze::Off && freeze_state_ != Freeze::Recording && freeze_state_ != Freeze::Frozen)
    r.bad("residual.freeze_state", "not a limiter state");
  r.get_empty_or("residual.phi", phi_, 2 * long(mesh_.n_faces()));
}

void Residual::boundary_pressure(const std::vector<State>& q, std::vector<double>& p) {
  const mesh::Index ni = mesh_.n_interior_faces;
  p.resize(size_t(mesh_.n_boundary_faces()));
  if (config_.order == 2) prepare(q);
  for (mesh::Index f = ni; f < mesh_.n_faces(); ++f) {
    State ql, unused;
    face_states(f, q, ql, unused);
    p[f - ni] = config_.gas.pressure(ql);
  }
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
