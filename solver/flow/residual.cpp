#include "residual.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <string>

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
Vec3 velocity_part(const PrimitiveArray& w) { return {w[1], w[2], w[3]}; }
}  // namespace

Residual::Residual(const mesh::TetMesh& mesh, FlowConfig config)
    : mesh_(mesh),
      config_(std::move(config)),
      gas_constants_(config_.gas),
      w_inf_(to_primitive(config_.gas, config_.free_stream.state())),
      eps_inf_(internal_energy_fraction(config_.gas, w_inf_)),
      rho_inf_(w_inf_[0]),
      face_flux_(size_t(mesh.n_faces())),
      owner_local_(size_t(mesh.n_faces())),
      neighbour_local_(size_t(mesh.n_faces()), -1),
      nodal_(mesh, config_.wall_velocity_projection ? wall_tag(config_) : -1, config_.nodal_weights,
             config_.nodal_weight_clipping, config_.conserved_reconstruction) {
  set_computed_cells(mesh.n_cells(), mesh.n_cells(), mesh.n_nodes());
  cell_neighbour_.resize(size_t(mesh.n_cells()));
  face_sign_.resize(size_t(mesh.n_cells()));
  cell_side_.resize(size_t(mesh.n_cells()));
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c)
    for (int k = 0; k < 4; ++k) {
      const mesh::Index f = mesh.cell_faces[c][k];
      const bool owner = mesh.face_owner[f] == c;
      (owner ? owner_local_ : neighbour_local_)[f] = int8_t(k);
      const mesh::Index j = owner ? mesh.face_neighbour[f] : mesh.face_owner[f];
      cell_neighbour_[c][k] = j >= 0 ? j : -1 - f;
      face_sign_[c][k] = owner ? 1.0 : -1.0;
      cell_side_[c][k] = 2 * f + (owner ? 0 : 1);
    }
  set_order(config_.order);
  {
    const double k3 = config_.limiter_k * config_.limiter_k * config_.limiter_k;
    const double rho = w_inf_[0], u = config_.free_stream.speed(), p = config_.free_stream.pressure();
    // The scales of the variables reconstructed: rho, |u|, p, or rho, rho |u|, rho E.
    const double m = config_.conserved_reconstruction ? rho * u : u;
    const double e = config_.conserved_reconstruction ? config_.free_stream.state()[4] : p;
    eps_scale2_ = {k3 * rho * rho, k3 * m * m, k3 * m * m, k3 * m * m, k3 * e * e};
    scale_ = {rho, m, m, m, e};
  }
  // Nodes on exact-solution boundaries take the exact value (consistent with the condition).
  std::vector<char> exact(size_t(mesh.n_nodes()), 0);
  for (mesh::Index f = mesh.n_interior_faces; f < mesh.n_faces(); ++f)
    if (config_.boundary[mesh.boundary_tag[f - mesh.n_interior_faces]] == BoundaryKind::Exact)
      for (mesh::Index n : mesh.face_nodes[f]) exact[n] = 1;
  for (mesh::Index n = 0; n < mesh.n_nodes(); ++n)
    if (exact[n]) {
      exact_nodes_.push_back(n);
      exact_node_values_.push_back(config_.conserved_reconstruction
                                       ? config_.exact(mesh.x[n])
                                       : to_primitive(config_.gas, config_.exact(mesh.x[n])));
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
  const char next = config_.hold_first_order ? kHeld : kSecondOrder;
  for (mesh::Index c : fallback_now_) first_order_cell_[c] = next;
  if (!config_.hold_first_order) first_order_count_ -= long(fallback_now_.size());
  fallback_now_.clear();
  if (distribution_) {  // each rank decides its owned cells; the ghosts follow their owners
    first_order_cell_.resize(size_t(mesh_.n_cells()), kSecondOrder);
    distribution_->exchange(first_order_cell_);
    first_order_count_ = long(
        std::count_if(first_order_cell_.begin(), first_order_cell_.end(), [](char k) { return k != kSecondOrder; }));
  }
}

void Residual::set_computed_cells(mesh::Index owned, mesh::Index computed, mesh::Index nodes) {
  if (!(0 < owned && owned <= computed && computed <= mesh_.n_cells() && 0 < nodes && nodes <= mesh_.n_nodes()))
    throw std::invalid_argument("set_computed_cells: " + std::to_string(owned) + " owned and " +
                                std::to_string(computed) + " computed of " + std::to_string(mesh_.n_cells()) +
                                " cells, " + std::to_string(nodes) + " of " + std::to_string(mesh_.n_nodes()) +
                                " nodes");
  owned_cells_ = owned, computed_cells_ = computed, computed_nodes_ = nodes;
  active_interior_faces_ =
      mesh::Index(std::lower_bound(mesh_.face_owner.begin(), mesh_.face_owner.begin() + mesh_.n_interior_faces, owned) -
                  mesh_.face_owner.begin());
  active_boundary_faces_.clear();
  for (mesh::Index f = mesh_.n_interior_faces; f < mesh_.n_faces(); ++f)
    if (mesh_.face_owner[f] < owned) active_boundary_faces_.push_back(f);
}

long Residual::first_order_cells() const {
  if (!distribution_) return first_order_count_;
  // (the owned cells are numbered first; the list is empty until a first fallback)
  const mesh::Index owned = std::min(owned_cells_, mesh::Index(first_order_cell_.size()));
  const auto held = std::count_if(first_order_cell_.begin(), first_order_cell_.begin() + owned,
                                  [](char k) { return k != kSecondOrder; });
  return long(distribution_->sum(double(held)));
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
    if (config_.cell_limiter) cell_phi_.resize(size_t(mesh_.n_cells())), side_w_.resize(2 * size_t(mesh_.n_faces()));
    node_w_.resize(size_t(mesh_.n_nodes())), node_mean_.resize(size_t(mesh_.n_cells()));
  }
}

void Residual::prepare(const std::vector<State>& q) {
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < mesh_.n_cells(); ++c) {
    const PrimitiveArray w = to_primitive(config_.gas, q[c]);
    cell_w_[c] = config_.conserved_reconstruction ? q[c] : w;
    const bool smooth = config_.smooth_limiter;
    double fade = 1.0;
    if (config_.energy_fade) {
      const double e = internal_energy_fraction(config_.gas, w) / eps_inf_;
      fade = fade_ramp((e - kFadeZero) / (kFadeFull - kFadeZero), smooth);
    }
    if (config_.density_fade > 0.0) {
      const double rho = cell_w_[c][0] / rho_inf_, lo = config_.density_fade, hi = kDensityFadeSpan * lo;
      const double density = fade_ramp((rho - lo) / (hi - lo), smooth);
      fade = smooth ? fade * density : std::min(fade, density);  // a product has no kink
    }
    fade_[c] = fade;
  }
  nodal_.evaluate(cell_w_, node_w_, computed_nodes_);
  for (size_t i = 0; i < exact_nodes_.size(); ++i) node_w_[exact_nodes_[i]] = exact_node_values_[i];
  if (body_turned_) {  // the velocities in the body's axes: u_body = R^T u (turned back on the faces)
    const Eigen::Matrix3d to_body = body_rotation_.transpose();
#pragma omp parallel for schedule(static)
    for (mesh::Index c = 0; c < mesh_.n_cells(); ++c) turn_velocity(to_body, cell_w_[c]);
#pragma omp parallel for schedule(static)
    for (mesh::Index n = 0; n < mesh_.n_nodes(); ++n) turn_velocity(to_body, node_w_[n]);
  }
  const bool cell_scope = config_.cell_limiter && config_.limiter != Limiter::None;
  if (!(cell_scope && !config_.smooth_limiter && freeze_state_ == Freeze::Off)) {  // increments() reads it
#pragma omp parallel for schedule(static)
    for (mesh::Index c = 0; c < computed_cells_; ++c) {
      const auto& t = mesh_.cell_nodes[c];
      const PrimitiveArray* const p[4] = {&node_w_[t[0]], &node_w_[t[1]], &node_w_[t[2]], &node_w_[t[3]]};
      node_mean_[c] = node_mean(p);
    }
  }
  if (cell_scope && freeze_state_ != Freeze::Frozen) config_.smooth_limiter ? limit_cells_smooth() : limit_cells();
}

inline PrimitiveArray Residual::increments(mesh::Index c, int k) const {
  return face_increment(node_mean_[c], node_w_[mesh_.cell_nodes[c][k]]);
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
  const bool vector = config_.vector_limiter, venkatakrishnan = config_.limiter == Limiter::Venkatakrishnan;
  if (vector)
    venkatakrishnan ? limit_cells_sharp<true, true>() : limit_cells_sharp<true, false>();
  else
    venkatakrishnan ? limit_cells_sharp<false, true>() : limit_cells_sharp<false, false>();
}

template <bool kVector, bool kVenkatakrishnan>
void Residual::limit_cells_sharp() {
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < computed_cells_; ++c) {
    const PrimitiveArray& wc = cell_w_[c];
    PrimitiveArray lo = wc, hi = wc;
    double radius = 0.0;  // the velocity: the largest |u_j - u_c| of the neighbours
    for (int k = 0; k < 4; ++k) {
      const PrimitiveArray w = neighbour_w(c, k);
      for (int v = 0; v < 5; ++v) lo[v] = std::min(lo[v], w[v]), hi[v] = std::max(hi[v], w[v]);
      if (kVector) radius = std::max(radius, velocity_difference(w, wc).norm());
    }
    // Venkatakrishnan's eps^2, once per variable (the velocity's is its components').
    PrimitiveArray eps2{};
    if (kVenkatakrishnan)
      for (int v = 0; v < 5; ++v) eps2[v] = epsilon2(v, c, lo[v]);
    // eq. (9) on the four faces from one load of the four nodes.
    const auto& t = mesh_.cell_nodes[c];
    const PrimitiveArray* const p[4] = {&node_w_[t[0]], &node_w_[t[1]], &node_w_[t[2]], &node_w_[t[3]]};
    const PrimitiveArray mean = node_mean(p);
    std::array<PrimitiveArray, 4> delta;
    for (int k = 0; k < 4; ++k) delta[k] = face_increment(mean, *p[k]);
    // The smallest of the faces' factors (the limited increment over delta), kept as a
    // fraction: one division per variable instead of one per face. Each face is bounded by the
    // neighbours' range on the side its increment points to, so the bound b has the increment's
    // sign (or is 0) and Venkatakrishnan's fraction is (b^2 + 2 b d + eps^2) / (b^2 + 2 d^2 + b d
    // + eps^2); a zero increment gives 1, which never lowers the smallest.
    std::array<SmallestFraction, 5> smallest;
    auto add = [&](double d, double b, int v) {
      if (kVenkatakrishnan) {
        const double b2 = b * b, bd = b * d;
        smallest[v].add(b2 + 2.0 * bd + eps2[v], b2 + 2.0 * d * d + bd + eps2[v]);
      } else if (d != 0.0) {
        smallest[v].add(minmod(d, b) / d, 1.0);
      }
    };
    for (int k = 0; k < 4; ++k) {
      const PrimitiveArray& d = delta[k];
      for (int v = 0; v < 5; ++v) {
        if (kVector && v >= 1 && v <= 3) continue;
        add(d[v], (d[v] > 0.0 ? hi[v] : lo[v]) - wc[v], v);
      }
      if (!kVector) continue;
      // The velocity as one vector: its increment's length against the ball round u_c that holds
      // the neighbours' velocities, one factor for the three components (rotation-invariant).
      const double length = velocity_part(d).norm();
      if (length > 0.0) add(length, radius, 1);
    }
    PrimitiveArray phi;
    for (int v = 0; v < 5; ++v) phi[v] = smallest[v].value();
    if (kVector) phi[2] = phi[3] = phi[1];
    store_cell_limited(c, phi, delta);
  }
}

void Residual::store_cell_limited(mesh::Index c, const PrimitiveArray& phi,
                                  const std::array<PrimitiveArray, 4>& delta) {
  if (freeze_state_ == Freeze::Recording) cell_phi_[c] = phi;  // (read by face_value_any only)
  const PrimitiveArray& wc = cell_w_[c];
  const double fade = fade_[c];
  for (int k = 0; k < 4; ++k) {
    PrimitiveArray& out = side_w_[size_t(cell_side_[c][k])];
    for (int v = 0; v < 5; ++v) out[v] = wc[v] + fade * (phi[v] * delta[k][v]);
  }
}

void Residual::limit_cells_smooth() {
  const bool vector = config_.vector_limiter;
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < computed_cells_; ++c) {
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
      for (int k = 0; k < 4; ++k)
        hi[v] = smooth_max(hi[v], nb[k][v], width), lo[v] = smooth_min(lo[v], nb[k][v], width);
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
    std::array<PrimitiveArray, 4> face_phi, delta;
    for (auto& p : face_phi) p.fill(1.0);
    for (int k = 0; k < 4; ++k) {
      delta[k] = increments(c, k);
      const PrimitiveArray& d = delta[k];
      for (int v = 0; v < 5; ++v) {
        if (vector && v >= 1 && v <= 3) continue;
        face_phi[k][v] = venkatakrishnan_factor_smooth(d[v], hi[v] - wc[v], wc[v] - lo[v], eps2[v]);
      }
      if (!vector) continue;
      const double length = velocity_part(d).norm();
      face_phi[k][1] = length > 0.0 ? venkatakrishnan(length, radius, eps2[1]) / length : 1.0;
    }
    PrimitiveArray phi;
    for (int v = 0; v < 5; ++v) {
      if (vector && (v == 2 || v == 3)) continue;  // the velocity's one factor, phi[1]
      const double x[4] = {face_phi[0][v], face_phi[1][v], face_phi[2][v], face_phi[3][v]};
      phi[v] = smooth_min_nonnegative(x, 4, kFaceFactorPower);
    }
    if (vector) phi[2] = phi[3] = phi[1];
    store_cell_limited(c, phi, delta);
  }
}

void Residual::freeze_limiter() {
  if (freeze_state_ != Freeze::Off) return;
  phi_.assign(2 * size_t(mesh_.n_faces()), {1, 1, 1, 1, 1});
  freeze_state_ = Freeze::Recording;
}

template <Residual::FaceMode kMode>
inline PrimitiveArray Residual::face_value(mesh::Index c, int k, const PrimitiveArray& w_other, mesh::Index f,
                                           int side) const {
  if constexpr (kMode == FaceMode::CellLimited) {
    return side_w_[2 * size_t(f) + side];  // limit_cells
  } else if constexpr (kMode == FaceMode::Generic) {
    return face_value_any(c, k, w_other, f, side);
  } else {  // face scope, component by component, live: eqs. (10)-(12) or Venkatakrishnan's form
    const PrimitiveArray& wc = cell_w_[c];
    const double fade = fade_[c];
    const PrimitiveArray delta = increments(c, k);
    PrimitiveArray out;
    for (int v = 0; v < 5; ++v) {
      const double limited = kMode == FaceMode::Minmod ? minmod(delta[v], w_other[v] - wc[v])
                                                       : venkatakrishnan(delta[v], w_other[v] - wc[v],
                                                                         epsilon2(v, c, std::min(wc[v], w_other[v])));
      out[v] = wc[v] + fade * limited;
    }
    return out;
  }
}

PrimitiveArray Residual::face_value_any(mesh::Index c, int k, const PrimitiveArray& w_other, mesh::Index f,
                                        int side) const {
  if (config_.cell_limiter && config_.limiter != Limiter::None && freeze_state_ != Freeze::Frozen) {
    if (freeze_state_ == Freeze::Recording) {
      const PrimitiveArray delta = increments(c, k);
      for (int v = 0; v < 5; ++v) phi_[2 * size_t(f) + side][v] = delta[v] != 0.0 ? float(cell_phi_[c][v]) : 1.0f;
    }
    return side_w_[2 * size_t(f) + side];  // limit_cells
  }
  const PrimitiveArray& wc = cell_w_[c];
  const double fade = fade_[c];
  const PrimitiveArray delta = increments(c, k);
  // Face scope, the velocity as one vector: its increment's length against the part of the
  // difference to the neighbour along it (eqs. 10-12 for the component along the increment;
  // rotation-invariant), one factor for the three components.
  double velocity_phi = 1.0;
  const bool face_vector = config_.vector_limiter && !config_.cell_limiter && config_.limiter != Limiter::None &&
                           freeze_state_ != Freeze::Frozen;
  if (face_vector) {
    const Vec3 d = velocity_part(delta);
    const double length = d.norm();
    if (length > 0.0)
      velocity_phi = limited_increment(length, velocity_difference(w_other, wc).dot(d) / length, 1, c, 0.0) / length;
  }
  PrimitiveArray out;
  for (int v = 0; v < 5; ++v) {
    if (config_.limiter == Limiter::None) {
      out[v] = wc[v] + fade * delta[v];
    } else if (freeze_state_ == Freeze::Frozen) {
      out[v] = wc[v] + fade * double(phi_[2 * size_t(f) + side][v]) * delta[v];
    } else {
      const double limited =
          face_vector && v >= 1 && v <= 3
              ? velocity_phi * delta[v]
              : limited_increment(delta[v], w_other[v] - wc[v], v, c, std::min(wc[v], w_other[v]));  // eqs. (10)-(12)
      out[v] = wc[v] + fade * limited;
      if (freeze_state_ == Freeze::Recording)
        phi_[2 * size_t(f) + side][v] = delta[v] != 0.0 ? float(limited / delta[v]) : 1.0f;
    }
  }
  return out;
}

PrimitiveArray Residual::neighbour_w(mesh::Index c, int k) const {
  const mesh::Index j = cell_neighbour_[c][k];
  return j >= 0 ? cell_w_[j] : boundary_neighbour(-1 - j);
}

PrimitiveArray Residual::boundary_neighbour(mesh::Index f) const {
  const auto& fn = mesh_.face_nodes[f];
  PrimitiveArray out;
  for (int v = 0; v < 5; ++v) out[v] = (node_w_[fn[0]][v] + node_w_[fn[1]][v] + node_w_[fn[2]][v]) / 3.0;
  return out;
}

template <Residual::FaceMode kMode>
bool Residual::face_states(mesh::Index f, const std::vector<State>& q, PrimitiveArray& wl, PrimitiveArray& wr) const {
  const mesh::Index o = mesh_.face_owner[f], nb = mesh_.face_neighbour[f];
  const Gas& gas = config_.gas;
  if (first_order_count_ > 0) {  // (a test every loop takes: held cells are common near a vacuum)
    const char kind = std::max<char>(first_order_cell_[o], nb >= 0 ? first_order_cell_[nb] : char(kSecondOrder));
    if (kind != kSecondOrder) {
      const std::vector<State>& base = kind == kFallback ? *fallback_base_ : q;
      wl = to_primitive(gas, base[o]);
      if (nb >= 0) wr = to_primitive(gas, base[nb]);
      return config_.order == 1;
    }
  }
  if (kMode == FaceMode::Generic && config_.order == 1) {
    wl = to_primitive(gas, q[o]);
    if (nb >= 0) wr = to_primitive(gas, q[nb]);
    return true;
  }
  PrimitiveArray other;  // (the cell-scope limiter's face values are at hand)
  if (kMode != FaceMode::CellLimited) other = nb >= 0 ? cell_w_[nb] : boundary_neighbour(f);
  // A face state must be physical (GasConstants::admissible: also finite, and a pressure above
  // round-off).
  wl = face_primitive(face_value<kMode>(o, owner_local_[f], other, f, 0));
  bool ok = gas_constants_.admissible(wl);
  if (nb >= 0) {
    wr = face_primitive(face_value<kMode>(nb, neighbour_local_[f], cell_w_[o], f, 1));
    ok = ok && gas_constants_.admissible(wr);
  }
  if (!ok && config_.face_fallback) {  // keep the face states physical: first order here
    wl = to_primitive(gas, q[o]);
    if (nb >= 0) wr = to_primitive(gas, q[nb]);
    return false;
  }
  if (body_turned_) {  // back from the body's axes
    turn_velocity(body_rotation_, wl);
    if (nb >= 0) turn_velocity(body_rotation_, wr);
  }
  return true;
}

State Residual::boundary_flux(mesh::Index f, const PrimitiveArray& wi, const Vec3& n, double a_t) const {
  const int32_t tag = mesh_.boundary_tag[f - mesh_.n_interior_faces];
  switch (config_.boundary[tag]) {
    case BoundaryKind::SlipWall: {
      const double p = wi[4];
      return {0.0, p * n.x(), p * n.y(), p * n.z(), p * a_t};
    }
    case BoundaryKind::FarField:
      return kernel::split_flux(config_.scheme, gas_constants_, wi, w_inf_, n, a_t);
    case BoundaryKind::Exact:
      return kernel::split_flux(config_.scheme, gas_constants_, wi,
                                to_primitive(config_.gas, config_.exact(mesh_.face_centroid[f])), n, a_t);
  }
  return {};
}

void Residual::evaluate(const std::vector<State>& q, const std::vector<double>& face_speed, std::vector<State>& r) {
  const mesh::TetMesh& m = mesh_;
  const mesh::Index nc = m.n_cells();
  if (config_.order == 2) prepare(q);
  // The face loop compiled for the common settings, with no flag tested inside it.
  FaceMode mode = FaceMode::Generic;
  if (config_.order == 2 && freeze_state_ == Freeze::Off) {
    if (config_.cell_limiter && config_.limiter != Limiter::None)
      mode = FaceMode::CellLimited;
    else if (!config_.cell_limiter && !config_.vector_limiter && config_.limiter != Limiter::None)
      mode = config_.limiter == Limiter::Minmod ? FaceMode::Minmod : FaceMode::Venkatakrishnan;
  }
  switch (mode) {
    case FaceMode::Generic:
      fallbacks_ = face_fluxes<FaceMode::Generic>(q, face_speed);
      break;
    case FaceMode::CellLimited:
      fallbacks_ = face_fluxes<FaceMode::CellLimited>(q, face_speed);
      break;
    case FaceMode::Minmod:
      fallbacks_ = face_fluxes<FaceMode::Minmod>(q, face_speed);
      break;
    case FaceMode::Venkatakrishnan:
      fallbacks_ = face_fluxes<FaceMode::Venkatakrishnan>(q, face_speed);
      break;
  }
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (mesh::Index c = 0; c < nc; ++c) {
      if (c >= owned_cells_) {  // a ghost of a distributed run: its owner's to compute
        r[c] = State{};
        continue;
      }
      State sum{0, 0, 0, 0, 0};
      for (int j = 0; j < 4; ++j) {
        const mesh::Index f = m.cell_faces[c][j];
        const double sign = face_sign_[c][j];
        for (int k = 0; k < 5; ++k) sum[k] += sign * face_flux_[f][k];
      }
      if (!source_volume_.empty())
        for (int k = 0; k < 5; ++k) sum[k] -= source_volume_[c][k];
      r[c] = sum;
    }
  }
  if (freeze_state_ == Freeze::Recording && config_.order == 2) freeze_state_ = Freeze::Frozen;
}

template <Residual::FaceMode kMode>
long Residual::face_fluxes(const std::vector<State>& q, const std::vector<double>& face_speed) {
  const mesh::TetMesh& m = mesh_;
  const mesh::Index ni = m.n_interior_faces;
  const bool moving = !face_speed.empty();
  const GasConstants gas = gas_constants_;  // (in registers: the loop's stores might alias members)
  const FluxScheme scheme = config_.scheme;
  long fallbacks = 0;
  // The owned cells' faces: the interior ones a prefix (faces are sorted by owner), the boundary
  // ones listed (every face, in one process).
  const mesh::Index active = active_interior_faces_, count = active + mesh::Index(active_boundary_faces_.size());
  const mesh::Index* boundary = active_boundary_faces_.data();
  // The interior faces come in owner order, so the owner's values stream and the neighbour's are
  // a cache miss a face: the face-scope loops ask for the neighbour's cell value, nodal mean and
  // nodes kPrefetchFaces faces ahead, and for the node opposite the face half as far ahead (its
  // index is in cache by then). The cell-scope limiter's face values stream.
  const bool prefetch = kMode != FaceMode::CellLimited && config_.order == 2;
  const mesh::Index prefetched = std::max<mesh::Index>(active - kPrefetchFaces, 0);
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (mesh::Index i = 0; i < count; ++i) {
    const mesh::Index f = i < active ? i : boundary[i - active];
    if (prefetch && i < prefetched) {
      const mesh::Index far = m.face_neighbour[i + kPrefetchFaces], g = i + kPrefetchFaces / 2;
      __builtin_prefetch(&cell_w_[far]);
      __builtin_prefetch(&node_mean_[far]);
      __builtin_prefetch(&m.cell_nodes[far]);
      __builtin_prefetch(&node_w_[m.cell_nodes[m.face_neighbour[g]][neighbour_local_[g]]]);
    }
    const double area = m.face_area[f].norm();
    const Vec3 n = m.face_area[f] * (1.0 / area);
    const double a_t = moving ? face_speed[f] : 0.0;
    PrimitiveArray wl, wr;
    if (!face_states<kMode>(f, q, wl, wr)) ++fallbacks;
    const State flux = f < ni ? kernel::split_flux(scheme, gas, wl, wr, n, a_t) : boundary_flux(f, wl, n, a_t);
    for (int k = 0; k < 5; ++k) face_flux_[f][k] = flux[k] * area;
  }
  return fallbacks;
}

double Residual::streamed_bytes() const {
  const double nc = mesh_.n_cells(), nf = mesh_.n_faces(), nn = mesh_.n_nodes(),
               stencil = double(mesh_.node_cells.size());
  constexpr double kState = sizeof(State), kIndex = sizeof(mesh::Index);
  // Face loop: normals, owner and neighbour, the flux out; gather: each cell's faces, their
  // owners and fluxes, the residual out.
  double bytes = nf * (sizeof(Vec3) + 2 * kIndex + kState) + nc * (4 * kIndex + kState) + nf * (kIndex + kState);
  if (config_.order == 1) return bytes + nc * kState;  // the states, read by the face loop
  const double cell_values = nc * sizeof(PrimitiveArray), node_values = nn * sizeof(PrimitiveArray);
  bytes += nc * kState + cell_values + nc * sizeof(double);  // prepare: q in, w and fade out
  bytes += (nn + 1) * kIndex + stencil * (kIndex + sizeof(double)) + cell_values + node_values;  // nodal averages
  bytes += nf * 2 * sizeof(int8_t) + cell_values;  // the face loop's local face indices and cell values
  const bool cell_scope = config_.cell_limiter && config_.limiter != Limiter::None;
  if (cell_scope) {
    // limit_cells: cell values, faces, neighbours, nodes, node values, fade, volume in; the four
    // face values out (per face side), with their sides' indices; the face loop reads those.
    bytes += cell_values + nc * 4 * kIndex + nf * 2 * kIndex + nc * 4 * kIndex + node_values + 2 * nc * sizeof(double);
    bytes += nc * 4 * kIndex + 2 * 2 * nf * sizeof(PrimitiveArray);
  } else {
    bytes += nc * 4 * kIndex + node_values + cell_values;  // the nodes' means: cell nodes, node values in, means out
    bytes += cell_values + nc * 4 * kIndex + node_values + nc * sizeof(double);     // the face loop: means, nodes, fade
    if (config_.limiter == Limiter::Venkatakrishnan) bytes += nc * sizeof(double);  // the volume (eps)
  }
  return bytes;
}

Residual::OperationCount Residual::operation_count(const std::vector<State>& q) {
  OperationCount out;
  const mesh::TetMesh& m = mesh_;
  const double nc = m.n_cells(), nf = m.n_faces(), ni = m.n_interior_faces, nb = nf - ni;
  const bool second = config_.order == 2, van_leer = config_.scheme != FluxScheme::StegerWarming;
  const int subsonic_flops =
      config_.scheme == FluxScheme::VanLeerHaenel ? kernel::kVanLeerHaenelSubsonicFlops : kernel::kVanLeerSubsonicFlops;
  const bool cell_scope = config_.cell_limiter && config_.limiter != Limiter::None;
  if (second) prepare(q);
  // The flux sides: van Leer's branch at each side's face state (as the face loop computes it).
  double flux_sides = 0.0, far_field = 0.0, walls = 0.0;
  for (mesh::Index f = 0; f < m.n_faces(); ++f) {
    PrimitiveArray wl, wr;
    face_states<FaceMode::Generic>(f, q, wl, wr);
    const Vec3 n = m.face_area[f].normalized();
    const bool interior = f < m.n_interior_faces;
    const BoundaryKind kind =
        interior ? BoundaryKind::FarField : config_.boundary[m.boundary_tag[f - m.n_interior_faces]];
    if (kind == BoundaryKind::SlipWall) {
      walls += 1;
      continue;
    }
    if (!interior) far_field += 1;
    const PrimitiveArray& right = interior ? wr : w_inf_;
    for (int side = 0; side < 2; ++side) {
      const PrimitiveArray& w = side == 0 ? wl : right;
      const kernel::VanLeerBranch b = kernel::van_leer_branch(gas_constants_, w, n, 0.0, side == 0 ? 1.0 : -1.0);
      (b == kernel::VanLeerBranch::Subsonic     ? out.subsonic_sides
       : b == kernel::VanLeerBranch::Supersonic ? out.supersonic_sides
                                                : out.zero_sides)++;
      flux_sides +=
          van_leer ? kernel::kVanLeerCommonFlops + (b == kernel::VanLeerBranch::Subsonic     ? subsonic_flops
                                                    : b == kernel::VanLeerBranch::Supersonic ? kernel::kAleFluxFlops
                                                                                             : 0)
                   : kernel::kStegerWarmingFlops;
    }
  }
  // The face loop: |S| (6), 1 / |S| and the unit normal (4), the flux times |S| (5); the split
  // flux's sum on interior and far-field faces, the slip wall's p n and p a_t (4).
  double flops = nf * 15 + (ni + far_field) * kernel::kSplitFluxSumFlops + walls * 4 + flux_sides;
  flops += nc * 4 * 5 * 2;  // the gather: four faces, five sums of a signed flux
  if (!second) {
    out.flops = flops + (ni * 2 + nb) * 13;  // to_primitive on each side (13)
    return out;
  }
  if (config_.smooth_limiter || (config_.vector_limiter && !cell_scope)) return out;
  // prepare: to_primitive (13), the internal-energy fraction (12) over eps_inf (1), the fade's
  // ramp (4); the density fade (8).
  flops += nc * (13 + (config_.energy_fade ? 12 + 1 + 4 : 0) + (config_.density_fade > 0.0 ? 8 : 0));
  // Nodal averages: a weighted sum of five values for each of a node's cells; the slip wall's
  // normal velocity taken off (11 a wall node).
  flops += double(m.node_cells.size()) * 5 * 2 + double(nodal_.wall_nodes()) * 11;
  flops += nb * 5 * 3;  // boundary faces' mean nodal values (the neighbour beyond them)
  const bool venkat = config_.limiter == Limiter::Venkatakrishnan;
  const double local_eps = config_.local_limiter_epsilon ? 2 * 7 : 0;  // density and pressure's local scale
  const double sides = ni * 2 + nb;
  flops += sides * 10;                                        // GasConstants::admissible of each face state
  if (config_.conserved_reconstruction) flops += sides * 13;  // each face state to primitive
  if (cell_scope) {
    // limit_cells: the neighbours' range (4 x 5 min and max), eps^2 (5, and the local scale),
    // the four nodes' mean (20) and the four faces' increments (4 x 10), for each face and
    // variable the bound and its fraction (13 Venkatakrishnan, 9 minmod), five divisions, and
    // the four limited, faded face values (4 x 5 x 3).
    const double vector_faces = 2 * 13 + 6 + 13;  // (the velocity as one vector: its length's factor)
    const double per_face = config_.vector_limiter ? vector_faces : 5 * (venkat ? 13 : 9);
    const double radius = config_.vector_limiter ? 4 * 10 : 0;
    flops += nc * (4 * 5 * 2 + radius + (venkat ? 5 + local_eps : 0) + 20 + 4 * 10 + 4 * per_face + 5 + 4 * 5 * 3);
  } else if (config_.limiter == Limiter::None) {
    flops += nc * 20 + sides * (10 + 5 * 2);  // the nodes' means; per face side the increments, w + fade delta
  } else {
    // The nodes' means (20); per face side the increments (10), and per variable the difference
    // to the neighbour, the limiter (and Venkatakrishnan's eps^2 from the volume and the smaller
    // value) and w + fade phi delta.
    const double per_variable = 1 + (venkat ? kVenkatakrishnanFlops + 2 : kMinmodFlops) + 2;
    flops += nc * 20 + sides * (10 + 5 * per_variable + (venkat ? local_eps : 0));
  }
  out.flops = flops;
  return out;
}

void Residual::save(base::ArchiveWriter& w) const {
  w.put("residual.first_order_cell", first_order_cell_);
  w.put("residual.first_order_count", first_order_count_);
  w.put("residual.freeze_state", freeze_state_);
  w.put("residual.phi", phi_);
}

void Residual::load(base::ArchiveReader& r) {
  r.get_empty_or("residual.first_order_cell", first_order_cell_, mesh_.n_cells());  // empty until a first fallback
  r.get("residual.first_order_count", first_order_count_);
  if (first_order_count_ < 0 || first_order_count_ > mesh_.n_cells())
    r.bad("residual.first_order_count",
          std::to_string(first_order_count_) + " cells of " + std::to_string(mesh_.n_cells()));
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
    PrimitiveArray wl, unused;
    face_states<FaceMode::Generic>(f, q, wl, unused);
    p[f - ni] = wl[4];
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
