#include "run_case.hpp"

#include <algorithm>
#include <numeric>
#include <optional>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <cstring>

#include "base/seconds_since.hpp"
#include "bow_shock.hpp"
#include "estimate.hpp"
#include "newtonian.hpp"
#include "pitch_derivatives.hpp"
#include "flow/bow_shock_position.hpp"
#include "flow/total_enthalpy.hpp"
#include "io/checkpoint.hpp"
#include "io/input_file.hpp"
#include "io/output_file.hpp"
#include "io/vtu_fields.hpp"
#include "mesh_step.hpp"
#include "placement.hpp"
#include "ranks.hpp"
#include "run/steady.hpp"
#include "run/unsteady.hpp"
#include "time/runge_kutta.hpp"

namespace ft::app {

namespace {

// The steady history, written as it grows (a run that fails keeps it up to the failure).
// (Rank 0's: every rank has the same rows.)
class HistoryFile {
 public:
  explicit HistoryFile(const std::string& path) {
    if (!ranks().root()) return;
    out_.open(path);
    out_ << "iteration,time,residual_rho,ca,cn,cm,alpha_deg,first_order_cells,fallback_cells,vacuum_cells\n"
         << std::setprecision(12);
  }
  void close(const std::string& path) {
    if (ranks().root()) io::close_checked(out_, path);
  }
  void write(const run::HistoryRow& r) {
    if (!ranks().root()) return;
    out_ << r.iteration << ",0," << r.residual_rho << "," << r.ca << "," << r.cn << "," << r.cm << "," << r.alpha_deg
         << "," << r.first_order_cells << "," << r.fallback_cells << "," << r.vacuum_cells << "\n"
         << std::flush;
  }

 private:
  std::ofstream out_;
};

// Where the positivity fallback fired most: printed and kept in the summary.
void report_fallback_cells(const mesh::TetMesh& m, const std::vector<flow::State>& q, const flow::FreeStream& fs,
                           const std::vector<int32_t>& steps, nlohmann::ordered_json& out) {
  std::vector<mesh::Index> cells;
  for (mesh::Index c = 0; c < m.n_cells(); ++c)
    if (steps[c] > 0) cells.push_back(c);
  out["fallback_cells_distinct"] = cells.size();
  if (cells.empty()) return;
  const size_t n = std::min<size_t>(5, cells.size());
  std::partial_sort(cells.begin(), cells.begin() + long(n), cells.end(),
                    [&](mesh::Index a, mesh::Index b) { return steps[a] > steps[b]; });
  std::cout << "  positivity fallback in " << cells.size() << " cells; most often:\n";
  nlohmann::ordered_json top = nlohmann::ordered_json::array();
  for (size_t i = 0; i < n; ++i) {
    const mesh::Index c = cells[i];
    const auto& x = m.cell_centroid[c];
    const flow::Primitive w = fs.gas.primitive(q[c]);
    const double mach = w.u.norm() / fs.gas.sound_speed(w.rho, w.p);
    std::cout << "    cell " << c << " at (" << x.x() << ", " << x.y() << ", " << x.z() << "): " << steps[c]
              << " steps, now p/p_inf " << w.p / fs.pressure() << ", Mach " << mach << "\n";
    top.push_back({{"cell", c},
                   {"x", {x.x(), x.y(), x.z()}},
                   {"steps", steps[c]},
                   {"p_over_p_inf", w.p / fs.pressure()},
                   {"mach", mach}});
  }
  out["fallback_cells_most"] = top;
}

// Where the steady residual lives: its density component per unit volume in each cell of the
// placement's mesh (for fields.vtu), and, from rank 0 over the whole mesh, the largest cells and
// how few cells hold 90 % of its square (printed and kept).
std::vector<double> density_residual_summary(const Placement& place, flow::Residual& residual,
                                             const std::vector<flow::State>& q, nlohmann::ordered_json& out) {
  const mesh::TetMesh& here = place.mesh();
  std::vector<flow::State> r(q.size());
  residual.evaluate(q, {}, r);
  std::vector<double> local(q.size());
  for (mesh::Index c = 0; c < here.n_cells(); ++c) local[c] = r[c][0] / here.volume[c];
  const std::vector<double> rho = place.on_root(local);
  if (!place.root()) return local;
  const mesh::TetMesh& m = place.whole();
  double total = 0;
  for (double v : rho) total += v * v;
  std::vector<mesh::Index> order(rho.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](mesh::Index a, mesh::Index b) { return std::abs(rho[a]) > std::abs(rho[b]); });
  long cells_90 = 0;
  for (double part = 0; cells_90 < m.n_cells() && part < 0.9 * total; ++cells_90)
    part += rho[order[cells_90]] * rho[order[cells_90]];
  std::cout << "  density residual: 90 % of its square in " << cells_90 << " of " << m.n_cells()
            << " cells; largest:\n";
  nlohmann::ordered_json top = nlohmann::ordered_json::array();
  for (size_t i = 0; i < std::min<size_t>(3, order.size()); ++i) {
    const mesh::Index c = order[i];
    const auto& x = m.cell_centroid[c];
    std::cout << "    cell " << c << " at (" << x.x() << ", " << x.y() << ", " << x.z() << "): " << rho[c] << "\n";
    top.push_back({{"cell", c}, {"x", {x.x(), x.y(), x.z()}}, {"density_residual", rho[c]}});
  }
  out["residual_cells_90_percent"] = cells_90;
  out["residual_largest"] = top;
  return local;
}

// The total enthalpy's deviation from the free stream's (flow/total_enthalpy.hpp): printed and
// kept in the summary, with where it is worst.
nlohmann::ordered_json total_enthalpy_summary(const mesh::TetMesh& m, const std::vector<flow::State>& q,
                                              const flow::FreeStream& fs) {
  const flow::TotalEnthalpyDeviation d = flow::total_enthalpy_deviation(m, q, fs);
  const auto& x = m.cell_centroid[d.worst_cell];
  std::cout << "  total enthalpy H/H_inf " << d.min_ratio << " to " << d.max_ratio << "; " << d.cells_off_10_percent
            << " cells off by more than 10 %, " << d.cells_off_100_percent << " by more than 100 %; worst in cell "
            << d.worst_cell << " at (" << x.x() << ", " << x.y() << ", " << x.z() << ")\n";
  return {{"min_ratio", d.min_ratio},
          {"max_ratio", d.max_ratio},
          {"cells_off_10_percent", d.cells_off_10_percent},
          {"cells_off_100_percent", d.cells_off_100_percent},
          {"worst_cell", d.worst_cell},
          {"worst_cell_x", {x.x(), x.y(), x.z()}}};
}

// Where the steady flow's bow shock is, ahead of the plane through the body's front point normal
// to the stream, on lines in the pitch plane at distances r from the front point; beside it
// Billig's shock for the case's mesh.shock_nose_radius (the mesher's shock band).
nlohmann::ordered_json bow_shock_summary(const mesh::TetMesh& m, const std::vector<flow::State>& q,
                                         const flow::FreeStream& fs, const io::Case& c) {
  const Eigen::Vector3d front = flow::front_point(m, fs);
  const double a = fs.alpha_deg * M_PI / 180.0;
  const Eigen::Vector3d across(-std::sin(a), 0.0, std::cos(a));  // in the pitch plane, normal to V
  const meshgen::BowShock billig{c.mesh.shock_nose_radius, fs.mach};
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::cout << "  bow shock ahead of the front point's plane (pitch plane; Billig, sphere radius " << billig.radius
            << " D):";
  for (double r : {-0.6, -0.4, -0.2, 0.0, 0.2, 0.4, 0.6}) {
    const double measured = flow::shock_distance_upstream(m, q, fs, front + r * across, 0.02);
    const double correlation = billig.standoff() - billig.downstream_at(std::abs(r));
    std::cout << " r " << r << ": " << measured << " (" << correlation << ")";
    rows.push_back({{"r", r},
                    {"measured", std::isnan(measured) ? nlohmann::ordered_json() : nlohmann::ordered_json(measured)},
                    {"billig", correlation}});
  }
  std::cout << "\n";
  return {{"front_point", {front.x(), front.y(), front.z()}},
          {"billig_sphere_radius", billig.radius},
          {"upstream_of_front_plane", rows}};
}

// The body's largest wall Cp against Rayleigh's pitot value, the total pressure behind a normal
// shock (meshgen::newtonian_cp_max): no point of a steady inviscid flow's wall exceeds it, so the
// excess is total pressure that the captured bow shock and the reconstruction behind it made
// instead of losing: how far the mesh under-resolves the shock (mesh.shock_band_size refines it;
// docs/findings/2026-12-25-bow-shock-band.md). Collective: each rank's owned body faces.
nlohmann::ordered_json stagnation_summary(const mesh::TetMesh& m, const std::vector<double>& p_wall,
                                          const flow::FreeStream& fs, mesh::Index owned_cells) {
  std::vector<double> mine{-HUGE_VAL, 0.0, 0.0, 0.0};  // Cp, then the face's centroid
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
    const size_t b = size_t(f - m.n_interior_faces);
    if (m.boundary_tag[b] != mesh::kBody || m.face_owner[f] >= owned_cells) continue;
    const double cp = (p_wall[b] - fs.pressure()) / fs.dynamic_pressure();
    if (cp <= mine[0]) continue;
    const Eigen::Vector3d c = (m.x[m.face_nodes[f][0]] + m.x[m.face_nodes[f][1]] + m.x[m.face_nodes[f][2]]) / 3.0;
    mine = {cp, c.x(), c.y(), c.z()};
  }
  const std::vector<double> all = gather_on_root(mine);
  if (!ranks().root()) return {};
  size_t best = 0;
  for (size_t k = 4; k < all.size(); k += 4)
    if (all[k] > all[best]) best = k;
  const double pitot = meshgen::newtonian_cp_max(fs.mach, fs.gas.gamma), cp = all[best];
  std::cout << "  largest wall Cp " << cp << " at (" << all[best + 1] << ", " << all[best + 2] << ", " << all[best + 3]
            << "): " << 100.0 * (cp / pitot - 1.0) << " % from Rayleigh's pitot value " << pitot
            << " (no steady inviscid wall exceeds it)\n";
  return {{"cp_max", cp},
          {"cp_pitot", pitot},
          {"cp_max_over_pitot", cp / pitot},
          {"at", {all[best + 1], all[best + 2], all[best + 3]}}};
}

// The steady start kept for runs of the same mesh and flow (steady.start_from): what it depends
// on (the geometry, mesh, flow and steady keys and the cell count), the state, the residual's
// held cells and limiter, and the summary of the iterations. Taking it is the same bits as
// solving again (the solver is deterministic for a given thread count).
std::string steady_fingerprint(const io::Case& c, long cells) {
  nlohmann::ordered_json f;
  for (const char* k : {"geometry", "mesh", "flow", "steady"}) f[k] = c.resolved[k];
  f["steady"].erase("start_from");
  if (c.dynamics.mode == BodyMotion::Trim) f["trim"] = c.resolved["trim"];  // its state is at the trim, not at alpha
  f["cells"] = cells;
  return f.dump();
}

void save_steady_start(const std::string& path, const std::string& fingerprint, const std::vector<flow::State>& q,
                       const flow::Residual& residual, const nlohmann::ordered_json& summary,
                       const std::vector<int32_t>& fallback_steps) {
  io::CheckpointWriter w(path);
  w.put("start.fingerprint", fingerprint);
  w.put("start.q", q);
  residual.save(w);
  w.put("start.summary", summary.dump());
  w.put("start.fallback_steps", fallback_steps);
  w.commit();
}

void load_steady_start(const std::string& path, const std::string& fingerprint, std::vector<flow::State>& q,
                       flow::Residual& residual, nlohmann::ordered_json& summary,
                       std::vector<int32_t>& fallback_steps) {
  io::CheckpointReader r(path);
  std::string f, text;
  r.get("start.fingerprint", f);
  if (f != fingerprint) {  // name the keys that differ
    const auto there = nlohmann::ordered_json::parse(f), here = nlohmann::ordered_json::parse(fingerprint);
    std::ostringstream e;
    e << "key \"steady.start_from\": " << path << " is the steady start of another case; these differ:";
    for (const auto& d : nlohmann::ordered_json::diff(there, here)) e << " " << d["path"].get<std::string>();
    throw io::CaseError(e.str());
  }
  r.get("start.q", q, long(q.size()));
  residual.load(r);
  r.get("start.summary", text);
  summary = nlohmann::ordered_json::parse(text);
  r.get("start.fallback_steps", fallback_steps);
}
}  // namespace

// The names write_series gives (fields_<step>.vtu, or .pvtu distributed); a checkpoint's list
// must hold only these (they go into fields.pvd and are opened beside it).
bool is_series_file_name(const std::string& f) {
  const std::string head = "fields_", tail = f.ends_with(".pvtu") ? ".pvtu" : ".vtu";
  if (f.size() <= head.size() + tail.size() || f.size() > 40) return false;
  if (f.compare(0, head.size(), head) != 0 || f.compare(f.size() - tail.size(), tail.size(), tail) != 0) return false;
  return std::all_of(f.begin() + long(head.size()), f.end() - long(tail.size()),
                     [](char ch) { return ch >= '0' && ch <= '9'; });
}

// SIGINT / SIGTERM during a motion run: checkpoint after the step and stop.
volatile std::sig_atomic_t g_stop = 0;
extern "C" void request_stop(int) { g_stop = 1; }

// The time-accurate part of a free or prescribed run, from the steady solution in q (or from
// dir's checkpoint). The damping rule (dynamics.damping "critical" or "optimal") is applied here,
// and what it chose goes to s["damping"].
void run_motion(const io::Case& as_given, const Placement& place, flow::Residual& residual, mesh::TetMesh& m,
                std::vector<flow::State>& q, const std::string& dir, nlohmann::ordered_json& s, bool resume) {
  nlohmann::ordered_json damping;
  io::Case c = as_given;
  c.dynamics.damping = meshgen::damping_from_rule(as_given, damping);
  if (!damping.empty()) s["damping"] = damping;
  const std::string hist_path = dir + "/history_motion.csv";
  std::ofstream hist;  // rank 0's (every rank has the same rows)
  if (place.root()) hist.open(hist_path, resume ? std::ios::app : std::ios::trunc);
  if (!resume)
    hist << "step,time,alpha_deg,omega,cm,ca,cn,dcm_dt_window,criterion,gcl_residual,inner_iterations,"
            "inner_drop_orders,alpha_band_deg,alpha_band_mean_deg,fit_trim_deg,fit_swing_deg\n";
  hist << std::setprecision(17);  // a resumed run's rows compare bit for bit
  std::cout << c.dynamics.mode << " motion from alpha " << c.flow.alpha_deg << " deg (time in D / U_ref, U_ref = "
            << (c.flow.reference_velocity == ReferenceVelocity::Sound ? "free-stream speed of sound"
                                                                      : "free-stream speed")
            << ") ...\n";
  const auto t0 = std::chrono::steady_clock::now();
  double last_line_t = -1, last_line_value = 0;  // for the progress line's estimate (|Cm| or the band)
  long first_step = -1;  // the step before this process's first row (a resumed run starts later)
  // The series of volume fields: fields_<step>.vtu and fields.pvd, rewritten with each (so that
  // a run stopped on the way still has a valid series).
  std::vector<std::pair<double, std::string>> series;
  auto write_series = [&](long step, double t) {
    const std::string file =
        place.write_fields(dir + "/fields_" + std::to_string(step) + ".vtu", m, q, residual.config().free_stream);
    series.emplace_back(t, std::filesystem::path(file).filename().string());
    if (place.root()) io::write_pvd(dir + "/fields.pvd", series);
  };
  if (c.dynamics.fields_every > 0 && !resume) write_series(0, 0.0);
  run::Checkpointing ck;
  ck.path = piece_path(dir + "/checkpoint.bin");
  ck.case_echo = c.resolved.dump();
  ck.every = c.dynamics.checkpoint_every;
  ck.resume = resume;
  ck.stop = &g_stop;
  ck.save_extra = [&](io::CheckpointWriter& w) {  // where the history and the field series stood
    uint64_t bytes = 0;                           // (rank 0's history; the other ranks' pieces hold 0)
    if (place.root()) {
      hist.flush();  // (tellp() of an appending stream is 0 until its first write)
      if (!hist) throw io::OutputError(hist_path + ": write failed (" + std::strerror(errno) + ")");
      bytes = uint64_t(std::filesystem::file_size(hist_path));
    }
    w.put("output.history_bytes", bytes);
    std::vector<double> times;
    std::vector<std::string> files;
    for (const auto& [t, f] : series) times.push_back(t), files.push_back(f);
    w.put("output.series_times", times);
    w.put("output.series_files", files);
  };
  ck.load_extra = [&](io::CheckpointReader& r) {  // rows written after the checkpoint go
    uint64_t bytes = 0;
    r.get("output.history_bytes", bytes);
    if (place.root()) {
      hist.flush();
      // The history may have grown after the checkpoint, never shrunk: a longer length would pad
      // it with zero bytes.
      const uint64_t have = std::filesystem::file_size(hist_path);
      if (bytes > have)
        r.bad("output.history_bytes", std::to_string(bytes) + " bytes, but " + hist_path + " holds " +
                                          std::to_string(have) + " (the history is not this checkpoint's)");
      std::filesystem::resize_file(hist_path, bytes);
    }
    std::vector<double> times;
    std::vector<std::string> files;
    r.get("output.series_times", times);
    r.get("output.series_files", files);
    if (files.size() != times.size())
      r.bad("output.series_files",
            std::to_string(files.size()) + " files for " + std::to_string(times.size()) + " times");
    series.clear();
    for (size_t i = 0; i < times.size(); ++i) {
      const std::string quoted = io::cut(files[i]);  // (an lvalue: GCC 12's -Wrestrict misfires on "..." + a temporary)
      if (!is_series_file_name(files[i])) r.bad("output.series_files", "\"" + quoted + "\" is not a fields_<step>.vtu");
      series.emplace_back(times[i], files[i]);
    }
  };
  g_stop = 0;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  struct RestoreSignals {
    ~RestoreSignals() {
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
    }
  } restore_signals;
  try {
    const run::UnsteadyResult u = run::run_unsteady(
        residual, m, q, c,
        [&](const run::UnsteadyRow& r) {
          if (c.dynamics.fields_every > 0 && r.step % c.dynamics.fields_every == 0) write_series(r.step, r.t);
          hist << r.step << "," << r.t << "," << r.alpha_deg << "," << r.omega << "," << r.cm << "," << r.ca << ","
               << r.cn << "," << r.dcm_dt << "," << r.criterion << "," << r.gcl_residual << "," << r.inner_iterations
               << "," << r.inner_drop_orders << "," << r.band_deg << "," << r.band_mean_deg << "," << r.fit_trim_deg
               << "," << r.fit_swing_deg << "\n"
               << std::flush;
          if (first_step < 0) first_step = r.step - 1;
          if (r.step % (10 * c.dynamics.history_every) == 1 || r.criterion) {
            const double elapsed = base::seconds_since(t0);
            // Estimate: a free run's |Cm| (the band: alpha's swing) decays roughly exponentially; from
            // its decay since the last line, the time until it reaches dynamics.trim_cm_tol
            // (trim_band_deg), in wall minutes at the current pace.
            std::string estimate = "-";
            const double seconds_per_step = elapsed / double(r.step - first_step);
            const bool band = c.dynamics.trim_criterion == TrimCriterionKind::Band,
                       fit = c.dynamics.trim_criterion == TrimCriterionKind::Fit;
            const double v = fit ? r.fit_swing_deg : band ? r.band_deg : std::abs(r.cm);
            const double target = fit    ? c.dynamics.trim_fit_deg
                                  : band ? c.dynamics.trim_band_deg
                                         : c.dynamics.trim_cm_tol;
            if (c.dynamics.mode == BodyMotion::Free && last_line_t >= 0 && r.t > last_line_t && v < last_line_value) {
              const double rate = std::log(last_line_value / v) / (r.t - last_line_t);
              const double t_left = std::log(std::max(1.0, v / target)) / rate;
              const double dt_step = r.t / double(r.step);
              std::ostringstream e;
              e << std::setprecision(2) << t_left / dt_step * seconds_per_step / 60.0 << " min";
              estimate = e.str();
            }
            last_line_t = std::isnan(v) ? -1 : r.t;
            last_line_value = v;
            std::cout << "  step " << std::setw(7) << r.step << "  t " << std::setw(9) << r.t << "  alpha "
                      << std::setw(9) << r.alpha_deg << "  Cm " << std::setw(12) << r.cm << "  dCm/dt " << std::setw(12)
                      << r.dcm_dt << "  band " << std::setw(10) << r.band_deg
                      << (fit ? "  fit " + std::to_string(r.fit_trim_deg) + " (swing " +
                                    std::to_string(r.fit_swing_deg) + ")"
                              : "")
                      << "  inner " << std::setw(3) << r.inner_iterations << " (" << std::setprecision(2)
                      << r.inner_drop_orders << std::setprecision(6) << " orders)  elapsed " << std::setw(7) << elapsed
                      << " s  (" << seconds_per_step << " s/step)  est. to trim " << estimate << "\n"
                      << std::flush;
          }
        },
        ck);
    if (place.root()) io::close_checked(hist, hist_path);
    const bool met = u.stopped_by == "criterion";
    s["motion"] = {{"mode", word(c.dynamics.mode)},
                   {"mesh_motion", word(c.dynamics.mesh_motion)},
                   {"stopped_by", u.stopped_by},
                   {"steps", u.steps},
                   {"physical_time", u.t},
                   {"wall_seconds", u.wall_seconds},
                   {"flow_seconds", u.flow_seconds},
                   {"motion_seconds", u.motion_seconds},
                   {"dynamics_seconds", u.dynamics_seconds},
                   {"output_seconds", u.output_seconds},
                   {"max_gcl_residual", u.max_gcl_residual},
                   {"time_integration", word(c.dynamics.time_integration)},
                   {"inner_iterations_total", u.inner_iterations},
                   {"inner_iterations_max", u.inner_max},
                   {"steps_inner_not_converged", u.inner_not_converged},
                   {"final_alpha_deg", u.alpha_deg},
                   {"final_cm", u.cm}};
    const bool band = c.dynamics.trim_criterion == TrimCriterionKind::Band;
    s["motion"]["trim_criterion"] = word(c.dynamics.trim_criterion);
    // Alpha over the last dynamics.trim_band_time, whichever criterion stopped the run.
    auto number_or_null = [](double v) {
      return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v);
    };
    s["motion"]["alpha_band_deg"] = number_or_null(u.band_width_deg);
    s["motion"]["alpha_band_mean_deg"] = number_or_null(u.band_mean_deg);
    s["motion"]["band_time"] = c.dynamics.trim_band_time;
    // The fitted oscillator's trim over the last dynamics.trim_fit_time, whichever criterion stopped the run.
    s["motion"]["fitted_trim_deg"] = number_or_null(u.fit_trim_deg);
    s["motion"]["fitted_swing_deg"] = number_or_null(u.fit_swing_deg);
    s["motion"]["fit_time"] = c.dynamics.trim_fit_time;
    // The limit cycle over the last dynamics.limit_cycle_periods periods (NaN: not that many yet).
    const bool cycling = u.stopped_by == "limit_cycle";
    if (!std::isnan(u.cycle_mean_deg))
      s["motion"]["limit_cycle"] = {{"stationary", cycling},
                                    {"mean_deg", u.cycle_mean_deg},
                                    {"amplitude_deg", u.cycle_amplitude_deg},
                                    {"period", u.cycle_period},
                                    {"periods", c.dynamics.limit_cycle_periods}};
    if (place.root()) s["pitch_derivatives"] = pitch_derivatives(hist_path, c);
    s["criterion_met"] = met;
    // At a stationary limit cycle the trim angle is the cycle's time mean (criterion_met stays
    // false: the band or eq. 13 did not hold).
    const bool fit = c.dynamics.trim_criterion == TrimCriterionKind::Fit;
    s["alpha_trim_deg"] = met       ? nlohmann::ordered_json(band  ? u.band_mean_deg
                                                             : fit ? u.fit_trim_deg
                                                                   : u.alpha_deg)
                          : cycling ? nlohmann::ordered_json(u.cycle_mean_deg)
                                    : nlohmann::ordered_json(nullptr);
    s["steps"] = u.steps;
    s["physical_time"] = u.t;
    s["wall_seconds"] = u.wall_seconds;
    s["checkpoint"] = ck.path;
    if (u.resumed_from >= 0) s["motion"]["resumed_from_step"] = u.resumed_from;
    s.erase("reason");
    s["status"] = "complete";
    if (c.dynamics.mode == BodyMotion::Free && !met && !cycling) {
      s["status"] = "incomplete";
      s["reason"] = std::string(band  ? "settling band"
                                : fit ? "fitted-oscillator criterion"
                                      : "trim criterion (eq. 13)") +
                    " not met in dynamics.max_steps";
    }
    if (u.stopped_by == "interrupted") {
      s["status"] = "interrupted";
      s["reason"] = "stopped by a signal after step " + std::to_string(u.steps) + "; continue with --resume";
    }
    place.with_whole(m, q, [&](const mesh::TetMesh& whole, const std::vector<flow::State>& whole_q) {
      s["motion"]["total_enthalpy"] = total_enthalpy_summary(whole, whole_q, residual.config().free_stream);
    });
    // Cells held at first order (flow/residual.hpp: once a cell's update left the admissible set
    // it stays at first order), at the end: the steady start's and those the motion added.
    s["motion"]["first_order_cells"] = residual.first_order_cells();
    place.write_fields(dir + "/fields.vtu", m, q, residual.config().free_stream);
    if (c.dynamics.fields_every > 0 && u.steps % c.dynamics.fields_every != 0) write_series(u.steps, u.t);
    std::cout << "  " << u.steps << " steps, t = " << u.t << ", " << u.wall_seconds << " s (flow " << u.flow_seconds
              << ", mesh motion " << u.motion_seconds << ", dynamics " << u.dynamics_seconds << ", output "
              << u.output_seconds << " s";
    if (c.dynamics.time_integration == TimeIntegration::DualTime)
      std::cout << "; " << u.inner_iterations << " pseudo-time iterations, at most " << u.inner_max << " in a step";
    std::cout << "): alpha " << u.alpha_deg << " deg, Cm " << u.cm << (met ? " (trim criterion met)" : "");
    if (cycling)
      std::cout << "; stationary limit cycle: alpha " << u.cycle_mean_deg << " deg on average over the last "
                << c.dynamics.limit_cycle_periods << " periods of " << u.cycle_period << " time units, amplitude "
                << u.cycle_amplitude_deg << " deg";
    if (!std::isnan(u.band_mean_deg))
      std::cout << "; over the last " << c.dynamics.trim_band_time << " time units alpha " << u.band_mean_deg
                << " deg on average, band " << u.band_width_deg << " deg";
    std::cout << "\n";
  } catch (const run::MeshInverted& e) {
    s["status"] = "failed";
    s["reason"] = e.what();
  } catch (const io::CheckpointError& e) {
    // A checkpoint that cannot be resumed from is a bad input: the run's summary stays as it
    // was (still resumable once the checkpoint is mended), the error goes to the caller.
    if (resume) throw;
    s["status"] = "failed";
    s["reason"] = e.what();
  }
}

namespace {
// dynamics.mode "trim": the first angle and slope (the modified-Newtonian estimate's unless the
// case gives them), the stream turned to it, the driver's settings; what was chosen goes to `out`.
run::TrimSettings trim_settings(const io::Case& c, std::vector<flow::State>& q, flow::Residual& residual,
                                nlohmann::ordered_json& out) {
  const meshgen::NewtonianEstimate e = meshgen::newtonian_estimate(c);
  const bool from_estimate = c.trim.start == TrimStart::Estimate && e.trim_deg.has_value();
  if (c.trim.start == TrimStart::Estimate && !e.trim_deg)
    std::cout << "trim: the modified-Newtonian estimate has no stable trim between 0 and 90 deg; starting at "
                 "flow.alpha_deg\n";
  const double start = run::trim_start_deg(c, e.trim_deg);
  const run::TrimSettings t = run::trim_settings(c, e.slope_per_rad);
  if (!(t.slope_per_rad < 0))
    throw io::CaseError(c.source + ": key \"trim.slope_per_rad\": the modified-Newtonian slope at " +
                        std::to_string(start) + " deg is " + std::to_string(e.slope_per_rad) +
                        " per rad, not a stable one (< 0): give the slope");
  residual.set_free_stream_alpha(start);
  q.assign(q.size(), residual.config().free_stream.state());
  out = {{"start_alpha_deg", start},
         {"start", from_estimate ? "modified-Newtonian estimate" : "flow.alpha_deg"},
         {"estimate_alpha_deg", e.trim_deg ? nlohmann::ordered_json(*e.trim_deg) : nlohmann::ordered_json()},
         {"start_slope_per_rad", t.slope_per_rad},
         {"slope_from", c.trim.slope_per_rad ? "trim.slope_per_rad" : "modified-Newtonian estimate"}};
  std::cout << "trim solver: from alpha " << start << " deg (" << out["start"].get<std::string>() << "), slope "
            << t.slope_per_rad << " per rad; an angle update after each " << t.orders_per_update
            << " orders of the residual, until one would move it by at most " << t.alpha_tol_deg << " deg\n";
  return t;
}

void write_trim_summary(const run::TrimDriver& trim, const run::SteadyResult& r, const flow::Residual& residual,
                        nlohmann::ordered_json& out) {
  const double alpha = residual.config().free_stream.alpha_deg;
  out["converged"] = trim.converged() && r.stopped_by == "residual";
  out["alpha_final_deg"] = alpha;
  out["cm_final"] = r.loads.cm;
  out["alpha_trim_deg"] = trim.trim_deg(alpha, r.loads.cm);
  out["slope_per_rad"] = trim.slope_per_rad();
  out["iterations"] = r.iterations;
  out["seconds"] = r.seconds;
  nlohmann::ordered_json updates = nlohmann::ordered_json::array();
  const long moves = trim.moves();
  for (const auto& u : trim.updates())
    updates.push_back({{"iteration", u.iteration},
                       {"alpha_deg", u.alpha_deg},
                       {"cm", u.cm},
                       {"slope_per_rad", u.slope_per_rad},
                       {"residual", u.residual}});
  out["angle_updates"] = moves;
  out["updates"] = updates;
  std::cout << "  trim " << std::setprecision(10) << out["alpha_trim_deg"].get<double>() << " deg (alpha " << alpha
            << ", Cm " << r.loads.cm << "; " << moves << " angle updates, " << r.iterations << " iterations, "
            << std::setprecision(4) << r.seconds << " s)" << std::setprecision(6)
            << (out["converged"] == true ? "" : "; NOT converged") << "\n";
}
}  // namespace

namespace {
// A run that does not resume: the steady start (taken from steady.start_from or solved, its
// fields and summary written), then, in the motion modes, the motion from it. s is the summary.
void start_and_move(const io::Case& c, const Placement& place, mesh::TetMesh& moving, flow::Residual& residual,
                    std::vector<flow::State>& q, const std::string& dir, const nlohmann::ordered_json& mesh_summary,
                    nlohmann::ordered_json& s) {
  const mesh::TetMesh& m = place.whole();
  // The steady start's fields and body surface (taken or solved), and where its residual is.
  nlohmann::ordered_json residual_where;
  auto write_start_fields = [&](const std::vector<int32_t>& fallback_steps) {
    std::vector<double> p_wall;
    const std::vector<double> rho_residual = density_residual_summary(place, residual, q, residual_where);
    residual.boundary_pressure(q, p_wall);
    const flow::FreeStream& fs = residual.config().free_stream;
    place.write_fields(dir + "/fields.vtu", moving, q, fs, &fallback_steps, &rho_residual);
    place.write_surface(dir + "/surface.vtu", moving, p_wall, fs);
    s["steady"]["stagnation"] = stagnation_summary(moving, p_wall, fs, place.owned_cells());
  };
  const std::string fingerprint = steady_fingerprint(c, m.n_cells());
  // (distributed: each rank's piece of it, taken only if every rank has its own)
  const std::string start = c.steady.start_from.empty() ? std::string() : piece_path(c.steady.start_from);
  if (!start.empty() && !any_rank(!std::filesystem::exists(start))) {
    std::vector<int32_t> fallback_steps;
    load_steady_start(start, fingerprint, q, residual, s["steady"], fallback_steps);
    s["steady"]["start_from"] = start;
    std::cout << "steady solution at alpha " << c.flow.alpha_deg << " deg taken from " << start << " ("
              << s["steady"]["iterations"] << " iterations there): Cm " << s["steady"]["cm"] << "\n";
    const std::filesystem::path history = std::filesystem::path(c.steady.start_from).parent_path() / "history.csv";
    if (place.root() && std::filesystem::exists(history))
      std::filesystem::copy_file(history, dir + "/history.csv", std::filesystem::copy_options::overwrite_existing);
    write_start_fields(fallback_steps);
  } else {
    if (!start.empty())
      std::cout << "steady.start_from: " << start << " does not exist (yet): solving the steady start here\n";
    std::optional<run::TrimDriver> trim;
    if (c.dynamics.mode == BodyMotion::Trim) {
      trim.emplace(trim_settings(c, q, residual, s["trim"]));
    } else {
      std::cout << "steady solution at alpha " << c.flow.alpha_deg << " deg ...\n";
    }
    HistoryFile history(dir + "/history.csv");
    double last_alpha = residual.config().free_stream.alpha_deg;
    const run::SteadyResult r = run::solve_steady(
        residual, q, c,
        [&](const run::HistoryRow& h) {
          history.write(h);
          if (trim && residual.config().free_stream.alpha_deg != last_alpha) {
            last_alpha = residual.config().free_stream.alpha_deg;
            std::cout << "  it " << std::setw(6) << h.iteration << "  res " << std::scientific << std::setprecision(3)
                      << h.residual_rho << std::defaultfloat << std::setprecision(8) << "  Cm " << h.cm << " at alpha "
                      << h.alpha_deg << ": alpha -> " << last_alpha << " deg (slope " << std::setprecision(5)
                      << trim->slope_per_rad() << " per rad)\n"
                      << std::setprecision(6);
          }
          if (h.iteration % 500 == 1 || h.linear_iterations > 0)  // (every Newton step)
            std::cout << "  it " << std::setw(6) << h.iteration << "  res " << std::scientific << std::setprecision(3)
                      << h.residual_rho << std::defaultfloat << std::setprecision(h.linear_iterations > 0 ? 12 : 6)
                      << "  CA " << h.ca << "  CN " << h.cn << "  Cm " << h.cm << std::setprecision(6)
                      << "  first-order cells " << h.first_order_cells << " (new " << h.fallback_cells
                      << ")  vacuum fixes " << h.vacuum_cells
                      << (h.linear_iterations > 0
                              ? "  Newton: GMRES " + std::to_string(h.linear_iterations) + ", CFL " +
                                    std::to_string(h.cfl) + ", " + std::to_string(h.seconds) + " s"
                              : "")
                      << "\n"
                      << std::flush;
        },
        trim ? &*trim : nullptr);
    history.close(dir + "/history.csv");
    if (trim) write_trim_summary(*trim, r, residual, s["trim"]);
    s["steady"] = {{"alpha_deg", residual.config().free_stream.alpha_deg},
                   {"iterations", r.iterations},
                   {"stopped_by", r.stopped_by},
                   {"residual_drop_orders", r.residual_drop_orders},
                   {"ca", r.loads.ca},
                   {"cn", r.loads.cn},
                   {"cm", r.loads.cm},
                   {"cl", r.loads.cl},
                   {"cd", r.loads.cd},
                   {"fallback_cells_total", r.total_fallback_cells},
                   {"vacuum_cells_total", r.total_vacuum_cells},
                   {"last_fallback_iteration", r.last_fallback_iteration},
                   {"first_order_cells_at_end", residual.first_order_cells()},
                   {"held_cell_releases", r.held_releases},
                   {"seconds", r.seconds}};
    std::cout << "  " << r.iterations << " iterations (" << r.stopped_by << ", residual down " << r.residual_drop_orders
              << " orders), " << r.seconds << " s: CA " << r.loads.ca << ", CN " << r.loads.cn << ", Cm " << r.loads.cm
              << "\n";
    {
      const std::vector<flow::State> whole_q = place.on_root(q);
      const std::vector<int32_t> whole_steps = place.on_root(r.fallback_steps);
      if (place.root()) report_fallback_cells(m, whole_q, residual.config().free_stream, whole_steps, s["steady"]);
    }
    // The state first, then its pictures' fields (a full disk stops the run at the first of them).
    save_steady_start(piece_path(dir + "/steady_start.bin"), fingerprint, q, residual, s["steady"], r.fallback_steps);
    write_start_fields(r.fallback_steps);
  }
  for (const auto& [key, value] : residual_where.items()) s["steady"][key] = value;
  place.with_whole(moving, q, [&](const mesh::TetMesh& whole, const std::vector<flow::State>& whole_q) {
    s["steady"]["total_enthalpy"] = total_enthalpy_summary(whole, whole_q, residual.config().free_stream);
    s["steady"]["bow_shock"] = bow_shock_summary(whole, whole_q, residual.config().free_stream, c);
  });
  s["steady"]["first_order_cells"] = residual.first_order_cells();
  const bool capped = s["steady"]["stopped_by"] == "max_iterations";
  s["status"] = capped ? "incomplete" : "complete";
  if (capped) s["reason"] = "not converged in steady.max_iterations";
  if (c.dynamics.mode == BodyMotion::Trim && !capped && !(s["trim"]["converged"] == true)) {
    s["status"] = "incomplete";
    s["reason"] = "the trim angle's search had not converged";
  }
  if (c.dynamics.mode != BodyMotion::Fixed && c.dynamics.mode != BodyMotion::Trim) {
    s["status"] = "running";  // what --resume reads if this process is killed
    s["mesh"] = mesh_summary;
    if (place.root()) io::write_file_atomic(dir + "/summary.json", s.dump(2) + "\n");
    run_motion(c, place, residual, moving, q, dir, s, false);
  }
}
}  // namespace

nlohmann::ordered_json run_case(const io::Case& c, const mesh::TetMesh& m, const std::string& dir,
                                const nlohmann::ordered_json& mesh_summary, bool resume) {
  const auto solve_start = std::chrono::steady_clock::now();
  reset_peak_rss();
  nlohmann::ordered_json s;
  if (resume) {  // the steady start's summary, written before the motion began
    std::ifstream in(dir + "/summary.json");
    if (!in) throw io::CaseError("--resume: no " + dir + "/summary.json (nothing to resume)");
    s = nlohmann::ordered_json::parse(in, nullptr, false);
    if (!s.is_object() || !s.contains("steady") || !s["steady"].is_object())
      throw io::CaseError("--resume: " + dir + "/summary.json is not the summary of a run with a steady start");
  }
  s["case"] = c.source;
  s["reference_velocity"] = word(c.flow.reference_velocity);
  s["cells"] = m.n_cells();
  const Placement place(m);
  if (ranks().distributed()) {
    s["ranks"] = ranks().ranks;
    std::filesystem::create_directories(dir + "/pieces");  // each rank's files (placement.hpp)
  }
  mesh::TetMesh moving = place.mesh();  // the unsteady modes move it
  {
    flow::Residual residual(moving, run::flow_config_from_case(c));
    residual.set_distribution(place.distribution());
    std::vector<flow::State> q(size_t(moving.n_cells()), residual.config().free_stream.state());
    try {
      if (resume) {
        std::cout << "resuming the " << c.dynamics.mode << " motion from " << dir << "/checkpoint.bin\n";
        run_motion(c, place, residual, moving, q, dir, s, true);
      } else {
        start_and_move(c, place, moving, residual, q, dir, mesh_summary, s);
      }
    } catch (const timestep::NonPhysicalState& e) {
      s["status"] = "failed";
      s["reason"] = e.what();
      // q holds the last good level: keep it for a look at what went wrong.
      s["last_good_state"] =
          place.write_fields(dir + "/last_good_fields.vtu", moving, q, residual.config().free_stream);
    }
  }
  s["mesh"] = mesh_summary;
  // The wall time of the solution (steady start and motion, over every resumed part; not the
  // meshing), whether it completed or failed.
  s["solve_seconds"] = s.value("solve_seconds", 0.0) + base::seconds_since(solve_start);
  // This process's peak resident memory during the solution (the mesh, the flow and the solver's
  // arrays, not the mesher's; rank 0's in a distributed run), over this part of a resumed run.
  s["peak_memory_mib"] = peak_rss_mib();
  if (place.root()) io::write_file_atomic(dir + "/summary.json", s.dump(2) + "\n");
  std::cout << "freetrim run: " << s["status"].get<std::string>()
            << (s.contains("reason") ? ": " + s["reason"].get<std::string>() : "") << "\n  wrote " << dir
            << "/summary.json\n";
  return s;
}

}  // namespace ft::app
