// The reports of a study (study.json from `freetrim study`) and of a static sweep
// (sweep_summary.json from `freetrim sweep`): the answer, the table of runs or angles, the charts.
#include <algorithm>

#include "charts.hpp"
#include "common.hpp"

namespace ft::app::report {

namespace {

std::string study_kind_text(const std::string& kind) {
  return kind == "cases"           ? "the note's cases"
         : kind == "initial_angle" ? "initial angles"
         : kind == "mesh"          ? "mesh levels"
         : kind == "variants"      ? "discretisation choices"
                                   : kind;
}

Answer study_answer(const json& st) {
  Answer a;
  const std::string kind = value_text(at(st, "kind")), status = value_text(at(st, "status"));
  const json runs = at(st, "runs").is_array() ? st["runs"] : json::array();
  // Trims are the runs that met their criterion; a limit cycle's mean is not one.
  std::vector<double> trims;
  size_t cycles = 0, failed = 0, short_or_open = 0;
  double wall = 0;
  const bool steady_runs = value_text(at(st, "trim_from")) == "static";  // a static mesh study's runs
  for (const auto& run : runs) {
    const bool met = steady_runs ? value_text(at(run, "status")) == "complete"
                                 : at(run, "criterion_met") == true && at(run, "alpha_trim_deg").is_number();
    if (met && !steady_runs)
      trims.push_back(run["alpha_trim_deg"].get<double>());
    else if (met) {  // a converged steady run: its Cm is in its level's row
    } else if (value_text(at(run, "stopped_by")) == "limit_cycle")
      ++cycles;
    else if (value_text(at(run, "status")) == "failed" || value_text(at(run, "status")) == "not run")
      ++failed;
    else
      ++short_or_open;
    if (std::isfinite(number(run, "wall_seconds")))
      wall += number(run, "wall_seconds");
    else if (std::isfinite(number(run, "seconds")))
      wall += number(run, "seconds");  // a steady run's
    else if (std::isfinite(number(run, "solve_seconds")))
      wall += number(run, "solve_seconds");  // a run that failed early
  }
  const std::string n_runs = std::to_string(runs.size()) + " run" + (runs.size() == 1 ? "" : "s");
  if (st.contains("max_steps")) {
    a.tone = failed == 0 ? "ok" : "bad";
    a.label = "Short runs (a smoke test of the study)";
    a.headline =
        failed == 0 ? "None of the " + n_runs + " failed" : std::to_string(failed) + " of " + n_runs + " failed";
    a.lines.push_back("Each run stopped after " + value_text(st["max_steps"]) +
                      " steps, long before a trim: no trim angle is claimed.");
  } else if (kind == "mesh" && at(at(st, "richardson"), "alpha_trim_extrapolated_deg").is_number()) {
    const json& rr = st["richardson"];
    a.label = "Trim angle of attack, mesh-independent (Richardson extrapolation)";
    a.headline = "alpha_trim = " + fixed(number(rr, "alpha_trim_extrapolated_deg"), 2) + "° (GCI " +
                 fixed(number(rr, "gci_fine_deg"), 2) + "° on the finest mesh)";
    a.lines.push_back(
        std::string(value_text(at(st, "trim_from")) == "static"
                        ? "Each level's trim from its steady Cm at " + value_text(at(st, "static_angles_deg")) +
                              " deg (Cm = 0 on the quadratic through the three angles around the change of sign); "
                        : "Each level's trim from a free oscillation; ") +
        "the finest three levels " + value_text(at(rr, "levels")) + " by Richardson extrapolation (" +
        value_text(at(rr, "method")) + "): observed order " + fixed(number(rr, "observed_order"), 2) +
        ", refinement ratios " + fixed(number(rr, "r21"), 2) + " and " + fixed(number(rr, "r32"), 2) +
        "; GCI_fine = " + fixed(100 * number(rr, "gci_fine"), 2) + " % of the finest mesh's trim.");
    if (at(rr, "oscillatory") == true) {
      a.tone = "warn";
      a.lines.push_back(
          "The differences between the meshes change sign (oscillatory convergence): the extrapolation is not "
          "reliable.");
    }
    if (at(rr, "order_iteration_converged") == false) {
      a.tone = "warn";
      a.lines.push_back("The iteration for the observed order did not converge.");
    }
  } else if (kind == "variants" && at(st, "variants").is_array()) {
    // One mesh, several choices: the range of their trims is the table's answer, bounded by nothing.
    std::vector<double> v_trims;
    for (const auto& v : st["variants"])
      if (at(v, "alpha_trim_deg").is_number())
        v_trims.push_back(v["alpha_trim_deg"].get<double>());
      else
        a.lines.push_back("Variant " + value_text(at(v, "variant")) +
                          " has no trim: " + value_text(at(v, "why_no_trim")) + ".");
    const bool free = value_text(at(st, "trim_from")) == "free";
    a.label = free ? "Free-oscillation trim with one choice changed at a time"
                   : "Static trim under each discretisation choice";
    if (v_trims.empty()) {
      a.tone = "bad";
      a.headline = "No variant has a trim";
    } else {
      const auto [lo, hi] = std::minmax_element(v_trims.begin(), v_trims.end());
      a.headline =
          "alpha_trim from " + fixed(*lo, 2) + "° to " + fixed(*hi, 2) + "° (range " + fixed(*hi - *lo, 2) + "°)";
      a.lines.insert(a.lines.begin(),
                     std::to_string(v_trims.size()) + " variants' " +
                         (free ? std::string("trims from one free oscillation each")
                               : "static trims from steady Cm at " + value_text(at(st, "static_angles_deg")) + " deg") +
                         ", each on the same mesh; the table below gives each minus the first's.");
    }
  } else if (kind == "mesh" && at(st, "levels").is_array()) {
    a.tone = status == "interrupted" ? "warn" : "bad";
    a.label = "No mesh-independent trim angle";
    a.headline = "No Richardson extrapolation";
    for (const auto& l : st["levels"])
      if (!at(l, "alpha_trim_deg").is_number())
        a.lines.push_back("Level " + value_text(at(l, "level")) + " has no trim: " + value_text(at(l, "why_no_trim")) +
                          ".");
    if (a.lines.empty()) a.lines.push_back("The finest three levels' trims do not differ: nothing to extrapolate.");
  } else if (!trims.empty()) {
    const auto [lo, hi] = std::minmax_element(trims.begin(), trims.end());
    double mean = 0;
    for (double t : trims) mean += t / double(trims.size());
    a.label = "Trim angle of attack over " + study_kind_text(kind);
    a.headline = "alpha_trim = " + fixed(mean, 2) + "° (spread " + fixed(*hi - *lo, 2) + "°)";
    a.lines.push_back("The mean of the " + std::to_string(trims.size()) +
                      " runs' trims that met their criterion; spread = largest - smallest (" + fixed(*lo, 2) + "° to " +
                      fixed(*hi, 2) + "°).");
  } else {
    a.tone = status == "interrupted" ? "warn" : "bad";
    a.label = "No trim angle";
    a.headline = status == "interrupted" ? "Interrupted" : "No run met its criterion";
  }
  if (!st.contains("max_steps")) {
    if (cycles > 0) {
      a.tone = a.tone == "ok" ? "warn" : a.tone;
      a.lines.push_back(std::to_string(cycles) +
                        " run(s) ended at a limit cycle, which is not a trim and is left out above.");
    }
    if (short_or_open + failed > 0) {
      a.tone = a.tone == "ok" ? "warn" : a.tone;
      a.lines.push_back(std::to_string(short_or_open + failed) + " of " + n_runs +
                        (steady_runs ? " did not converge (" : " did not reach a trim (") + std::to_string(failed) +
                        " failed or not run); see the table.");
    }
  }
  if (at(st, "passed").is_boolean()) {  // the study's own verdict (app/study_verdict.hpp)
    const bool passed = st["passed"] == true;
    if (!passed) a.tone = "bad";
    a.lines.push_back(std::string(passed ? "Passes" : "Fails") + " its criterion: " + value_text(at(st, "criterion")) +
                      " (measured: " + value_text(at(st, "measured")) + ").");
  }
  a.lines.push_back("Study status: " + status + ". The runs' wall times add up to " + duration(wall) +
                    " (runs in parallel processes overlap).");
  return a;
}

}  // namespace

std::vector<std::string> free_variant_columns() {
  return {"variant", "case keys",   "status",  "how it ended", "alpha_trim [deg]", "minus the first [deg]",
          "steps",   "t [D/U_ref]", "wall [s]"};
}

std::vector<std::vector<std::string>> free_variant_rows(const json& st) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& v : at(st, "variants").is_array() ? st["variants"] : json::array()) {
    const std::string ended = at(v, "reason").is_string() ? value_text(v["reason"]) : value_text(at(v, "stopped_by"));
    rows.push_back({value_text(at(v, "variant")), at(v, "overrides").dump(), value_text(at(v, "status")), ended,
                    at(v, "alpha_trim_deg").is_number() ? fixed(number(v, "alpha_trim_deg"), 3) : "-",
                    at(v, "trim_minus_first_deg").is_number() ? fixed(number(v, "trim_minus_first_deg"), 3) : "-",
                    value_text(at(v, "steps")), sig(number(v, "physical_time"), 4),
                    fixed(number(v, "solve_seconds"), 0)});
  }
  return rows;
}

json report_study(const fs::path& dir, const json& st) {
  Page r(dir);
  const std::string kind = value_text(at(st, "kind"));
  r.answer(study_answer(st));
  r.heading("Runs");
  std::vector<std::vector<std::string>> rows;
  std::vector<std::pair<std::string, fs::path>> histories;
  const json runs = at(st, "runs").is_array() ? st["runs"] : json::array();
  const bool steady_runs = value_text(at(st, "trim_from")) == "static";  // a static mesh study's runs
  for (const auto& run : runs) {
    const std::string stopped = value_text(at(run, "stopped_by"));
    const std::string decided = at(run, "criterion_met") == true ? "criterion met"
                                : stopped == "limit_cycle"       ? "limit cycle (not a trim)"
                                : stopped == "max_steps"         ? "step limit"
                                                                 : stopped;
    if (steady_runs)
      rows.push_back({value_text(at(run, "run")), value_text(at(run, "level")), value_text(at(run, "cells")),
                      fixed(number(run, "alpha_deg"), 2), value_text(at(run, "status")), stopped,
                      sig(number(run, "cm"), 5), value_text(at(run, "iterations")),
                      fixed(number(run, "residual_drop_orders"), 1), fixed(number(run, "seconds"), 0)});
    else
      rows.push_back({value_text(at(run, "run")), fixed(number(run, "initial_alpha_deg"), 2),
                      value_text(at(run, "level")), value_text(at(run, "cells")), value_text(at(run, "status")),
                      decided, at(run, "criterion_met") == true ? fixed(number(run, "alpha_trim_deg"), 3) : "-",
                      fixed(number(run, "final_alpha_deg"), 3), value_text(at(run, "steps")),
                      sig(number(run, "physical_time"), 4), fixed(number(run, "wall_seconds"), 0)});
    const fs::path h = dir / value_text(at(run, "run")) / "history_motion.csv";
    if (fs::exists(h)) histories.push_back({value_text(at(run, "run")), h});
  }
  if (steady_runs)
    r.table({"run", kind == "variants" ? "variant" : "mesh level", "cells", "alpha [deg]", "status", "stopped by", "Cm",
             "iterations", "residual down [orders]", "[s]"},
            rows, 4);
  else
    r.table({"run", "initial alpha [deg]", "mesh level", "cells", "status", "stopped by", "alpha_trim [deg]",
             "alpha at the end [deg]", "steps", "t [D/U_ref]", "wall [s]"},
            rows, 4);
  if (kind == "mesh" && at(st, "levels").is_array()) {
    r.heading("Levels");
    const bool from_static = value_text(at(st, "trim_from")) == "static";
    std::vector<std::vector<std::string>> level_rows;
    for (const auto& l : st["levels"]) {
      std::string cms;
      if (from_static && at(l, "cm").is_array())
        for (size_t i = 0; i < l["cm"].size(); ++i)
          cms += (i ? ", " : "") + fixed(l["alpha_deg"][i].get<double>(), 1) + ": " + sig(l["cm"][i].get<double>(), 4);
      level_rows.push_back({value_text(at(l, "level")), value_text(at(l, "cells")),
                            fixed(number(l, "min_dihedral_deg"), 2), fixed(number(l, "shoulder_edges_along"), 1),
                            fixed(number(l, "peak_memory_mib"), 0), fixed(number(l, "solve_seconds_per_run"), 0),
                            from_static ? cms : "-",
                            at(l, "alpha_trim_deg").is_number() ? fixed(number(l, "alpha_trim_deg"), 3)
                                                                : "- (" + value_text(at(l, "why_no_trim")) + ")"});
    }
    r.table({"level", "cells", "min dihedral [deg]", "edges along the shoulder", "peak memory of a run [MiB]",
             from_static ? "solve time of an angle [s]" : "solve time [s]", "Cm at alpha [deg]", "alpha_trim [deg]"},
            level_rows);
  }
  if (kind == "variants" && at(st, "variants").is_array()) {
    r.heading("Variants");
    std::vector<std::vector<std::string>> variant_rows;
    for (const auto& v : st["variants"]) {
      std::string cms;
      if (at(v, "cm").is_array())
        for (size_t i = 0; i < v["cm"].size(); ++i)
          cms += (i ? ", " : "") + fixed(v["alpha_deg"][i].get<double>(), 1) + ": " + sig(v["cm"][i].get<double>(), 4);
      variant_rows.push_back(
          {value_text(at(v, "variant")), at(v, "overrides").dump(), cms,
           at(v, "alpha_trim_deg").is_number() ? fixed(number(v, "alpha_trim_deg"), 3)
                                               : "- (" + value_text(at(v, "why_no_trim")) + ")",
           at(v, "trim_minus_first_deg").is_number() ? fixed(number(v, "trim_minus_first_deg"), 3) : "-"});
    }
    if (value_text(at(st, "trim_from")) == "free") {  // each variant's one free run: how it ended, and its cost
      r.table(free_variant_columns(), free_variant_rows(st));
    } else {
      r.table({"variant", "case keys", "Cm at alpha [deg]", "alpha_trim [deg]", "minus the first [deg]"}, variant_rows);
    }
  }
  r.heading("Pictures");
  double mean = 0;  // of the runs that met their criterion, as in the answer
  size_t met = 0;
  for (const auto& run : runs)
    if (at(run, "criterion_met") == true && at(run, "alpha_trim_deg").is_number())
      mean += run["alpha_trim_deg"].get<double>(), ++met;
  mean = met > 0 ? mean / double(met) : NAN;
  if (!histories.empty())
    r.picture(
        "alpha_histories.png",
        "Angle-of-attack histories of the study's runs (one colour each, named in the legend), with the note's figures "
        "(cf. Fig. 4)",
        [&](const std::string& png) {
          alpha_chart(histories, st.contains("max_steps") ? NAN : mean, "mean trim", png);
        });
  // Trims against the initial angle or the mesh size: of the runs that met their criterion.
  viz::Series trims{"trim angle", {}, {}, viz::palette(0), false, true};
  for (const auto& run : runs)
    if (at(run, "criterion_met") == true && at(run, "alpha_trim_deg").is_number()) {
      if (kind == "initial_angle" && at(run, "initial_alpha_deg").is_number())
        trims.x.push_back(run["initial_alpha_deg"]), trims.y.push_back(run["alpha_trim_deg"]);
    }
  if (kind == "mesh")  // the levels' trims (a free run's, or a level's static trim)
    for (const auto& l : at(st, "levels").is_array() ? st["levels"] : json::array())
      if (at(l, "alpha_trim_deg").is_number() && number(l, "cells") > 0)
        trims.x.push_back(std::cbrt(1.0 / number(l, "cells"))), trims.y.push_back(l["alpha_trim_deg"]);
  if ((kind == "initial_angle" || kind == "mesh") && trims.x.empty())
    r.paragraph("No chart of the trim angle against the " +
                    std::string(kind == "mesh" ? "mesh size" : "initial angle") +
                    (kind == "mesh" ? ": no level has a trim." : ": no run met its criterion."),
                "subtitle");
  else if (kind == "initial_angle")
    r.picture("trim_vs_initial_angle.png", "Trim angle against the initial angle (runs that met their criterion)",
              [&](const std::string& png) {
                viz::Chart c{"Trim angle against initial angle", "initial alpha [deg]", "alpha_trim [deg]", {trims}};
                viz::render_chart(c, png);
              });
  else if (kind == "mesh")
    r.picture("trim_vs_mesh.png",
              "Trim angle against mesh size h = N^(-1/3), with the Richardson extrapolation at h = 0",
              [&](const std::string& png) {
                viz::Chart c{"Trim angle against mesh size", "h = N^(-1/3)", "alpha_trim [deg]", {trims}};
                if (at(at(st, "richardson"), "alpha_trim_extrapolated_deg").is_number())
                  c.series.push_back({"Richardson extrapolation",
                                      {0.0},
                                      {st["richardson"]["alpha_trim_extrapolated_deg"].get<double>()},
                                      viz::palette(3),
                                      false,
                                      true});
                viz::render_chart(c, png);
              });
  return r.write("freetrim study: " + value_text(at(st, "study")),
                 "study of " + study_kind_text(kind) + " (" + value_text(at(st, "file")) + "); " +
                     std::to_string(runs.size()) + " runs",
                 provenance(dir));
}

json report_sweep(const fs::path& dir, const json& sw) {
  Page r(dir);
  const json table = at(sw, "table").is_array() ? sw["table"] : json::array();
  Answer a;
  const bool converged = sw.value("all_converged", false);
  if (at(sw, "alpha_trim_deg").is_number()) {
    a.label = "Static trim angle (force-measuring method: Cm = 0)";
    a.headline = "alpha_trim = " + fixed(sw["alpha_trim_deg"].get<double>(), 2) + "°";
    a.lines.push_back("Where the steady Cm crosses zero from + to - (" + value_text(at(sw, "interpolation")) + ").");
    if (at(sw, "stable_trims_deg").is_array() && sw["stable_trims_deg"].size() > 1)
      a.lines.push_back("Other stable trims in the range: " + value_text(sw["stable_trims_deg"]) + " deg.");
  } else {
    a.tone = "warn";
    a.label = "No static trim angle";
    a.headline = "Cm does not cross zero (from + to -) in the range";
  }
  if (!converged) {
    a.tone = a.tone == "ok" ? "warn" : a.tone;
    a.lines.push_back(
        "Not every angle converged (see the table): the Cm of those angles is that of the last iteration.");
  } else {
    a.lines.push_back("Every angle converged.");
  }
  a.lines.push_back(std::to_string(table.size()) + " angles, " + value_text(at(sw, "iterations")) + " iterations in " +
                    duration(number(sw, "seconds")) + ".");
  r.answer(a);
  r.heading("What ran");
  const std::string turn = value_text(at(sw, "turn"));
  r.sections({{"Sweep",
               {{"case", value_text(at(sw, "case")), ""},
                {"what turns",
                 turn == "stream"    ? "the free stream (the note's method)"
                 : turn == "springs" ? "the body, the mesh deformed by springs"
                 : turn == "rigid"   ? "the whole mesh"
                                     : turn,
                 ""},
                {"each angle starts from", value_text(at(sw, "start")), ""},
                {"flux, order", value_text(at(sw, "flux")) + ", " + value_text(at(sw, "order")), ""},
                {"cells", value_text(at(sw, "cells")), ""}},
               ""}});
  r.heading("Angles");
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : table)
    rows.push_back({fixed(number(row, "alpha_deg"), 2), sig(number(row, "cm"), 5), sig(number(row, "ca"), 5),
                    sig(number(row, "cn"), 5), value_text(at(row, "iterations")), value_text(at(row, "stopped_by")),
                    fixed(number(row, "residual_drop_orders"), 1), fixed(number(row, "seconds"), 1)});
  r.table({"alpha [deg]", "Cm", "CA", "CN", "iterations", "stopped by", "residual drop [orders]", "wall [s]"}, rows);
  r.heading("Pictures");
  r.picture("cm_vs_alpha.png", "Static Cm against alpha (force-measuring method), trim marked",
            [&](const std::string& png) {
              auto cols = read_csv(dir / "sweep.csv");
              viz::Chart c{"Static pitching moment",
                           "alpha [deg]",
                           "Cm",
                           {{"Cm (steady)", cols["alpha_deg"], cols["cm"], viz::palette(0)}}};
              if (cols["alpha_deg"].size() == 1) c.series[0].points = true;
              if (!cols["alpha_deg"].empty()) {
                c.series.push_back(
                    viz::reference_line("Cm = 0", 0.0, cols["alpha_deg"].front(), cols["alpha_deg"].back(), {0, 0, 0}));
                if (at(sw, "alpha_trim_deg").is_number())
                  c.series.push_back({"trim " + fixed(sw["alpha_trim_deg"].get<double>(), 2) + " deg",
                                      {sw["alpha_trim_deg"].get<double>()},
                                      {0.0},
                                      viz::palette(3),
                                      false,
                                      true});
              }
              viz::render_chart(c, png);
            });
  return r.write("freetrim sweep: " + fs::path(value_text(at(sw, "case"))).stem().string(),
                 "static sweep of Cm against alpha", provenance(dir));
}

}  // namespace ft::app::report
