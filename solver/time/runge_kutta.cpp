#include "runge_kutta.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ft::timestep {

RungeKutta4::RungeKutta4(flow::Residual& residual)
    : residual_(residual),
      q0_(size_t(residual.mesh().n_cells())),
      r_(size_t(residual.mesh().n_cells())),
      r0_(size_t(residual.mesh().n_cells())),
      fallback_steps_(size_t(residual.mesh().n_cells()), 0),
      fell_back_(size_t(residual.mesh().n_cells()), 0) {
  const auto& fs = residual.config().free_stream;
  const auto& gas = residual.config().gas;
  const double rho_inf = fs.state()[0], p_inf = fs.pressure();
  vacuum_rho_ = kVacuumDensity * rho_inf;
  vacuum_p_ = kVacuumDensity * p_inf;
  rho_floor_ = kVacuumFloor * rho_inf;
  p_floor_ = kVacuumFloor * p_inf;
  const double h_total = gas.gamma / (gas.gamma - 1.0) * p_inf / rho_inf + 0.5 * fs.speed() * fs.speed();
  speed_max_ = std::sqrt(2.0 * h_total);
}

bool RungeKutta4::near_vacuum(const flow::State& q) const {
  return q[0] < vacuum_rho_ || residual_.config().gas.pressure(q) < vacuum_p_;
}

bool RungeKutta4::fix_if_vacuum(const flow::State& before, flow::State& after) const {
  return residual_.config().vacuum_fix && near_vacuum(before) && fix_vacuum(after);
}

bool RungeKutta4::fix_vacuum(flow::State& q) const {
  for (double v : q)
    if (!std::isfinite(v)) return false;
  const auto& gas = residual_.config().gas;
  flow::Vec3 u = flow::Vec3::Zero();
  if (q[0] > 0.0) u = flow::Vec3(q[1], q[2], q[3]) / q[0];
  const double speed = u.norm();
  if (speed > speed_max_) u *= speed_max_ / speed;
  const double p = q[0] > 0.0 ? gas.pressure(q) : 0.0;
  q = gas.conserved({std::max(q[0], rho_floor_), u, std::max(p, p_floor_)});
  return true;
}

namespace {
constexpr int kFallbackPasses = 3;
constexpr int kHalvings = 12;

bool admissible(const flow::Gas& gas, const flow::State& q) { return gas.admissible(q); }
}  // namespace

std::vector<mesh::Index> RungeKutta4::bad_cells(const std::vector<flow::State>& q) const {
  const auto& m = residual_.mesh();
  const auto& gas = residual_.config().gas;
  // (a ghost's state is its owner's to judge: its own update here used a residual that may be wrong)
  const parallel::Distribution* d = residual_.distribution();
  auto bad = [&](mesh::Index c) { return (!d || d->owned(c)) && !admissible(gas, q[c]); };
  long count = 0;  // a parallel count first: almost always zero, and then nothing is allocated
#pragma omp parallel for reduction(+ : count) schedule(static)
  for (mesh::Index c = 0; c < m.n_cells(); ++c) count += bad(c);
  std::vector<mesh::Index> cells;
  if (count == 0) return cells;
  for (mesh::Index c = 0; c < m.n_cells(); ++c)
    if (bad(c)) cells.push_back(c);
  return cells;
}

std::string RungeKutta4::failure(const std::vector<flow::State>& q, mesh::Index bad, long iteration, int stage,
                                 bool local_steps) const {
  const auto& m = residual_.mesh();
  const auto& x = m.cell_centroid[bad];
  // A steady run's iteration, a dual-time step's pseudo-time iteration, or a time-accurate step.
  const char* what = physical_ ? "pseudo-time iteration" : local_steps ? "iteration" : "time step";
  std::ostringstream s;
  s << "non-physical state in cell " << bad;
  if (const parallel::Distribution* d = residual_.distribution()) s << " of rank " << d->rank() << "'s piece";
  s << " at (" << x.x() << ", " << x.y() << ", " << x.z() << "), " << what << " " << iteration << ", stage "
    << stage + 1 << ": density " << q[bad][0] << ", pressure " << residual_.config().gas.pressure(q[bad]);
  return s.str();
}

void RungeKutta4::set_moving_mesh(motion::AleGeometry* ale, StagePositions positions) {
  ale_ = ale;
  positions_ = std::move(positions);
}

namespace {
const std::vector<double> kNoFaceSpeed;
}

double RungeKutta4::unsteady_norm() const {
  const auto& m = residual_.mesh();
  const PhysicalTimeTerm& p = *physical_;
  const parallel::Distribution* d = residual_.distribution();
  double sum = 0;  // serial: the same sum whatever the threads (it decides when iterations stop)
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    if (d && !d->owned(c)) continue;
    const double v = (*p.volume)[c];
    const double r = (r0_[c][0] + (p.a0 * v * q0_[c][0] + p.rest[c][0]) / p.dt) / v;
    sum += r * r;
  }
  return d ? std::sqrt(d->sum(sum) / double(d->global_cells())) : std::sqrt(sum / double(m.n_cells()));
}

void RungeKutta4::update_cell(std::vector<flow::State>& q, mesh::Index c, double s) const {
  if (physical_) {  // Melson et al.: the physical term's a0 V Q^(k) implicit
    const double v = (*physical_->volume)[c], dt = physical_->dt;
    const double d = v * (1.0 + s * physical_->a0 / dt);
    for (int k = 0; k < 5; ++k) q[c][k] = (v * q0_[c][k] - s * (r_[c][k] + physical_->rest[c][k] / dt)) / d;
    return;
  }
  // V^k Q^k = V^n Q^n - alpha dt R (eq. 6); on a fixed mesh V^k = V^n.
  const auto& m = residual_.mesh();
  const double vn = ale_ ? ale_->volume_start()[c] : m.volume[c];
  const double vk = ale_ ? ale_->volume_stage()[c] : m.volume[c];
  for (int k = 0; k < 5; ++k) q[c][k] = (vn * q0_[c][k] - s * r_[c][k]) / vk;
}

void RungeKutta4::update(std::vector<flow::State>& q, const std::vector<double>& dt, double alpha) {
  const auto& m = residual_.mesh();
  const std::vector<double>& face_speed = physical_ ? *physical_->face_speed : ale_ ? ale_->face_speed() : kNoFaceSpeed;
  residual_.evaluate(q_in_, face_speed, r_);
#pragma omp parallel for schedule(static)
  for (mesh::Index c = 0; c < m.n_cells(); ++c) update_cell(q, c, alpha * dt[c]);
}

void RungeKutta4::step(std::vector<flow::State>& q, const std::vector<double>& dt_in, long iteration,
                       bool local_steps) {
  dt_ = dt_in;
  const std::vector<double>& dt = dt_;
  q0_ = q;
  if (fallback_cells_ > 0) std::fill(fell_back_.begin(), fell_back_.end(), 0);
  fallback_cells_ = 0;
  vacuum_cells_ = 0;
  if (ale_) ale_->begin_step();
  for (int k = 0; k < 4; ++k) {
    if (parallel::Distribution* d = residual_.distribution(); d && k > 0) d->exchange(q);  // the ghosts' stage states
    q_in_ = q;
    if (ale_) {
      positions_(k, kStageCoefficients[k], q_in_, x_stage_);
      ale_->to_stage(x_stage_, kStageCoefficients[k], dt[0]);
      residual_.set_wall_motion(&ale_->node_velocity());
    }
    update(q, dt, kStageCoefficients[k]);
    std::vector<mesh::Index> bad = bad_cells(q);
    const bool fallback = residual_.config().positivity_fallback;
    for (int pass = 0; fallback && !bad.empty() && pass < kFallbackPasses; ++pass) {
      for (mesh::Index c : bad)
        if (!fell_back_[c]) {
          fell_back_[c] = 1;
          ++fallback_steps_[c];
          ++fallback_cells_;
        }
      residual_.set_fallback_cells(bad, q0_);
      update(q, dt, kStageCoefficients[k]);
      bad = bad_cells(q);
    }
    // Halving a cell's step needs no new residual: redo only those cells' updates.
    for (int halving = 0; fallback && local_steps && !ale_ && !bad.empty() && halving < kHalvings; ++halving) {
      std::vector<mesh::Index> still;
      for (mesh::Index c : bad) {
        dt_[c] *= 0.5;
        update_cell(q, c, kStageCoefficients[k] * dt_[c]);
        if (!admissible(residual_.config().gas, q[c])) still.push_back(c);
      }
      bad.swap(still);
    }
    if (!bad.empty()) {
      std::vector<mesh::Index> still;
      for (mesh::Index c : bad) {
        if (fix_if_vacuum(q0_[c], q[c]))  // near vacuum already at the step's start
          ++vacuum_cells_;
        else
          still.push_back(c);
      }
      bad.swap(still);
    }
    if (k == 0) {
      r0_ = r_;  // after the fallbacks: the residual the stage actually used
      if (physical_) unsteady_residual_ = unsteady_norm();
    }
    // A distributed run fails on every rank together, with the message of the first rank that found a cell.
    std::string why = bad.empty() ? std::string() : failure(q, bad.front(), iteration, k, local_steps);
    if (const parallel::Distribution* d = residual_.distribution()) why = d->first_text(why);
    if (!why.empty()) {
      residual_.end_fallback_step();
      q = q0_;                          // the last good level
      if (ale_) ale_->restore_start();  // and its mesh
      throw NonPhysicalState(why, bad.empty() ? -1 : bad.front());
    }
  }
  residual_.end_fallback_step();
  // The new level's ghosts, for whatever reads q next (the loads' reconstruction, the next step).
  if (parallel::Distribution* d = residual_.distribution()) d->exchange(q);
}

void RungeKutta4::save(base::ArchiveWriter& w) const {
  w.put("rk.fallback_steps", fallback_steps_);
  residual_.save(w);
}

void RungeKutta4::load(base::ArchiveReader& r) {
  r.get("rk.fallback_steps", fallback_steps_, long(fallback_steps_.size()));
  residual_.load(r);
}

void time_steps(const flow::Residual& residual, const std::vector<flow::State>& q, double cfl, bool local,
                std::vector<double>& lambda, std::vector<double>& dt, const std::vector<double>* face_speed) {
  const auto& m = residual.mesh();
  residual.spectral_radius(q, face_speed ? *face_speed : kNoFaceSpeed, lambda);
  double dt_min = 1e300;
#pragma omp parallel for reduction(min : dt_min) schedule(static)
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    dt[c] = cfl * m.volume[c] / lambda[c];
    dt_min = std::min(dt_min, dt[c]);
  }
  if (!local) {
    if (const parallel::Distribution* d = residual.distribution()) {
      dt_min = 1e300;  // over the owned cells of every rank
      for (mesh::Index c = 0; c < m.n_cells(); ++c)
        if (d->owned(c)) dt_min = std::min(dt_min, dt[c]);
      dt_min = -d->max(-dt_min);
    }
    std::fill(dt.begin(), dt.end(), dt_min);
  }
}

}  // namespace ft::timestep
