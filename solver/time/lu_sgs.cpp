#include "lu_sgs.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "flow/flux.hpp"
#include "time/runge_kutta.hpp"

namespace ft::timestep {

namespace {
constexpr double kMaxChange = 0.2;
constexpr double kCollapse = 0.5;  // an update asking for more than half a cell's density
}  // namespace

LuSgs::LuSgs(const flow::Residual& residual, int blocks)
    : residual_(residual),
      blocks_(blocks >= 1 ? blocks : throw std::invalid_argument("LU-SGS: at least one block")),
      face_lambda_(size_t(residual.mesh().n_faces())),
      face_normal_(size_t(residual.mesh().n_faces())),
      face_size_(size_t(residual.mesh().n_faces())),
      cell_state_(size_t(residual.mesh().n_cells())),
      inverse_diagonal_(size_t(residual.mesh().n_cells())),
      diagonal_(size_t(residual.mesh().n_cells())),
      lambda_sum_(size_t(residual.mesh().n_cells())),
      fraction_(size_t(residual.mesh().n_cells())),
      fixed_(size_t(residual.mesh().n_cells())),
      troubled_flag_(size_t(residual.mesh().n_cells())) {}

void LuSgs::solve(const std::vector<flow::State>& q, const std::vector<flow::State>& r_star,
                  const std::vector<double>& face_speed, const std::vector<double>& volume, double a0_over_dt,
                  double cfl, std::vector<flow::State>& dq) {
  const mesh::TetMesh& m = residual_.mesh();
  const flow::Gas& gas = residual_.config().gas;
  const flow::GasConstants constants(gas);
  const mesh::Index nc = m.n_cells();
  const bool moving = !face_speed.empty();
  // What the serial sweeps need of each cell and face, computed once here on all threads: the
  // state's 1 / rho, velocity and pressure, the unit normals and areas, and 1 / D_i. A distributed
  // run's piece needs them of its owned cells and their faces (and the face ghosts' states).
  const mesh::Index swept = residual_.owned_cells(), computed = residual_.computed_cells();
  const mesh::Index active = residual_.active_interior_faces();
  const std::vector<mesh::Index>& boundary = residual_.active_boundary_faces();
  const mesh::Index face_count = active + mesh::Index(boundary.size());
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < computed; ++c) {
    const flow::PrimitiveArray w = flow::to_primitive(gas, q[c]);
    cell_state_[c] = {1.0 / w[0], w[1], w[2], w[3], w[4]};
  }
  auto velocity = [&](mesh::Index c) { return flow::Vec3(cell_state_[c][1], cell_state_[c][2], cell_state_[c][3]); };
  auto wave_speed = [&](mesh::Index c, const flow::Vec3& n, double a_t) {
    const auto& w = cell_state_[c];
    return std::abs(velocity(c).dot(n) - a_t) + std::sqrt(constants.gamma * w[4] * w[0]);
  };
#pragma omp parallel for schedule(static)
  for (mesh::Index i = 0; i < face_count; ++i) {
    const mesh::Index f = i < active ? i : boundary[size_t(i - active)];
    const double area = m.face_area[f].norm();
    const flow::Vec3 n = m.face_area[f] * (1.0 / area);
    face_normal_[f] = n;
    face_size_[f] = area;
    const double a_t = moving ? face_speed[f] : 0.0;
    const mesh::Index nb = m.face_neighbour[f];
    double lambda = wave_speed(m.face_owner[f], n, a_t);
    if (nb >= 0) lambda = std::max(lambda, wave_speed(nb, n, a_t));
    face_lambda_[f] = lambda * area;
  }
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < swept; ++c) {
    double sum = 0;
    for (mesh::Index f : m.cell_faces[c]) sum += face_lambda_[f];
    lambda_sum_[c] = sum;
    diagonal_[c] = sum * (1.0 / cfl + 0.5) + a0_over_dt * volume[c];
    inverse_diagonal_[c] = 1.0 / diagonal_[c];
  }
  // 1/2 (dF_j - lambda_f dQ_j) over the faces of cell i whose neighbour j passes `take`.
  auto off_diagonal = [&](mesh::Index i, auto take) {
    flow::State acc{0, 0, 0, 0, 0};
    for (mesh::Index f : m.cell_faces[i]) {
      const bool owner = m.face_owner[f] == i;
      const mesh::Index j = owner ? m.face_neighbour[f] : m.face_owner[f];
      if (j < 0 || !take(j)) continue;
      const double sign = owner ? 1.0 : -1.0, area = face_size_[f];
      const flow::Vec3 n = sign * face_normal_[f];  // out of cell i
      const double a_t = moving ? sign * face_speed[f] : 0.0;
      const flow::State df = flow::kernel::ale_flux_jacobian_times(constants, q[j], cell_state_[j][0], velocity(j),
                                                                   cell_state_[j][4], n, a_t, dq[j]);
      for (int k = 0; k < 5; ++k) acc[k] += 0.5 * (df[k] * area - face_lambda_[f] * dq[j][k]);
    }
    return acc;
  };
  mesh::Index first_nonfinite = nc;  // where a NaN would enter the sweeps (apply() names it)
#pragma omp parallel for reduction(min : first_nonfinite) schedule(static)
  for (mesh::Index c = 0; c < swept; ++c) {
    bool finite = std::isfinite(diagonal_[c]);
    for (double v : r_star[c]) finite = finite && std::isfinite(v);
    if (!finite) first_nonfinite = std::min(first_nonfinite, c);
  }
  nonfinite_cell_ = first_nonfinite < nc ? first_nonfinite : -1;
  // Each block of cells sweeps on its own (the couplings to other blocks left out), the blocks
  // on all threads: the same bits on any number of threads. A distributed run's piece sweeps its
  // owned cells (numbered first), its ghosts' changes zero: a block-Jacobi coupling between the
  // ranks' pieces too.
  for (mesh::Index c = swept; c < nc; ++c) dq[c] = flow::State{};
#pragma omp parallel for schedule(static)
  for (int b = 0; b < blocks_; ++b) {
    const mesh::Index lo = mesh::Index(long(swept) * b / blocks_), hi = mesh::Index(long(swept) * (b + 1) / blocks_);
    for (mesh::Index i = lo; i < hi; ++i) {  // forward: the block's lower neighbours are done
      const flow::State acc = off_diagonal(i, [i, lo](mesh::Index j) { return j < i && j >= lo; });
      for (int k = 0; k < 5; ++k) dq[i][k] = (-r_star[i][k] - acc[k]) * inverse_diagonal_[i];
    }
    for (mesh::Index i = hi - 1; i >= lo; --i) {  // backward: the block's upper neighbours are final
      const flow::State acc = off_diagonal(i, [i, hi](mesh::Index j) { return j > i && j < hi; });
      for (int k = 0; k < 5; ++k) dq[i][k] -= acc[k] * inverse_diagonal_[i];
    }
  }
}

void LuSgs::apply(std::vector<flow::State>& q, const std::vector<flow::State>& dq, long step_index,
                  const VacuumFix& vacuum_fix) {
  const flow::Gas& gas = residual_.config().gas;
  const mesh::Index nc = residual_.mesh().n_cells();
  auto admissible = [&](const flow::State& t) { return gas.admissible(t); };
  mesh::Index bad = nc;
#pragma omp parallel for reduction(min : bad) schedule(static)
  for (mesh::Index c = 0; c < nc; ++c) {
    bool finite = true;
    for (double v : dq[c]) finite = finite && std::isfinite(v);
    if (!finite) bad = std::min(bad, c);
  }
  if (bad == nc) {  // the fraction of each cell's update first, so that a failure leaves q as it was
#pragma omp parallel for reduction(min : bad) schedule(static)
    for (mesh::Index c = 0; c < nc; ++c) {
      // At most kMaxChange of the cell's density and (linearised) pressure in one iteration.
      const flow::Primitive w = gas.primitive(q[c]);
      const flow::Vec3 dm(dq[c][1], dq[c][2], dq[c][3]);
      const double dp = (gas.gamma - 1.0) * (dq[c][4] - w.u.dot(dm) + 0.5 * w.u.squaredNorm() * dq[c][0]);
      double s = 1.0;
      if (std::abs(dq[c][0]) > kMaxChange * w.rho) s = kMaxChange * w.rho / std::abs(dq[c][0]);
      if (std::abs(dp) > kMaxChange * w.p) s = std::min(s, kMaxChange * w.p / std::abs(dp));
      int halving = 0;
      for (; halving <= 10; ++halving, s *= 0.5) {
        flow::State t = q[c];
        for (int k = 0; k < 5; ++k) t[k] += s * dq[c][k];
        if (admissible(t)) break;
      }
      if (halving > 10) {
        flow::State t = q[c];
        for (int k = 0; k < 5; ++k) t[k] += dq[c][k];
        fixed_[c] = vacuum_fix && vacuum_fix(q[c], t) ? t : q[c];  // else this iteration leaves the cell as it is
        s = 0.0;
      }
      fraction_[c] = s;
      troubled_flag_[c] = halving > 0 || dq[c][0] < -kCollapse * w.rho;
    }
  }
  // A distributed run fails on every rank together, with the message of the first rank that found a cell.
  const mesh::Index origin = bad == nc ? -1 : nonfinite_cell_ >= 0 ? nonfinite_cell_ : bad;
  std::string why;
  if (origin >= 0) {
    const auto& x = residual_.mesh().cell_centroid[origin];
    std::ostringstream e;
    e << "non-physical LU-SGS update in cell " << origin;
    if (const parallel::Distribution* d = residual_.distribution()) e << " of rank " << d->rank() << "'s piece";
    e << " at (" << x.x() << ", " << x.y() << ", " << x.z() << "), step " << step_index + 1 << ": density "
      << q[origin][0] << ", pressure " << gas.pressure(q[origin]);
    if (origin != bad)
      e << "; its residual is not finite (the sweeps carried it to other cells, down to cell " << bad << ")";
    else
      e << ", update of density " << dq[bad][0];
    why = e.str();
  }
  if (const parallel::Distribution* d = residual_.distribution()) why = d->first_text(why);
  if (!why.empty()) throw NonPhysicalState(why, origin);
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < nc; ++c) {
    if (fraction_[c] == 0.0)
      q[c] = fixed_[c];
    else
      for (int k = 0; k < 5; ++k) q[c][k] += fraction_[c] * dq[c][k];
  }
  troubled_.clear();
  for (mesh::Index c = 0; c < nc; ++c)
    if (troubled_flag_[c]) troubled_.push_back(c);
}

}  // namespace ft::timestep
