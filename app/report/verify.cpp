// The report of a verification folder (verify/run_all.sh): the last line of each *.log is a
// program's JSON result. The checks table (also written as summary.json: checks with name,
// passed, threshold, measured; benchmarks), then each check with its plot, the timings, and the
// studies' and sweeps' own reports.
#include <algorithm>
#include <fstream>
#include <functional>

#include "bench_history.hpp"
#include "charts.hpp"
#include "common.hpp"
#include "uncertainty.hpp"

namespace ft::app::report {

namespace {

// One row of the checks table: what a verification program's JSON result claims and measured.
json check_of(const std::string& log, const json& j) {
  const std::string n = at(j, "name").is_string() ? j["name"].get<std::string>() : log;
  const bool passed = at(j, "passed") == true;
  json c{{"name", n}, {"passed", passed}};
  auto set = [&](const std::string& threshold, const json& measured) {
    c["threshold"] = threshold;
    c["measured"] = measured;
  };
  if (at(j, "criterion").is_string()) {  // each verification program and study states its own, and its verdict
    set(j["criterion"].get<std::string>(), at(j, "measured"));
  } else if (j.contains("study")) {
    set("a study.json with its verdict", at(j, "measured"));
  } else if (j.contains("table")) {  // a sweep
    c["passed"] = j.value("all_converged", false);
    if (at(j, "alpha_trim_deg").is_number() || !j["table"].is_array()) {
      set("every angle converged", at(j, "alpha_trim_deg"));
    } else {  // no sign change (e.g. one angle): the angles' Cm
      json cms = json::array();
      for (const auto& row : j["table"]) cms.push_back(at(row, "cm"));
      set("every angle converged (measured: Cm)", cms);
    }
  } else
    set("-", json());
  return c;
}

// The free-oscillation trims a verification folder holds, each with its label and mesh size.
std::vector<std::pair<std::string, double>> free_trims(const std::map<std::string, json>& results) {
  std::vector<std::pair<std::string, double>> t;
  if (results.count("consistency") && at(at(results.at("consistency"), "free_springs"), "alpha_trim_deg").is_number())
    t.push_back({"free oscillation (consistency, " + value_text(results.at("consistency")["cells"]) + " cells)",
                 results.at("consistency")["free_springs"]["alpha_trim_deg"].get<double>()});
  for (const auto& [log, j] : results)
    if (at(j, "kind") == "cases" && at(j, "trim_mean_deg").is_number() && !j.contains("max_steps")) {
      const json& runs = j["runs"];
      t.push_back({"free oscillation (" + log + ", mean, " + (runs.empty() ? "-" : value_text(at(runs[0], "cells"))) +
                       " cells)",
                   j["trim_mean_deg"].get<double>()});
    }
  return t;
}

// A measured value for the reader: numbers to 6 significant digits, also inside arrays and objects.
std::string rounded_text(const json& v) {
  if (v.is_number_float()) return sig(v.get<double>(), 6);
  if (v.is_array()) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + rounded_text(v[i]);
    return s + "]";
  }
  if (v.is_object()) {
    std::string s = "{";
    bool first = true;
    for (const auto& [k, e] : v.items()) s += (first ? "" : ", ") + k + ": " + rounded_text(e), first = false;
    return s + "}";
  }
  return value_text(v);
}

// The sub-folders that hold a report of their own (studies, sweeps), by name.
std::vector<std::string> sub_reports(const fs::path& dir) {
  std::vector<std::string> subs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / "index.html")) subs.push_back(e.path().filename().string());
  std::sort(subs.begin(), subs.end());
  return subs;
}

// A plot that belongs to a check: drawn here (render) or shown from a sub-report (render empty).
struct Plot {
  std::string file, caption;
  std::function<void(const std::string&)> render;
};

// The plots of each check, by the check's log name.
std::map<std::string, std::vector<Plot>> verify_plots(const fs::path& dir, const std::map<std::string, json>& results) {
  std::map<std::string, std::vector<Plot>> plots;
  auto log_of = [&](const std::string& name) -> std::string {  // the log whose result has this name
    for (const auto& [log, j] : results)
      if (at(j, "name") == name) return log;
    return "";
  };
  if (const std::string log = log_of("mms"); !log.empty())
    plots[log].push_back(
        {"mms_order.png",
         "Manufactured solution: L2 density error against mesh size (log-log), observed orders in the legend",
         [&, log](const std::string& png) {
           viz::Chart c{"Manufactured solution: error against mesh size", "h", "L2 error of density", {}};
           c.log_x = c.log_y = true;
           size_t i = 0;
           for (const auto& [k, v] : results.at(log).items()) {
             if (!v.is_object() || !v.contains("levels")) continue;
             viz::Series s{
                 k + " (order " + value_text(v["observed_order_l2_density"]) + ")", {}, {}, viz::palette(i++)};
             for (const auto& l : v["levels"]) s.x.push_back(l["h"]), s.y.push_back(l["l2_rho"]);
             c.series.push_back(s);
           }
           viz::render_chart(c, png);
         }});
  for (const char* cone : {"cone15", "cone20"}) {
    const std::string log = log_of(cone);
    if (log.empty()) continue;
    plots[log].push_back({std::string(cone) + "_profile.png",
                          std::string("Sharp cone ") + (std::string(cone) == "cone15" ? "15" : "20") +
                              " deg, Mach 4: surface Cp against x (azimuthal averages over bands of 0.05 L) on each "
                              "mesh, and Taylor-Maccoll",
                          [&, log, cone = std::string(cone)](const std::string& png) {
                            const json& j = results.at(log);
                            viz::Chart c{std::string("Cone ") + (cone == "cone15" ? "15" : "20") +
                                             " deg: surface pressure against Taylor-Maccoll",
                                         "x / L",
                                         "Cp",
                                         {}};
                            size_t i = 0;
                            for (const auto& l : j.value("levels", json::array())) {
                              viz::Series s{value_text(l["level"]) + " (" + value_text(l["cells"]) + " cells, error " +
                                                value_text(json(100 * l["rel_error"].get<double>())) + " %)",
                                            {},
                                            {},
                                            viz::palette(i++)};
                              for (const auto& p : l["cp_profile"]) s.x.push_back(p["x"]), s.y.push_back(p["cp"]);
                              c.series.push_back(s);
                            }
                            c.series.push_back(viz::reference_line("Taylor-Maccoll " + value_text(j["cp_exact"]),
                                                                   j["cp_exact"].get<double>(), 0.3, 0.8, {0, 0, 0}));
                            viz::render_chart(c, png);
                          }});
  }
  if (const std::string log = log_of("freestream-moving"); !log.empty())
    for (const std::string scheme : {"explicit", "dual time (BDF2)"}) {
      bool any = false;  // (a result may hold one scheme only)
      for (const auto& row : results.at(log).value("motions", json::array()))
        any = any || row.value("scheme", "") == scheme;
      if (!any) continue;
      plots[log].push_back(
          {std::string("freestream_moving_") + (scheme == "explicit" ? "explicit" : "dual") + ".png",
           "Free stream on moving meshes, " + scheme +
               ": largest relative deviation against step (explicit-step lengths), "
               "GCL on (solid) and off (dashed); exact zeros drawn at 1e-17",
           [&, log, scheme](const std::string& png) {
             const json& j = results.at(log);
             viz::Chart c{"Free-stream preservation, " + scheme, "step", "max relative deviation", {}};
             c.log_y = true;
             size_t i = 0;
             for (const auto& row : j.value("motions", json::array())) {
               if (row.value("scheme", "") != scheme) continue;
               auto floor = [](std::vector<double> v) {
                 for (double& d : v) d = std::max(d, 1e-17);
                 return v;
               };
               const auto steps = numbers(at(row, "history_step"));
               const auto color = viz::palette(i++);
               c.series.push_back(
                   {value_text(row["motion"]) + ", GCL", steps, floor(numbers(at(row, "history_deviation"))), color});
               if (row.contains("history_deviation_gcl_off"))
                 c.series.push_back({value_text(row["motion"]) + ", GCL off", steps,
                                     floor(numbers(row["history_deviation_gcl_off"])), color, true});
             }
             if (i == 0) throw std::runtime_error("no " + scheme + " motions in the result");
             c.series.push_back(viz::reference_line("threshold 1e-12", 1e-12, 0, j.value("steps", 1.0), {0, 0, 0}));
             viz::render_chart(c, png);
           }});
    }
  if (const std::string log = log_of("deformation-limit"); !log.empty())
    plots[log].push_back(
        {"mesh_quality.png", "Smallest dihedral angle against body rotation for each spring model",
         [&, log](const std::string& png) {
           viz::Chart c{"Mesh quality under deformation", "body rotation [deg]", "min dihedral angle [deg]", {}};
           size_t i = 0;
           for (const auto& [model, v] : results.at(log)["models"].items()) {
             viz::Series s{model, {}, {}, viz::palette(i++)};
             for (const auto& row : v["table"]) s.x.push_back(row["angle_deg"]), s.y.push_back(row["min_dihedral_deg"]);
             c.series.push_back(s);
           }
           viz::render_chart(c, png);
         }});
  // Cm against alpha from every sweep here, with the free-oscillation trims marked on Cm = 0:
  // with the consistency check if there is one, else with the first sweep.
  std::vector<viz::Series> sweeps;
  std::string first_sweep;
  for (const auto& [log, j] : results)
    if (j.contains("table") && j["table"].is_array()) {
      if (first_sweep.empty()) first_sweep = log;
      viz::Series s{
          "static sweep (" + log + ", " + value_text(at(j, "cells")) + " cells)", {}, {}, viz::palette(sweeps.size())};
      for (const auto& row : j["table"])
        if (at(row, "cm").is_number()) s.x.push_back(row["alpha_deg"]), s.y.push_back(row["cm"]);
      if (s.x.size() == 1) s.points = true;
      sweeps.push_back(s);
    }
  if (results.count("consistency") && at(results.at("consistency"), "sweep").is_object()) {
    const json& sw = results.at("consistency")["sweep"];
    sweeps.push_back({"static, consistency (" + value_text(results.at("consistency")["cells"]) + " cells)",
                      numbers(sw["alpha_deg"]), numbers(sw["cm"]), viz::palette(sweeps.size()), false, true});
  }
  const std::string cm_owner = results.count("consistency") ? "consistency" : first_sweep;
  if (!sweeps.empty())
    plots[cm_owner].push_back(
        {"cm_vs_alpha.png",
         "Static Cm against alpha (force-measuring method) with the free-oscillation trims marked on Cm = 0",
         [&, sweeps](const std::string& png) {
           viz::Chart c{"Pitching moment against angle of attack", "alpha [deg]", "Cm", sweeps};
           double lo = 1e300, hi = -1e300;
           for (const auto& s : sweeps)
             for (double a : s.x) lo = std::min(lo, a), hi = std::max(hi, a);
           c.series.push_back(viz::reference_line("Cm = 0", 0.0, lo, hi, {0, 0, 0}));
           size_t i = 5;
           for (const auto& [label, a] : free_trims(results))
             c.series.push_back(
                 {label + " " + value_text(json(a)) + " deg", {a}, {0.0}, viz::palette(i++), false, true});
           viz::render_chart(c, png);
         }});
  // The studies' and sweeps' own reports hold their pictures: the main ones are shown with their
  // check (a study's or sweep's folder has its log's name).
  for (const auto& [log, j] : results)
    for (const char* png : {"alpha_histories.png", "trim_vs_initial_angle.png", "trim_vs_mesh.png", "cm_vs_alpha.png"})
      if (fs::exists(dir / log / "index.html") && fs::exists(dir / log / png))
        plots[log].push_back(
            {log + "/" + png, log + ": " + png + " (from its own report, " + log + "/index.html)", nullptr});
  return plots;
}
}  // namespace

namespace {
const char* const kBenchTargets =
    "medium mesh: the note's residual <= 150 ns/cell on 1 thread, the production one <= 1.3 times that, "
    "2-thread speed-up >= 1.9 for both, a dual-time step of note case 3 <= 1.0 s on 2 threads";
}  // namespace

json report_verify(const fs::path& dir) {
  Page r(dir);
  json checks = json::array(), benchmarks = json::array();
  json bench_measured;                  // the bench's figures as it wrote them (the history holds them so)
  std::vector<std::string> check_logs;  // each check's log name
  std::map<std::string, json> results;
  std::vector<std::string> logs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".log") logs.push_back(e.path().stem().string());
  std::sort(logs.begin(), logs.end());  // the same order on every file system
  for (const auto& name : logs) {
    std::ifstream in(dir / (name + ".log"));
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    json j;
    try {
      j = json::parse(last);
    } catch (const json::parse_error&) {
      j = nullptr;
    }
    if (!j.is_object()) {
      checks.push_back({{"name", name},
                        {"passed", false},
                        {"threshold", "a result"},
                        {"measured", "no result (see " + name + ".log)"}});
      check_logs.push_back(name);
      continue;
    }
    results[name] = j;
    if (at(j, "name") == "bench")  // a timing: measured, not checked, and not the same on a rerun
    {
      bench_measured = j;
      json b = j;
      b["targets"] = kBenchTargets;
      benchmarks.push_back(b);
    } else {
      checks.push_back(check_of(name, j));
      check_logs.push_back(name);
    }
  }
  size_t failed = 0;
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : checks) {
    failed += !c["passed"].get<bool>();
    rows.push_back({value_text(c["name"]), c["passed"].get<bool>() ? "passed" : "FAILED",
                    value_text(c.value("threshold", json("-"))), rounded_text(c["measured"])});
  }
  const json profile = read_json_file(dir / "profile.json");  // written by verify/run_all.sh
  Answer a;
  a.tone = failed == 0 && !checks.empty() ? "ok" : "bad";
  a.label = "Verification";
  a.headline = std::to_string(checks.size() - failed) + " of " + std::to_string(checks.size()) + " checks passed";
  if (failed > 0) {
    std::string names;
    for (const auto& c : checks)
      if (!c["passed"].get<bool>()) names += (names.empty() ? "" : ", ") + value_text(c["name"]);
    a.lines.push_back("Failed: " + names + ".");
  }
  if (profile.is_object()) {
    a.lines.push_back("Profile: " + value_text(at(profile, "profile")) + ". " + value_text(at(profile, "description")));
    if (at(profile, "total_seconds").is_number())
      a.lines.push_back("Took " + duration(number(profile, "total_seconds")) + " of wall time.");
  }
  r.answer(a);
  r.heading("Checks");
  r.table({"check", "result", "threshold", "measured"}, rows, 1);
  const auto trims = uncertainty_rows(dir, free_trims(results));
  if (!trims.empty()) {
    r.heading("The trim and its uncertainty");
    r.paragraph(
        "Every trim this folder measured, against the choice that made it: the mesh studies' levels with "
        "their extrapolation and band (or why there is none), each discretisation choice's trim and its "
        "difference from the first, and the free oscillations of the checks.",
        "subtitle");
    r.table(uncertainty_columns(), trims);
  }
  // The ablations (variants studies with one free run each): what each departure from the note's
  // method buys and costs, whether its run completed.
  for (const auto& [name, j] : results) {
    if (at(j, "kind") != "variants" || at(j, "trim_from") != "free") continue;
    r.heading("One departure at a time: " + name);
    r.paragraph("The free oscillation of " + value_text(at(j, "file")) +
                    "'s base case with each variant's case keys "
                    "merged in: how its run ended, its trim and its change from the first variant's, its steps, "
                    "physical time and wall time (steady start and motion).",
                "subtitle");
    r.table(free_variant_columns(), free_variant_rows(j));
  }
  // The trim-solver checks' ways to the trim on one mesh: time and cell updates (measured).
  std::vector<std::vector<std::string>> to_trim;
  for (const auto& [name, j] : results) {
    if (at(j, "name") != "trim-solver") continue;
    const double cells = number(j, "cells");
    auto row = [&](const std::string& how, const json& trim, double iterations, double seconds) {
      to_trim.push_back({value_text(at(j, "level")) + " (" + value_text(at(j, "cells")) + " cells)", how,
                         rounded_text(trim), value_text(json(long(iterations))), sig(iterations * cells, 3),
                         fixed(seconds, 1)});
    };
    double it = 0, sec = 0;
    for (const auto& angle : j.value("sweep", json::array()))
      it += number(angle, "iterations"), sec += number(angle, "seconds");
    row("static sweep: three angles from the free stream, quadratic zero of Cm", at(j, "static_trim_deg"), it, sec);
    const json t = at(j, "trim_solver");
    row("trim solver (dynamics.mode trim)", at(t, "alpha_trim_deg"), number(t, "iterations"), number(t, "seconds"));
    for (const auto& f : j.value("free_runs", json::array()))
      row("free oscillation, " + value_text(at(f, "case")) + " (damping " + sig(number(f, "damping"), 3) + ", " +
              value_text(at(f, "trim_criterion")) + "; " + value_text(at(f, "steps")) + " steps)",
          at(f, "alpha_trim_deg"), number(f, "iterations"), number(f, "seconds"));
  }
  if (!to_trim.empty()) {
    r.heading("Time to trim (measured, not checked)");
    r.paragraph(
        "Each way to the trim on one mesh: its angle, its iterations (steady ones, or a free run's steady "
        "start and pseudo-time iterations), cell updates (iterations times cells) and wall time.",
        "subtitle");
    r.table({"mesh", "method", "trim [deg]", "iterations", "cell updates", "wall time [s]"}, to_trim);
  }
  // The uniqueness checks' starts: the flow each converged to, and where its surface pressure
  // peaks (the fine capsule's two flows differ in where the windward stagnation region sits).
  std::vector<std::vector<std::string>> starts;
  std::vector<std::string> differ;
  for (const auto& [name, j] : results) {
    if (at(j, "name") != "uniqueness") continue;
    const std::string mesh = value_text(at(j, "level")) + " (" + value_text(at(j, "cells")) + " cells), " +
                             value_text(at(j, "flux")) + (number(j, "order") == 1 ? ", first order" : "") + ", " +
                             sig(number(j, "alpha_deg"), 4) + " deg";
    for (const auto& s : j.value("starts", json::array())) {
      const json peak = at(s, "surface_cp_peak");
      starts.push_back({mesh, value_text(at(s, "start")), sig(number(s, "cm"), 10), sig(number(s, "cy"), 4),
                        sig(number(peak, "cp"), 4), sig(number(peak, "r"), 3), sig(number(peak, "azimuth_deg"), 3),
                        sig(number(s, "residual_drop_orders"), 3), value_text(at(s, "iterations"))});
    }
    const json where = at(j, "pressure_difference_cell"), x = at(where, "x");
    std::string point = "-";
    if (x.is_array() && x.size() == 3)
      point = "(" + sig(x[0].get<double>(), 3) + ", " + sig(x[1].get<double>(), 3) + ", " + sig(x[2].get<double>(), 3) +
              ")";
    differ.push_back(mesh + ": Cm spread " + sig(number(j, "cm_spread"), 3) + "; the two most different flows' " +
                     "pressures differ most in cell " + value_text(at(where, "cell")) + " at " + point + ", by " +
                     sig(number(j, "pressure_difference"), 3) + " of the largest pressure.");
  }
  if (!starts.empty()) {
    r.heading("One flow per angle: the uniqueness checks' starts");
    r.paragraph(
        "The steady flow each start converged to at the check's angle: its Cm and side force Cy, where its "
        "body surface pressure peaks (Cp, the distance r from the axis in D, the azimuth from the windward "
        "pitch plane), the residual's fall and the iterations. Two flows show as two groups of rows.",
        "subtitle");
    r.table({"mesh, flux, angle", "start", "Cm", "Cy", "peak Cp", "at r [D]", "azimuth [deg]", "orders", "iterations"},
            starts);
    for (const std::string& line : differ) r.paragraph(line);
  }
  // The pitch-damping checks' derivatives against reduced frequency (stable: the better-converged
  // forced sum is negative, where doubling the iterations moved it within the check's tolerance).
  std::vector<std::vector<std::string>> damping;
  auto stable = [](double sum) {
    return std::isnan(sum) ? std::string("-") : sum < 0 ? std::string("yes") : std::string("no");
  };
  for (const auto& [name, j] : results) {
    if (at(j, "name") != "pitch-damping") continue;
    for (const auto& f : j.value("frequencies", json::array())) {
      const json free = at(f, "free"), forced = at(f, "forced");
      damping.push_back({value_text(at(j, "level")) + " (" + value_text(at(j, "cells")) + " cells)",
                         sig(number(free, "reduced_frequency"), 3), sig(number(free, "half_swing_deg"), 3),
                         sig(number(free, "cm_alpha_per_rad"), 4), sig(number(forced, "cm_alpha_per_rad"), 4),
                         sig(number(free, "pitch_damping_sum"), 4), sig(number(forced, "pitch_damping_sum"), 4),
                         sig(number(at(f, "forced_twice_the_inner_iterations"), "pitch_damping_sum"), 4),
                         fixed(100 * number(f, "relative_difference"), 1),
                         number(f, "inner_iterations_change") > number(j, "tolerance")
                             ? std::string("not converged")
                             : stable(number(at(f, "forced_twice_the_inner_iterations"), "pitch_damping_sum"))});
    }
  }
  if (!damping.empty()) {
    r.heading("Pitch damping against reduced frequency");
    r.paragraph(
        "The pitch-damping sum Cm_q + Cm_alphadot (per unit q D / V) from a free oscillation without "
        "artificial damping (the swing's decay) and from a forced one at the free run's frequency and "
        "swing (the moment's out-of-phase part), and the forced one again with twice the pseudo-time iterations "
        "a step; a negative sum damps the motion: dynamically stable in pitch (not converged: the doubled "
        "iterations moved the sum by more than the check's tolerance).",
        "subtitle");
    r.table({"mesh", "k = omega D / V", "half swing [deg]", "Cm_alpha free", "Cm_alpha forced", "sum free",
             "sum forced", "sum forced, twice the iterations", "|free - forced| [%]", "stable"},
            damping);
  }
  // Each check with its threshold, what it measured, and its plots.
  const auto plots = verify_plots(dir, results);
  r.heading("Each check with its plots");
  for (size_t i = 0; i < checks.size(); ++i) {
    const json& c = checks[i];
    const bool passed = c["passed"].get<bool>();
    r.open(std::string("check ") + (passed ? "passed" : "failed"));
    r.raw("<div class=\"facts\"><h3>" + html(value_text(c["name"])) + "<span class=\"badge\">" +
          (passed ? "passed" : "FAILED") + "</span></h3>\n<dl><dt>threshold</dt><dd>" +
          html(value_text(c.value("threshold", json("-")))) + "</dd><dt>measured</dt><dd>" +
          html(rounded_text(c["measured"])) + "</dd><dt>log</dt><dd><a href=\"" + html(check_logs[i]) + ".log\">" +
          html(check_logs[i]) + ".log</a></dd></dl></div>\n");
    r.open("plots");
    const auto it = plots.find(check_logs[i]);
    if (it == plots.end() || it->second.empty()) {
      r.paragraph("No plot for this check: its result is the measured value.", "subtitle");
    } else {
      for (const Plot& p : it->second) {
        if (p.render)
          r.picture(p.file, p.caption, p.render);
        else
          r.figure(p.file, p.caption);
      }
    }
    r.close();
    r.close();
  }
  if (!benchmarks.empty()) {
    r.heading("Benchmarks (timings: measured, not checked)");
    std::vector<std::vector<std::string>> b;
    for (const auto& x : benchmarks) {
      auto pair = [&](const char* one, const char* two) { return sig(number(x, one)) + " / " + sig(number(x, two)); };
      b.push_back(
          {value_text(at(x, "level")), sig(number(x, "triad_gb_per_s_2t")),
           pair("ns_per_cell_residual_note_1t", "ns_per_cell_residual_note_2t"),
           pair("ns_per_cell_residual_production_1t", "ns_per_cell_residual_production_2t"),
           fixed(number(x, "bound_ns_per_cell_production_1t") / number(x, "ns_per_cell_residual_production_1t"), 2),
           sig(number(x, "flops_per_cell_residual_production")) + " (" +
               fixed(number(x, "flops_per_cell_residual_production") / number(x, "ns_per_cell_residual_production_1t") /
                         number(x, "peak_gflop_per_s_1t"),
                     2) +
               ")",
           pair("ns_per_cell_stage_1t", "ns_per_cell_stage_2t"), sig(number(x, "seconds_per_dual_time_step_1b")),
           sig(number(x, "bytes_per_cell")), value_text(x["targets"])});
    }
    r.table({"mesh", "triad GB/s (2 threads)", "note's residual ns/cell (1 / 2 threads)",
             "production residual ns/cell (1 / 2 threads)", "production: of its bandwidth bound (1 thread)",
             "production flops/cell (of the arithmetic peak, 1 thread)", "four-stage stage ns/cell (1 / 2 threads)",
             "dual-time step s (1 LU-SGS block)", "bytes/cell", "targets"},
            b);
    // The guard: against the last earlier call on the same machine.
    const BenchComparison c = compare_with_previous_bench(bench_measured, dir / "bench_history.jsonl");
    if (c.previous.empty()) {
      r.paragraph(
          "No earlier call of this profile measured the bench on this machine (bench_history.jsonl): nothing to "
          "compare with.");
    } else {
      r.paragraph("Against the last earlier call on this machine (" + c.previous + "): " +
                      (c.slower > 0 ? std::to_string(c.slower) + " figure(s) slower by more than " +
                                          fixed(kSlowerBeyondNoise, 1) + " times, beyond the machine's own spread."
                                    : "no figure slower by more than " + fixed(kSlowerBeyondNoise, 1) +
                                          " times (the machine's own spread)."),
                  c.slower > 0 ? "bad" : "");
      r.table({"figure", "previous", "this call", "this / previous", "verdict"}, c.rows);
    }
  }
  if (profile.is_object() && profile.contains("steps")) {
    r.heading("Wall time of each step");
    std::vector<std::vector<std::string>> t;
    for (const auto& s : profile["steps"])
      t.push_back({value_text(at(s, "name")), value_text(at(s, "seconds")), value_text(at(s, "exit"))});
    r.table({"step", "seconds", "exit status"}, t);
  }
  const std::vector<std::string> subs = sub_reports(dir);
  if (!subs.empty()) {
    r.heading("Reports of the studies and sweeps");
    for (const auto& s : subs) r.link(s + "/index.html", s);
  }
  std::ofstream(dir / "summary.json")
      << json{{"checks", checks}, {"checks_failed", failed}, {"benchmarks", benchmarks}}.dump(2) << "\n";
  json out = r.write("freetrim verification",
                     profile.is_object() ? value_text(at(profile, "profile")) + " profile" : "", provenance(dir));
  out["checks"] = checks.size();
  out["checks_failed"] = failed;
  return out;
}

}  // namespace ft::app::report
