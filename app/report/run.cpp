// The report of one run (a folder with summary.json from `freetrim run`): the answer, what ran
// (grouped, with units), the flow pictures, the free oscillation as a video, the histories.
#include <algorithm>
#include <fstream>
#include <regex>

#include "animation.hpp"
#include "charts.hpp"
#include "common.hpp"
#include "newtonian.hpp"
#include "scenes.hpp"

namespace ft::app::report {

namespace {

std::string limiter_name(const std::string& l) {
  return l == "venkatakrishnan" ? "Venkatakrishnan" : l == "minmod" ? "minmod (the note's)" : l;
}

std::string solver_name(const std::string& s) {
  return s == "lu_sgs" ? "LU-SGS" : s == "rk4" ? "four-stage" : s == "newton" ? "LU-SGS, then Newton-Krylov" : s;
}

std::string flux_name(const std::string& f) {
  return f == "van_leer"          ? "Van Leer flux-vector splitting"
         : f == "van_leer_haenel" ? "Van Leer flux-vector splitting with Haenel's energy flux"
         : f == "steger_warming"  ? "Steger-Warming flux-vector splitting"
                                  : f;
}

// "Took 3 min 53 s: mesh 6.3 s, steady start 1 min 28 s, motion ..." from the summary's times.
std::string time_taken(const json& s, const std::string& mode) {
  const json m = at(s, "motion"), st = at(s, "steady");
  const double mesh_s = number(at(s, "mesh"), "seconds"), steady_s = number(st, "seconds"),
               motion_s = number(m, "wall_seconds");
  const bool taken = at(st, "start_from").is_string();  // its seconds are the other run's
  double total = 0;
  for (double t : {mesh_s, taken ? NAN : steady_s, motion_s}) total += std::isfinite(t) ? t : 0;
  std::string t = "Took " + duration(total) + ": mesh " + duration(mesh_s) +
                  (mode == "fixed" || mode == "trim" ? ", steady solution " : ", steady start ") +
                  (taken ? "taken from another run (its " + duration(steady_s) + " not counted)" : duration(steady_s));
  if (std::isfinite(motion_s))
    t += ", motion " + duration(motion_s) + " (" + value_text(at(m, "steps")) + " steps, " +
         sig(motion_s / std::max(1.0, number(m, "steps")), 3) + " s a step)";
  return t + " of wall time.";
}

// The motion's decision in words: the answer box of a free, prescribed or fixed-angle run.
Answer run_answer(const json& s, const json& c, const std::string& mode) {
  Answer a;
  const std::string status = s.value("status", "unknown");
  const json m = at(s, "motion"), st = at(s, "steady"), d = at(c, "dynamics");
  const std::string stopped = at(m, "stopped_by").is_string() ? m["stopped_by"].get<std::string>() : "";
  const std::string criterion = at(m, "trim_criterion").is_string()   ? m["trim_criterion"].get<std::string>()
                                : at(d, "trim_criterion").is_string() ? d["trim_criterion"].get<std::string>()
                                                                      : "";
  const double band = number(m, "alpha_band_deg"), band_mean = number(m, "alpha_band_mean_deg");
  const double band_time = number(m, "band_time");
  const std::string reason = at(s, "reason").is_string() ? s["reason"].get<std::string>() : "";
  auto band_line = [&]() -> std::string {
    if (!std::isfinite(band)) return "";
    return "Over the last " + sig(band_time, 3) + " D/U_ref alpha stayed within " + fixed(band_mean - band / 2, 2) +
           "° to " + fixed(band_mean + band / 2, 2) + "° (a band " + fixed(band, 3) + "° wide, mean " +
           fixed(band_mean, 3) + "°).";
  };
  if (status == "failed") {
    a.tone = "bad";
    a.label = "Run failed";
    a.headline = "Failed";
    a.lines.push_back("Reason: " + (reason.empty() ? std::string("(none recorded)") : reason));
    if (s.contains("last_good_state"))
      a.lines.push_back("The last good state is in " + value_text(s["last_good_state"]) + ".");
    a.lines.push_back(time_taken(s, mode));
    return a;
  }
  if (status == "running") {
    a.tone = "warn";
    a.label = "No answer yet";
    a.headline = "Still running, or killed";
    a.lines.push_back(
        "summary.json was last written after the steady start; the motion's results are not in it yet. "
        "A killed run continues with `freetrim run CASE --out DIR --resume`.");
    return a;
  }
  if (mode == "fixed") {
    a.label = "Steady loads at alpha = " + fixed(number(st, "alpha_deg"), 2) + "°";
    a.headline = "Cm = " + sig(number(st, "cm"), 4) + "   CA = " + sig(number(st, "ca"), 4) +
                 "   CN = " + sig(number(st, "cn"), 4);
    const std::string by = at(st, "stopped_by").is_string() ? st["stopped_by"].get<std::string>() : "";
    const std::string how = by == "residual"  ? "the density residual fell by the steady.residual_orders asked for"
                            : by == "cm_band" ? "Cm held within steady.cm_tolerance over steady.cm_window iterations"
                                              : "stopped at steady.max_iterations";
    if (by == "max_iterations") a.tone = "warn";
    a.lines.push_back(std::string(by == "max_iterations" ? "Not converged: " : "Converged: ") + how + " (" +
                      value_text(at(st, "iterations")) + " iterations, residual down " +
                      fixed(number(st, "residual_drop_orders"), 1) + " orders).");
  } else if (mode == "trim") {
    const json t = at(s, "trim");
    const bool converged = at(t, "converged").is_boolean() && t["converged"].get<bool>();
    a.label = "Trim angle of attack (trim solver)";
    a.headline = "alpha_trim = " + fixed(number(t, "alpha_trim_deg"), 4) + "°";
    if (!converged) a.tone = "warn";
    a.lines.push_back(std::string(converged ? "Converged: " : "Not converged: ") +
                      "the free stream's angle was driven to Cm = 0 in " + value_text(at(t, "angle_updates")) +
                      " angle updates over " + value_text(at(t, "iterations")) + " iterations, from " +
                      fixed(number(t, "start_alpha_deg"), 3) + "° (" + value_text(at(t, "start")) +
                      "); at the last angle " + fixed(number(t, "alpha_final_deg"), 5) +
                      "° Cm = " + sig(number(t, "cm_final"), 3) + ", the density residual down " +
                      fixed(number(st, "residual_drop_orders"), 1) + " orders.");
  } else if (mode == "prescribed") {
    a.label = "Prescribed pitching";
    a.headline = value_text(at(m, "steps")) + " steps to t = " + sig(number(m, "physical_time"), 4) + " D/U_ref";
    a.lines.push_back("The body pitched as dynamics.prescribed_* prescribe; at the end alpha = " +
                      fixed(number(m, "final_alpha_deg"), 2) + "°, Cm = " + sig(number(m, "final_cm"), 4) + ".");
  } else if (stopped == "criterion") {
    a.label = "Trim angle of attack";
    const double trim = number(s, "alpha_trim_deg");
    if (criterion == "fit") {
      a.headline = "alpha_trim = " + fixed(trim, 3) + "°";
      a.lines.push_back("Decided by the fitted oscillator: a damped linear oscillator fitted to alpha over the last " +
                        value_text(at(d, "trim_fit_time")) + " D/U_ref predicts at most " +
                        sig(number(m, "fitted_swing_deg"), 2) + "° of swing still to come (" +
                        value_text(at(d, "trim_fit_deg")) +
                        "° asked for); the trim angle is the angle it is heading for.");
    } else if (criterion == "band") {
      a.headline = "alpha_trim = " + fixed(trim, 2) + "° ± " + fixed(band / 2, 2) + "°";
      a.lines.push_back("Decided by the settling band: alpha stayed within a band " + fixed(band, 3) +
                        "° wide (at most " + value_text(at(d, "trim_band_deg")) + "° asked for) over the last " +
                        sig(band_time, 3) +
                        " D/U_ref; the trim angle is alpha's mean over that time, ± half the band's width.");
    } else {
      a.headline =
          "alpha_trim = " + fixed(trim, 2) + "°" + (std::isfinite(band) ? " ± " + fixed(band / 2, 2) + "°" : "");
      a.lines.push_back(
          "Decided by the note's criterion (eq. 13): |dCm/dt| <= " + value_text(at(d, "trim_rate_tol")) +
          " and |Cm| <= " + value_text(at(d, "trim_cm_tol")) + " over the last " + value_text(at(d, "trim_window")) +
          " steps; the trim angle is alpha at the last step" +
          (std::isfinite(band) ? ", ± half of alpha's band over the last " + sig(band_time, 3) + " D/U_ref." : "."));
      if (const std::string b = band_line(); !b.empty()) a.lines.push_back(b);
    }
  } else if (stopped == "limit_cycle") {
    const json lc = at(m, "limit_cycle");
    a.tone = "warn";
    a.label = "No trim angle: a limit cycle";
    a.headline = "alpha oscillates about " + fixed(number(lc, "mean_deg"), 2) + "° (± " +
                 fixed(number(lc, "amplitude_deg"), 2) + "°)";
    a.lines.push_back(
        "The motion settled into a stationary limit cycle: its last " + value_text(at(lc, "periods")) + " periods of " +
        sig(number(lc, "period"), 3) +
        " D/U_ref were alike. A limit cycle does not count as a trim (the angle does not settle); summary.json "
        "records the cycle's time mean as alpha_trim_deg, with criterion_met false.");
  } else if (stopped == "interrupted") {
    a.tone = "warn";
    a.label = "No trim angle yet";
    a.headline = "Interrupted after " + value_text(at(m, "steps")) + " steps";
    a.lines.push_back(reason.empty() ? "Stopped by a signal." : reason + ".");
  } else {  // max_steps
    a.tone = "warn";
    a.label = "No trim angle yet";
    a.headline = "Step limit reached: " + value_text(at(m, "steps")) + " steps";
    a.lines.push_back(
        "This run is incomplete: " + (reason.empty() ? std::string("stopped at dynamics.max_steps") : reason) +
        ". At the end alpha = " + fixed(number(m, "final_alpha_deg"), 2) + "°, Cm = " + sig(number(m, "final_cm"), 3) +
        ".");
    if (const std::string b = band_line(); !b.empty())
      a.lines.push_back(b + (criterion == "band"
                                 ? " The criterion asks for at most " + value_text(at(d, "trim_band_deg")) + "°."
                                 : ""));
    a.lines.push_back("Continue it with a larger dynamics.max_steps (or --max-steps) and --resume.");
  }
  if (status == "incomplete" && (mode == "fixed" || mode == "trim"))
    a.lines.push_back("This run is incomplete: " + (reason.empty() ? std::string("see summary.json") : reason) + ".");
  a.lines.push_back(time_taken(s, mode));
  return a;
}

std::vector<Section> run_sections(const json& s, const json& c, const std::string& mode) {
  const json f = at(c, "flow"), d = at(c, "dynamics"), sc = at(c, "steady"), mc = at(c, "mesh");
  const json m = at(s, "motion"), st = at(s, "steady"), ms = at(s, "mesh");
  auto v = [](const json& j, const char* k) { return value_text(at(j, k)); };
  std::vector<Section> out;
  Section flow{"Flow", {}, ""};
  flow.rows = {
      {"Mach number", v(f, "mach"), ""},
      {mode == "fixed"  ? "angle of attack"
       : mode == "trim" ? "first angle of attack (flow.alpha_deg)"
                        : "initial angle of attack",
       v(f, "alpha_deg"), "deg"},
      {"ratio of specific heats", v(f, "gamma"), ""},
      {"flux", flux_name(v(f, "flux")), ""},
      {"order",
       v(f, "order") == "2"   ? "second (MUSCL)"
       : v(f, "order") == "1" ? "first"
                              : v(f, "order"),
       ""},
      {"limiter",
       limiter_name(v(f, "limiter")) + (at(f, "limiter_scope").is_string() ? ", per " + v(f, "limiter_scope") : "") +
           (!at(f, "velocity_limiting").is_string() ? ""
            : v(f, "velocity_limiting") == "vector" ? ", velocity as a vector"
                                                    : ", velocity by components"),
       ""},
      {"U_ref (time scale)", v(f, "reference_velocity") == "sound" ? "free-stream speed of sound" : "free-stream speed",
       ""}};
  out.push_back(flow);
  if (mode == "trim") {
    const json t = at(s, "trim"), tc = at(c, "trim");
    Section tr{"Trim solver", {}, ""};
    tr.rows = {
        {"first angle", fixed(number(t, "start_alpha_deg"), 4) + " (" + v(t, "start") + ")", "deg"},
        {"first slope dCm/dalpha", sig(number(t, "start_slope_per_rad"), 4) + " (" + v(t, "slope_from") + ")", "1/rad"},
        {"last slope (secant)", sig(number(t, "slope_per_rad"), 4), "1/rad"},
        {"an update after the residual fell", v(tc, "orders_per_update"), "orders"},
        {"converged when an update is at most", v(tc, "alpha_tol_deg"), "deg"},
        {"angle updates", v(t, "angle_updates"), ""},
        {"last angle, its Cm", fixed(number(t, "alpha_final_deg"), 6) + ", " + sig(number(t, "cm_final"), 3), "deg, -"},
        {"trim angle (the last corrected by Cm / slope)", fixed(number(t, "alpha_trim_deg"), 6), "deg"},
        {"converged", yes_no(at(t, "converged")), ""}};
    out.push_back(tr);
  }
  if (mode != "fixed" && mode != "trim") {
    Section mo{"Motion", {}, ""};
    const bool dual = v(d, "time_integration") == "dual_time";
    mo.rows = {{"mode", mode == "free" ? "free oscillation in pitch" : "prescribed pitching", ""},
               {"time integration",
                dual ? "dual time (BDF2), " + solver_name(v(d, "inner_solver")) + " inner iterations"
                     : "explicit four-stage (the note's)",
                ""}};
    if (mode == "free") {
      mo.rows.push_back({"inertia I_z", v(d, "inertia"), "rho D^5"});
      const json dr = at(s, "damping");
      mo.rows.push_back({"damping c",
                         dr.is_object()
                             ? sig(number(dr, "damping"), 5) + " (" + v(dr, "rule") + ": damping ratio " +
                                   sig(number(dr, "damping_ratio"), 3) + " from the modified-Newtonian slope " +
                                   sig(number(dr, "dcm_dalpha_per_rad"), 4) + " per rad)"
                             : v(d, "damping"),
                         "rho U_ref D^4"});
    }
    if (dual) {
      mo.rows.push_back({"time step", v(d, "time_step"), "D/U_ref"});
      mo.rows.push_back({"inner iterations per step, at most", v(d, "inner_iterations"), ""});
      mo.rows.push_back({"inner iterations: total, most in a step",
                         v(m, "inner_iterations_total") + ", " + v(m, "inner_iterations_max"), ""});
      mo.rows.push_back({"steps whose inner iterations did not converge", v(m, "steps_inner_not_converged"), ""});
    }
    mo.rows.push_back({"mesh motion",
                       v(d, "mesh_motion") +
                           (v(d, "mesh_motion") == "springs"
                                ? " (" + (v(d, "spring_model") == "note" ? "the note's model" : v(d, "spring_model")) +
                                      ", rigid core " + v(d, "rigid_core_radius") + " D)"
                                : ""),
                       ""});
    mo.rows.push_back({"steps", v(m, "steps") + " (at most " + v(d, "max_steps") + ")", ""});
    mo.rows.push_back({"physical time", sig(number(m, "physical_time"), 5), "D/U_ref"});
    mo.rows.push_back({"alpha at the end", fixed(number(m, "final_alpha_deg"), 3), "deg"});
    mo.rows.push_back({"Cm at the end", sig(number(m, "final_cm"), 4), ""});
    mo.rows.push_back({"largest GCL residual", sig(number(m, "max_gcl_residual"), 3), ""});
    if (at(m, "resumed_from_step").is_number()) mo.rows.push_back({"resumed from step", v(m, "resumed_from_step"), ""});
    out.push_back(mo);
    if (mode == "free") {
      Section tr{"Trim criterion", {}, ""};
      const std::string crit =
          at(m, "trim_criterion").is_string() ? m["trim_criterion"].get<std::string>() : v(d, "trim_criterion");
      if (crit == "fit") {
        tr.rows = {{"criterion", "fitted oscillator: the swing it predicts is small and its trim has held", ""},
                   {"predicted swing at most", v(d, "trim_fit_deg"), "deg"},
                   {"fitted over the last", v(d, "trim_fit_time"), "D/U_ref"},
                   {"predicted swing at the end", sig(number(m, "fitted_swing_deg"), 3), "deg"},
                   {"fitted trim at the end", fixed(number(m, "fitted_trim_deg"), 4), "deg"}};
      } else if (crit == "band") {
        tr.rows = {{"criterion", "settling band: alpha within a band over a time", ""},
                   {"band asked for, at most", v(d, "trim_band_deg"), "deg"},
                   {"over the last", v(d, "trim_band_time"), "D/U_ref"}};
      } else {
        tr.rows = {{"criterion", "the note's eq. 13: |dCm/dt| and |Cm| small over a window", ""},
                   {"window", v(d, "trim_window"), "steps"},
                   {"|dCm/dt| at most", v(d, "trim_rate_tol"), ""},
                   {"|Cm| at most", v(d, "trim_cm_tol"), ""}};
      }
      if (std::isfinite(number(m, "alpha_band_deg"))) {
        tr.rows.push_back({"alpha's band at the end", fixed(number(m, "alpha_band_deg"), 4), "deg"});
        tr.rows.push_back({"alpha's mean over it", fixed(number(m, "alpha_band_mean_deg"), 4), "deg"});
      } else {
        tr.rows.push_back({"alpha's band at the end",
                           "none yet: the run is shorter than " + v(d, "trim_band_time") + " D/U_ref", ""});
      }
      tr.rows.push_back({"met", yes_no(at(s, "criterion_met")), ""});
      if (const json lc = at(m, "limit_cycle"); lc.is_object()) {
        tr.rows.push_back({"limit cycle: stationary", yes_no(at(lc, "stationary")), ""});
        tr.rows.push_back({"limit cycle: mean, amplitude",
                           fixed(number(lc, "mean_deg"), 3) + ", " + fixed(number(lc, "amplitude_deg"), 3), "deg"});
        tr.rows.push_back({"limit cycle: period", sig(number(lc, "period"), 4), "D/U_ref"});
      }
      out.push_back(tr);
    }
    if (const json pd = at(s, "pitch_derivatives"); pd.is_object()) {
      Section p{"Pitch derivatives", {}, ""};
      if (!(at(pd, "available").is_boolean() && pd["available"].get<bool>())) {
        p.rows = {{"not available", v(pd, "reason"), ""}};
      } else {
        p.rows = {{"from", v(pd, "method"), ""},
                  {"reduced frequency k = omega D / V", sig(number(pd, "reduced_frequency"), 4), ""},
                  {"Cm_alpha", sig(number(pd, "cm_alpha_per_rad"), 4), "1/rad"},
                  {"pitch-damping sum Cm_q + Cm_alphadot", sig(number(pd, "pitch_damping_sum"), 4), ""},
                  {"dynamically stable in pitch (sum < 0)", yes_no(at(pd, "dynamically_stable")), ""}};
        if (at(pd, "periods_fitted").is_number())
          p.rows.push_back({"periods fitted", sig(number(pd, "periods_fitted"), 3), ""});
      }
      out.push_back(p);
    }
  }
  if (st.is_object()) {
    Section ss{mode == "fixed" || mode == "trim" ? "Steady solution" : "Steady start", {}, ""};
    // steady.cfl 0: flow.cfl for rk4, 10 for lu_sgs (the schema's default rule)
    const bool lu = v(sc, "solver") == "lu_sgs" || v(sc, "solver") == "newton";
    const std::string cfl = number(sc, "cfl") > 0 ? v(sc, "cfl") : lu ? "10" : v(f, "cfl");
    ss.rows = {{"solver",
                (lu                         ? "LU-SGS (implicit), CFL "
                 : v(sc, "solver") == "rk4" ? "four-stage with local steps, CFL "
                                            : v(sc, "solver") + ", CFL ") +
                    cfl,
                ""},
               {"iterations", v(st, "iterations") + " (at most " + v(sc, "max_iterations") + ")", ""},
               {"residual drop", fixed(number(st, "residual_drop_orders"), 2), "orders"},
               {"stopped by",
                v(st, "stopped_by") == "residual"         ? "residual (converged)"
                : v(st, "stopped_by") == "cm_band"        ? "Cm steady (converged)"
                : v(st, "stopped_by") == "max_iterations" ? "iteration limit (not converged)"
                                                          : v(st, "stopped_by"),
                ""},
               {"Cm", sig(number(st, "cm"), 5), ""},
               {"CA, CN", sig(number(st, "ca"), 5) + ", " + sig(number(st, "cn"), 5), ""},
               {"CL, CD", sig(number(st, "cl"), 5) + ", " + sig(number(st, "cd"), 5), ""},
               {"cells held at first order", v(st, "first_order_cells"), ""}};
    if (at(st, "start_from").is_string()) ss.rows.push_back({"taken from", v(st, "start_from"), ""});
    out.push_back(ss);
  }
  if (ms.is_object()) {
    Section me{"Mesh", {}, ""};
    me.rows = {
        {"level", at(mc, "file").is_string() && !v(mc, "file").empty() ? "from " + v(mc, "file") : v(mc, "level"), ""},
        {"cells (tetrahedra)", v(ms, "cells"), ""},
        {"nodes", v(ms, "nodes"), ""},
        {"body faces", v(ms, "body_faces"), ""},
        {"dihedral angles, smallest to largest",
         fixed(number(ms, "min_dihedral_deg"), 1) + " to " + fixed(number(ms, "max_dihedral_deg"), 1), "deg"},
        {"far-field radius", v(mc, "farfield_radius"), "D"}};
    out.push_back(me);
  }
  Section cost{"Cost", {}, ""};
  const double mesh_s = number(ms, "seconds"), steady_s = number(st, "seconds"), motion_s = number(m, "wall_seconds");
  const bool taken = at(st, "start_from").is_string();  // its seconds are the other run's
  double total = 0;
  for (double t : {mesh_s, taken ? NAN : steady_s, motion_s}) total += std::isfinite(t) ? t : 0;
  cost.rows = {{"wall time, all", fixed(total, 1), "s"},
               {"mesh", fixed(mesh_s, 1), "s"},
               {taken ? "steady (another run's, not counted)" : "steady", fixed(steady_s, 1), "s"}};
  if (std::isfinite(motion_s)) {
    cost.rows.push_back({"motion", fixed(motion_s, 1), "s"});
    cost.rows.push_back({"of which flow, mesh motion, dynamics, output",
                         fixed(number(m, "flow_seconds"), 1) + ", " + fixed(number(m, "motion_seconds"), 1) + ", " +
                             fixed(number(m, "dynamics_seconds"), 2) + ", " + fixed(number(m, "output_seconds"), 1),
                         "s"});
    const double steps = number(m, "steps"), cells = number(s, "cells");
    if (steps > 0) cost.rows.push_back({"per step", sig(motion_s / steps, 3), "s"});
    if (steps > 0 && cells > 0)
      cost.rows.push_back({"per step and cell", sig(1e6 * motion_s / steps / cells, 3), "µs"});
  }
  cost.rows.push_back({"cells", value_text(at(s, "cells")), ""});
  out.push_back(cost);
  return out;
}

// Cp at the stagnation point: behind a normal shock (Rayleigh's pitot formula, the Newtonian
// estimate's Cp_max) for M > 1, isentropic below.
double stagnation_cp(double m, double g) {
  if (m > 1) return meshgen::newtonian_cp_max(m, g);
  return (std::pow(1 + 0.5 * (g - 1) * m * m, g / (g - 1)) - 1) / (0.5 * g * m * m);
}

// fields.pvd's series: (time, file) in the order written.
std::vector<std::pair<double, std::string>> field_series(const fs::path& pvd) {
  std::vector<std::pair<double, std::string>> out;
  std::ifstream in(pvd);
  const std::regex ds("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  for (std::string line; std::getline(in, line);) {
    std::smatch mm;
    if (std::regex_search(line, mm, ds)) out.push_back({std::strtod(mm[1].str().c_str(), nullptr), mm[2].str()});
  }
  return out;
}

// The step of fields_<step>.vtu (.pvtu: a distributed run's), or -1.
long step_of(const std::string& file) {
  static const std::regex r("fields_([0-9]+)\\.p?vtu");
  std::smatch mm;
  return std::regex_match(file, mm, r) ? std::stol(mm[1].str()) : -1;
}

// The free oscillation as a video: at most kMaxFrames frames of the field series, evenly spread.
constexpr size_t kMaxFrames = 60;

void animate(const fs::path& dir, const std::vector<std::pair<double, std::string>>& series, viz::FieldView view,
             const json& summary, const std::string& mp4) {
  fs::remove(fs::path(mp4).replace_extension().string() + "_poster.png");  // not an earlier report's
  const std::string ffmpeg = viz::find_ffmpeg();
  if (ffmpeg.empty())
    throw std::runtime_error("ffmpeg is not installed (Debian package ffmpeg; `make deps` installs it)");
  std::map<long, double> alpha_at;  // from the motion history
  auto h = read_csv(dir / "history_motion.csv");
  for (size_t i = 0; i < h["step"].size() && i < h["alpha_deg"].size(); ++i)
    alpha_at[long(h["step"][i])] = h["alpha_deg"][i];
  const double alpha0 = number(at(summary, "steady"), "alpha_deg");
  std::vector<size_t> pick;
  const size_t n = std::min(series.size(), kMaxFrames);
  for (size_t k = 0; k < n; ++k) pick.push_back(n == 1 ? 0 : k * (series.size() - 1) / (n - 1));
  std::vector<viz::Frame> frames;
  for (size_t i : pick) {
    const auto& [t, file] = series[i];
    const long step = step_of(file);
    const double alpha = step == 0 ? alpha0 : alpha_at.count(step) ? alpha_at[step] : NAN;
    frames.push_back({(dir / file).string(),
                      "Cp at t = " + fixed(t, 1) + " D/U_ref (step " + std::to_string(step) +
                          "), alpha = " + fixed(alpha, 2) + " deg",
                      alpha});
  }
  const fs::path frame_dir = dir / "animation_frames";
  fs::remove_all(frame_dir);
  viz::render_field_frames(frames, view, frame_dir.string());
  const double seconds_of_video = 6.0;  // a loop long enough to follow, short enough to repeat
  const double fps = std::clamp(double(frames.size()) / seconds_of_video, 2.0, 12.0);
  viz::encode_video(frame_dir.string(), fps, mp4);
  fs::copy_file(frame_dir / "frame_000.png", fs::path(mp4).replace_extension().string() + "_poster.png",
                fs::copy_options::overwrite_existing);  // shown until the video plays
  fs::remove_all(frame_dir);
}

}  // namespace

json report_run(const fs::path& dir, const json& s) {
  Page r(dir);
  const json c = read_json_file(dir / "case.json");
  const json m = at(s, "motion");
  const std::string mode = at(m, "mode").is_string()                   ? m["mode"].get<std::string>()
                           : at(at(c, "dynamics"), "mode").is_string() ? c["dynamics"]["mode"].get<std::string>()
                                                                       : "fixed";
  r.answer(run_answer(s, c, mode));
  r.heading("What ran");
  r.sections(run_sections(s, c, mode));

  const json flow = at(c, "flow");
  // A trim run is a steady solution at the angle it found: its pictures are a fixed run's.
  const bool trim_mode = mode == "trim";
  const std::string shown = trim_mode ? "fixed" : mode;
  const double mach = number(flow, "mach");
  const double stream_alpha = trim_mode ? number(at(s, "steady"), "alpha_deg") : number(flow, "alpha_deg");
  const double alpha0 =
      std::isfinite(number(at(s, "steady"), "alpha_deg")) ? number(at(s, "steady"), "alpha_deg") : stream_alpha;
  // A field file: <name>.vtu, or a distributed run's <name>.pvtu over its pieces.
  auto field_file = [&](const std::string& name) {
    return fs::exists(dir / (name + ".pvtu")) ? dir / (name + ".pvtu") : dir / (name + ".vtu");
  };
  const fs::path end = field_file("fields");
  const fs::path initial = fs::exists(field_file("fields_0")) ? field_file("fields_0") : end;
  const bool moved = shown != "fixed" && fs::exists(end) && m.is_object();
  std::vector<std::string> field_files;
  if (fs::exists(initial)) field_files.push_back(initial.string());
  if (moved) field_files.push_back(end.string());

  // Colour ranges fixed by the free stream, the same for every picture and frame of the run:
  // Cp from the vacuum's -2 / (gamma M^2) to the stagnation point's (behind a normal shock),
  // Mach from 0 to 1.25 M_inf.
  const double gamma = std::isfinite(number(flow, "gamma")) ? number(flow, "gamma") : 1.4;
  auto range_of = [&](const std::string& array) -> std::pair<double, double> {
    if (!(mach > 0)) return {0, 0};  // the data's
    if (array == "mach") return viz::nice_range(0, 1.25 * mach);
    return viz::nice_range(-2 / (gamma * mach * mach), stagnation_cp(mach, gamma));
  };
  auto view_of = [&](const std::string& array) {
    viz::FieldView v;
    v.array = array;
    v.mach = mach;
    v.stream_alpha_deg = stream_alpha;
    if (array == "cp") {
      v.bar_title = "Cp";
      v.note = "Cp = (p - p_inf) / q_inf on the symmetry plane y = 0 and the body; x aft, z up; lengths in D";
      v.map = viz::ColourMap::viridis;
    } else {
      v.bar_title = "Mach";
      v.note = "local Mach number on the symmetry plane y = 0 and the body; x aft, z up; lengths in D";
      v.map = viz::ColourMap::cividis;
    }
    std::tie(v.lo, v.hi) = range_of(array);
    return v;
  };
  const std::string when0 = shown == "fixed" ? "" : " (start)";
  if (!field_files.empty()) {
    r.heading("Flow field");
    if (shown == "fixed") r.open("pair");  // Cp and Mach side by side; a moving run: its start and end
    for (const char* array : {"cp", "mach"}) {
      const std::string name = std::string(array) == "cp" ? "Cp" : "Mach";
      const std::string what = std::string(array) == "cp" ? "Pressure coefficient" : "Mach number";
      if (shown != "fixed") r.open("pair");
      r.picture(std::string(array) + "_initial.png",
                what + " on the symmetry plane and the body at " + (shown == "fixed" ? "" : "the initial ") +
                    "alpha = " + fixed(alpha0, 2) + "°" +
                    (std::string(array) == "cp" ? " (cf. the note's Fig. 3)" : ""),
                [&](const std::string& png) {
                  viz::FieldView v = view_of(array);
                  v.title = name + ", alpha = " + fixed(alpha0, 2) + " deg" + when0;
                  v.label_alpha_deg = alpha0;
                  viz::render_field(initial.string(), v, png);
                });
      if (moved) {
        const double alpha_end = number(m, "final_alpha_deg");
        r.picture(std::string(array) + "_final.png",
                  what + " at the end of the run, alpha = " + fixed(alpha_end, 2) + "°" +
                      (s.value("criterion_met", false) ? " (at trim)" : ""),
                  [&](const std::string& png) {
                    viz::FieldView v = view_of(array);
                    v.title = name + ", alpha = " + fixed(alpha_end, 2) +
                              " deg (end, t = " + sig(number(m, "physical_time"), 4) + ")";
                    v.label_alpha_deg = alpha_end;
                    viz::render_field(end.string(), v, png);
                  });
      }
      if (shown != "fixed") r.close();
    }
    if (shown == "fixed") r.close();
  }
  if (shown != "fixed") {
    const auto series = field_series(dir / "fields.pvd");
    r.heading("The oscillation");
    if (series.size() < 2) {
      r.paragraph("No animation: the run wrote " + std::to_string(series.size()) +
                      " field files (fields.pvd); dynamics.fields_every > 0 and at least two are needed.",
                  "bad notdrawn");
    } else {
      const size_t frames = std::min(series.size(), kMaxFrames);
      r.video("oscillation.mp4",
              "The capsule pitching in its pressure field: Cp on the symmetry plane, " + std::to_string(frames) +
                  " of the " + std::to_string(series.size()) +
                  " field files in fields.pvd (the mesh moves with the body; the free stream stays "
                  "at its initial direction)",
              [&](const std::string& mp4) {
                viz::FieldView v = view_of("cp");
                v.width = 960;
                v.height = 720;
                animate(dir, series, v, s, mp4);
              });
    }
  }
  if (fs::exists(dir / "history_motion.csv")) {
    r.heading("Histories");
    const double trim = number(s, "alpha_trim_deg");
    const bool is_trim = s.value("criterion_met", false);
    r.open("pair");
    r.picture("alpha_history.png", "Angle of attack against time, with the note's figures (cf. Fig. 4)",
              [&](const std::string& png) {
                alpha_chart({{fs::path(s.value("case", "run")).stem().string(), dir / "history_motion.csv"}},
                            is_trim ? trim : NAN, "computed trim", png);
              });
    r.picture("cm_history.png", "Pitching-moment coefficient against time", [&](const std::string& png) {
      auto cols = read_csv(dir / "history_motion.csv");
      viz::Chart ch{
          "Pitching moment about the centre of gravity", "t [D / U_ref]", "Cm", {{"Cm", cols["time"], cols["cm"]}}};
      if (!cols["time"].empty())
        ch.series.push_back(viz::reference_line("Cm = 0", 0.0, 0, cols["time"].back(), {0, 0, 0}));
      viz::render_chart(ch, png);
    });
    r.close();
  }
  if (trim_mode && fs::exists(dir / "history.csv")) {
    r.heading("The trim solver's history");
    auto cols = read_csv(dir / "history.csv");
    r.open("pair");
    r.picture("trim_alpha_history.png", "The free stream's angle against iteration: each step is an angle update",
              [&](const std::string& png) {
                viz::Chart ch{"Trim solver: angle of attack",
                              "iteration",
                              "alpha [deg]",
                              {{"alpha", cols["iteration"], cols["alpha_deg"]}}};
                if (!cols["iteration"].empty())
                  ch.series.push_back(viz::reference_line(
                      "trim " + fixed(number(at(s, "trim"), "alpha_trim_deg"), 4) + " deg",
                      number(at(s, "trim"), "alpha_trim_deg"), 0, cols["iteration"].back(), {0, 0, 0}));
                viz::render_chart(ch, png);
              });
    r.picture("trim_cm_history.png",
              "|Cm| against iteration (log scale): it falls with the residual once the angle has settled",
              [&](const std::string& png) {
                std::vector<double> it, cm;
                for (size_t k = 0; k < cols["cm"].size() && k < cols["iteration"].size(); ++k)
                  if (cols["cm"][k] != 0) it.push_back(cols["iteration"][k]), cm.push_back(std::abs(cols["cm"][k]));
                viz::Chart ch{"Trim solver: pitching moment", "iteration", "|Cm|", {{"|Cm|", it, cm}}};
                ch.log_y = true;
                viz::render_chart(ch, png);
              });
    r.close();
  }
  r.open("pair");
  if (fs::exists(dir / "history.csv"))
    r.picture(
        "steady_residual.png",
        std::string(shown == "fixed" ? "Steady solution" : "Steady start") + ": density residual against iteration",
        [&](const std::string& png) {
          auto cols = read_csv(dir / "history.csv");
          viz::Chart ch{shown == "fixed" ? "Steady solution: convergence" : "Steady start: convergence",
                        "iteration",
                        "density residual (L2)",
                        {{"residual", cols["iteration"], cols["residual_rho"]}}};
          ch.log_y = true;
          viz::render_chart(ch, png);
        });
  if (fs::exists(dir / "mesh.vtu"))
    r.picture("surface_grid.png", "Body surface grid (cf. the note's Fig. 2)", [&](const std::string& png) {
      viz::render_surface_grid((dir / "mesh.vtu").string(), "Body surface grid", png);
    });
  r.close();
  const std::string name =
      s.contains("case") ? fs::path(value_text(s["case"])).stem().string() : dir.filename().string();
  const std::string kind = mode == "fixed"  ? "steady run at a fixed angle"
                           : mode == "trim" ? "trim solver (a steady run whose angle is driven to Cm = 0)"
                           : mode == "free" ? "free oscillation"
                                            : "prescribed pitching";
  return r.write("freetrim run: " + name,
                 kind + "; case " + value_text(at(s, "case")) + "; status " + s.value("status", "unknown") +
                     (s.contains("reason") ? " (" + value_text(s["reason"]) + ")" : ""),
                 provenance(dir));
}

}  // namespace ft::app::report
