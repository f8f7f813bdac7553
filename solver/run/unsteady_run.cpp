#include "unsteady_run.hpp"

#include <array>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "base/seconds_since.hpp"
#include "io/checkpoint.hpp"
#include "io/output_file.hpp"
#include "motion/rigid_motion.hpp"

namespace ft::run {

namespace {
constexpr double kDeg = M_PI / 180.0;
using base::seconds_since;
}  // namespace

UnsteadyRun::UnsteadyRun(flow::Residual& residual_, mesh::TetMesh& m_, std::vector<flow::State>& q_,
                         const CaseOptions& c_, const std::function<void(const UnsteadyRow&)>& row,
                         const Checkpointing& checkpoints)
    : t_start_(Clock::now()),
      residual(residual_),
      m(m_),
      q(q_),
      c(c_),
      free(c_.dynamics.mode == BodyMotion::Free),
      pitch{c_.dynamics.inertia, c_.dynamics.damping, residual_.config().free_stream.dynamic_pressure(),
            flow::kReferenceArea, 1.0},
      ale(m_),
      row_(row),
      checkpoints_(checkpoints),
      rigid_(c_.dynamics.mesh_motion == MeshMotion::Rigid),
      x0_(m_.x),
      springs_(spring_analogy(m_, c_)),
      criterion_({c_.dynamics.trim_criterion == TrimCriterionKind::Band, c_.dynamics.trim_window,
                  c_.dynamics.trim_rate_tol, c_.dynamics.trim_cm_tol, c_.dynamics.trim_band_time,
                  c_.dynamics.trim_band_deg}),
      fitted_(c_.dynamics.trim_fit_time, c_.dynamics.trim_fit_deg),
      cycle_({c_.dynamics.limit_cycle_periods, c_.dynamics.limit_cycle_amplitude_tol,
              c_.dynamics.limit_cycle_mean_tol_deg}) {
  springs_.set_distribution(residual.distribution());
  s = free ? dynamics::PitchState{0.0, 0.0} : prescribed(0.0);  // theta(0) = 0 in all modes
  l = loads(q, 0.0);
  if (c.dynamics.inner_limiter != InnerLimiter::Steady)
    residual.unfreeze_limiter();  // a steady start may have frozen it; the shocks move now
  // The rigid core's radius is part of the run's kind: a resume with another one would join two
  // different meshes' motions in one history.
  kind_ = word(c.dynamics.time_integration) + " " + word(c.dynamics.mode) + " " + word(c.dynamics.mesh_motion);
  if (!rigid_ && c.dynamics.rigid_core_radius > 0) {
    std::ostringstream r;
    r << std::setprecision(17) << c.dynamics.rigid_core_radius;
    kind_ += ", rigid core " + r.str();
  }
}

flow::Loads UnsteadyRun::loads(const std::vector<flow::State>& state, double theta) {
  const auto& fs = residual.config().free_stream;
  residual.boundary_pressure(state, p_wall_);
  flow::Loads loads = flow::body_loads(m, p_wall_, fs, c.geometry.center_of_gravity, residual.distribution());
  motion::to_turned_body_axes(loads, theta, fs);
  return loads;
}

void UnsteadyRun::place(double theta, std::vector<mesh::Vec3>& x) {
  const mesh::Vec3 cg = c.geometry.center_of_gravity;
  residual.set_body_rotation(motion::pitch_rotation(theta));
  if (rigid_) {
    motion::pitch_all(x0_, cg, theta, x);
  } else {
    springs_.deform([&](const mesh::Vec3& p) -> mesh::Vec3 { return motion::pitched(p, cg, theta) - p; }, x);
  }
}

dynamics::PitchState UnsteadyRun::prescribed(double tk) const {
  const double amplitude = c.dynamics.prescribed_amplitude_deg * kDeg, w = c.dynamics.prescribed_omega;
  const double sn = std::sin(w * tk), cs = std::cos(w * tk);
  if (c.dynamics.prescribed_shape == PrescribedShape::SmoothStart)
    return dynamics::PitchState{0.25 * amplitude * (1 - cs) * (1 - cs), 0.5 * amplitude * w * (1 - cs) * sn};
  return dynamics::PitchState{amplitude * sn, amplitude * w * cs};
}

long UnsteadyRun::start(SchemeState& scheme) {
  if (!checkpoints_.resume) {
    write_checkpoint(0, scheme);
    return 0;
  }
  // Distributed, every rank reads its own piece: one that cannot be read stops every rank with
  // its error, and pieces of different steps (a run killed while the ranks renamed theirs) are refused.
  std::string error;
  long step = 0;
  try {
    step = read_checkpoint(scheme);
  } catch (const io::CheckpointError& e) {
    error = e.what();
  }
  if (const parallel::Distribution* d = residual.distribution()) {
    error = d->first_text(error);
    if (error.empty() && d->max(double(step)) != -d->max(-double(step)))
      error = checkpoints_.path + ": the ranks' checkpoint pieces are of different steps (" + std::to_string(step) +
              " here; the run stopped while they were being written)";
  }
  if (!error.empty()) throw io::CheckpointError(error);
  l = loads(q, s.theta);
  out.alpha_deg = c.flow.alpha_deg + s.theta / kDeg;
  out.cm = l.cm;
  out.resumed_from = step;
  out.steps = step;
  out.t = t;
  return step;
}

// The checkpoint: the run's own state, then the scheme's, then the caller's.
void UnsteadyRun::write_checkpoint(long steps_done, const SchemeState& scheme) {
  if (checkpoints_.path.empty()) return;
  const parallel::Distribution* d = residual.distribution();
  if (!d) {
    write_checkpoint_file(steps_done, scheme).publish();
    return;
  }
  // Distributed, every rank writes its piece; they are moved into place only once all are
  // written, so that a full disk on one rank leaves every rank's previous piece.
  std::string error;
  std::optional<io::CheckpointWriter> wr;
  try {
    wr.emplace(write_checkpoint_file(steps_done, scheme));
  } catch (const io::OutputError& e) {
    error = e.what();
  }
  error = d->first_text(error);
  if (!error.empty()) {
    if (wr) wr->discard();
    throw io::OutputError(error);
  }
  wr->publish();
}

io::CheckpointWriter UnsteadyRun::write_checkpoint_file(long steps_done, const SchemeState& scheme) {
  io::CheckpointWriter wr(checkpoints_.path);
  wr.put("run.case", checkpoints_.case_echo);  // first: read alone by checkpoint_case before a resume
  wr.put("run.kind", kind_);
  wr.put("run.cells", long(m.n_cells()));
  wr.put("run.step", steps_done);
  wr.put("run.t", t);
  wr.put("run.pitch", s);
  std::vector<double> ct, ccm, bt, ba;
  criterion_.samples(ct, ccm, bt, ba);
  wr.put("run.criterion_t", ct);
  wr.put("run.criterion_cm", ccm);
  wr.put("run.criterion_rate", criterion_.rate());
  wr.put("run.band_t", bt);
  wr.put("run.band_alpha", ba);
  wr.put("run.limit_cycle", cycle_.samples());
  wr.put("run.fitted_trim", fitted_.samples());
  wr.put("run.counters", std::array<long, 3>{out.inner_iterations, long(out.inner_max), out.inner_not_converged});
  wr.put("run.max_gcl_residual", out.max_gcl_residual);
  wr.put("run.seconds", std::array<double, 4>{seconds_before_ + seconds_since(t_start_), motion_seconds,
                                              out.dynamics_seconds, out.output_seconds});
  wr.put("run.q", q);
  ale.save(wr);
  springs_.save(wr);
  scheme.save(wr);
  if (checkpoints_.save_extra) checkpoints_.save_extra(wr);
  wr.close();
  return wr;
}

long UnsteadyRun::read_checkpoint(SchemeState& scheme) {
  io::CheckpointReader rd(checkpoints_.path);
  std::string k;
  rd.get("run.case", k);  // compared with this case by the caller (app/resume_check.hpp)
  rd.get("run.kind", k);
  if (k != kind_)
    throw io::CheckpointError(checkpoints_.path + ": a checkpoint of a '" + k + "' run, this case is '" + kind_ + "'");
  long cells = 0, step = 0;
  rd.get("run.cells", cells);
  if (cells != m.n_cells())
    throw io::CheckpointError(checkpoints_.path + ": " + std::to_string(cells) + " cells, the mesh has " +
                              std::to_string(m.n_cells()));
  rd.get("run.step", step);
  if (step < 0) rd.bad("run.step", std::to_string(step) + " steps done");
  rd.get("run.t", t);
  rd.get("run.pitch", s);
  std::vector<double> ct, ccm, bt, ba;
  double rate = 0;
  rd.get("run.criterion_t", ct);
  rd.get("run.criterion_cm", ccm);
  rd.get("run.criterion_rate", rate);
  rd.get("run.band_t", bt);
  rd.get("run.band_alpha", ba);
  // Paired samples: one of each pair per sample (restore indexes both by the first's count).
  if (ccm.size() != ct.size())
    rd.bad("run.criterion_cm", std::to_string(ccm.size()) + " values for " + std::to_string(ct.size()) + " times");
  if (ba.size() != bt.size())
    rd.bad("run.band_alpha", std::to_string(ba.size()) + " values for " + std::to_string(bt.size()) + " times");
  criterion_.restore(ct, ccm, rate, bt, ba);
  std::vector<double> lc;
  rd.get("run.limit_cycle", lc);
  if (lc.size() < 6 || (lc.size() - 6) % 3 != 0)
    rd.bad("run.limit_cycle", std::to_string(lc.size()) + " values; 6, and three per turning point");
  cycle_.restore(lc);
  std::vector<double> ft;
  rd.get("run.fitted_trim", ft);
  if (!fitted_.restore(ft))
    rd.bad("run.fitted_trim", std::to_string(ft.size()) + " values, not a fitted trim's samples");
  out.band_width_deg = criterion_.band_width_deg();
  out.band_mean_deg = criterion_.band_mean_deg();
  std::array<long, 3> counters{};
  rd.get("run.counters", counters);
  out.inner_iterations = counters[0], out.inner_max = int(counters[1]), out.inner_not_converged = counters[2];
  rd.get("run.max_gcl_residual", out.max_gcl_residual);
  std::array<double, 4> secs{};
  rd.get("run.seconds", secs);
  seconds_before_ = secs[0], motion_seconds = secs[1], out.dynamics_seconds = secs[2], out.output_seconds = secs[3];
  rd.get("run.q", q, m.n_cells());
  ale.load(rd);  // moves the mesh to where it was
  residual.set_body_rotation(motion::pitch_rotation(s.theta));
  residual.set_wall_motion(&ale.node_velocity());
  springs_.load(rd);
  scheme.load(rd);
  if (checkpoints_.load_extra) checkpoints_.load_extra(rd);
  return step;
}

bool UnsteadyRun::finish_step(long n, int inner_iterations, double inner_drop_orders) {
  // (a distributed run: every rank's owned cells, and every rank stops if one finds one)
  parallel::Distribution* d = residual.distribution();
  const mesh::Index checked = d ? d->owned_cells() : m.n_cells();
  mesh::Index inverted = -1;
  for (mesh::Index k = 0; k < checked && inverted < 0; ++k)
    if (!(m.volume[k] > 0)) inverted = k;
  if (d ? d->max(inverted >= 0 ? 1.0 : 0.0) > 0 : inverted >= 0) {
    std::ostringstream e;
    e << "mesh motion inverted ";
    if (inverted >= 0) {
      const auto& x = m.cell_centroid[inverted];
      e << "cell " << inverted << (d ? " of rank " + std::to_string(d->rank()) + "'s piece" : "") << " at (" << x.x()
        << ", " << x.y() << ", " << x.z() << ")";
    } else {
      e << "a cell of another rank's piece";
    }
    e << " at alpha " << c.flow.alpha_deg + s.theta / kDeg << " deg, step " << n + 1;
    throw MeshInverted(e.str());
  }
  const auto t_loads = Clock::now();
  l = loads(q, s.theta);
  out.dynamics_seconds += seconds_since(t_loads);
  out.alpha_deg = c.flow.alpha_deg + s.theta / kDeg;
  const bool met_rule = free && criterion_.add(t, l.cm, out.alpha_deg);
  const bool met_fit = free && fitted_.add(t, out.alpha_deg);
  const bool met = c.dynamics.trim_criterion == TrimCriterionKind::Fit ? met_fit : met_rule;
  out.fit_trim_deg = fitted_.trim_deg(), out.fit_swing_deg = fitted_.swing_deg();
  const bool cycling = free && cycle_.add(t, out.alpha_deg, s.omega) && !met;
  out.cycle_mean_deg = cycle_.mean_deg(), out.cycle_amplitude_deg = cycle_.amplitude_deg(),
  out.cycle_period = cycle_.period();
  out.band_width_deg = criterion_.band_width_deg();
  out.band_mean_deg = criterion_.band_mean_deg();
  const double gcl = d ? d->max(ale.gcl_residual()) : ale.gcl_residual();
  out.max_gcl_residual = std::max(out.max_gcl_residual, gcl);
  out.steps = n + 1;
  out.t = t;
  out.cm = l.cm;
  const bool fields_now = c.dynamics.fields_every > 0 && (n + 1) % c.dynamics.fields_every == 0;
  const auto t_out = Clock::now();
  if (row_ && (n % c.dynamics.history_every == 0 || met || fields_now))
    row_({n + 1, t, out.alpha_deg, s.omega, l.cm, l.ca, l.cn, criterion_.rate(), out.band_width_deg, out.band_mean_deg,
          out.fit_trim_deg, out.fit_swing_deg, met, gcl, inner_iterations, inner_drop_orders});
  out.output_seconds += seconds_since(t_out);
  if (met) out.stopped_by = "criterion";
  if (cycling) out.stopped_by = "limit_cycle";
  return met || cycling;
}

bool UnsteadyRun::after_step(long steps_done, const SchemeState& scheme) {
  // (distributed: a signal that reached one rank stops them all, after the same step)
  const bool signalled = checkpoints_.stop && *checkpoints_.stop != 0;
  const parallel::Distribution* d = residual.distribution();
  const bool stop = d ? d->any(signalled) : signalled;
  const auto t_out = Clock::now();
  if (stop || (checkpoints_.every > 0 && steps_done % checkpoints_.every == 0)) write_checkpoint(steps_done, scheme);
  out.output_seconds += seconds_since(t_out);
  if (stop) out.stopped_by = "interrupted";
  return stop;
}

UnsteadyResult UnsteadyRun::finish(const SchemeState& scheme) {
  if (out.stopped_by != "interrupted") write_checkpoint(out.steps, scheme);
  if (out.stopped_by.empty()) out.stopped_by = "max_steps";
  out.wall_seconds = seconds_before_ + seconds_since(t_start_);
  out.motion_seconds = motion_seconds;
  out.flow_seconds = out.wall_seconds - motion_seconds - out.dynamics_seconds - out.output_seconds;
  return out;
}

}  // namespace ft::run
