#include "report.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "charts.hpp"
#include "scenes.hpp"

namespace ft::app {

namespace {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

json read_json_file(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::parse_error&) {
    return nullptr;
  }
}

// A CSV with a header line: its numeric columns by name (non-numbers become NaN).
std::map<std::string, std::vector<double>> read_csv(const fs::path& p) {
  std::map<std::string, std::vector<double>> cols;
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line)) return cols;
  std::vector<std::string> names;
  std::stringstream h(line);
  for (std::string n; std::getline(h, n, ',');) names.push_back(n);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    size_t i = 0;
    for (std::string v; std::getline(r, v, ',') && i < names.size(); ++i) {
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      cols[names[i]].push_back(end != v.c_str() ? d : NAN);
    }
  }
  return cols;
}

std::string html(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string value_text(const json& v) {
  if (v.is_null()) return "-";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) {
    std::ostringstream s;
    s << std::setprecision(6) << v.get<double>();
    return s.str();
  }
  return v.dump();
}

std::string command_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// FNV-1a 64 of a file's bytes, hex (a fingerprint of the case that ran, not a security hash).
std::string file_hash(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "-";
  uint64_t h = 1469598103934665603ull;
  for (char c; in.get(c);) h = (h ^ uint8_t(c)) * 1099511628211ull;
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

class Report {
 public:
  explicit Report(fs::path dir) : dir_(std::move(dir)) {}
  const fs::path& dir() const { return dir_; }
  void heading(const std::string& h) { body_ << "<h2>" << html(h) << "</h2>\n"; }
  void paragraph(const std::string& p) { body_ << "<p>" << html(p) << "</p>\n"; }
  void table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
             const std::vector<int>& pass_column = {}) {
    body_ << "<table><tr>";
    for (const auto& h : head) body_ << "<th>" << html(h) << "</th>";
    body_ << "</tr>\n";
    for (const auto& r : rows) {
      body_ << "<tr>";
      for (size_t i = 0; i < r.size(); ++i) {
        const bool status = !pass_column.empty() && int(i) == pass_column[0];
        const std::string cls = status ? (r[i] == "passed" || r[i] == "complete" ? " class=\"ok\"" : " class=\"bad\"") : "";
        body_ << "<td" << cls << ">" << html(r[i]) << "</td>";
      }
      body_ << "</tr>\n";
    }
    body_ << "</table>\n";
  }
  // Renders a picture (what fails is said in the report instead) and records its time.
  template <class F>
  void picture(const std::string& file, const std::string& caption, F&& render) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      render((dir_ / file).string());
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      body_ << "<figure><img src=\"" << html(file) << "\" alt=\"" << html(caption) << "\"><figcaption>"
            << html(caption) << "</figcaption></figure>\n";
      pictures_.push_back({{"file", file}, {"seconds", s}});
      std::cout << "  " << file << " (" << std::setprecision(3) << s << " s)\n" << std::setprecision(6);
    } catch (const std::exception& e) {
      std::error_code ignored;
      fs::remove(dir_ / file, ignored);  // not a stale picture of an earlier report in its place
      body_ << "<p class=\"bad\">" << html(caption) << ": not drawn (" << html(e.what()) << ")</p>\n";
      std::cout << "  " << file << ": not drawn (" << e.what() << ")\n";
    }
  }
  // A picture drawn elsewhere (a study's own report), shown by its relative path.
  void figure(const std::string& file, const std::string& caption) {
    body_ << "<figure><img src=\"" << html(file) << "\" alt=\"" << html(caption) << "\"><figcaption>" << html(caption)
          << "</figcaption></figure>\n";
  }
  void link(const std::string& href, const std::string& text) {
    body_ << "<p><a href=\"" << html(href) << "\">" << html(text) << "</a></p>\n";
  }
  json write(const std::string& title, const std::vector<std::vector<std::string>>& provenance) {
    std::ofstream out(dir_ / "index.html");
    out << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html(title) << "</title>\n<style>"
        << "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
        << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px 10px;text-align:left}"
        << "th{background:#eee}.ok{color:#1a7f37;font-weight:bold}.bad{color:#c62828;font-weight:bold}"
        << "img{max-width:100%;border:1px solid #ddd}figure{margin:1.5em 0}</style></head><body>\n<h1>"
        << html(title) << "</h1>\n"
        << body_.str() << "<h2>Provenance</h2>\n<table>";
    for (const auto& r : provenance) out << "<tr><th>" << html(r[0]) << "</th><td>" << html(r[1]) << "</td></tr>";
    out << "</table>\n</body></html>\n";
    return {{"index", (dir_ / "index.html").string()}, {"pictures", pictures_}};
  }

 private:
  fs::path dir_;
  std::ostringstream body_;
  json pictures_ = json::array();
};

constexpr double kNoteComputed = 20.40, kNoteForce = 21.70, kNoteFree = 18.75;  // capsule.md

// The angle-of-attack history of one or more runs, with the note's figures as reference lines.
void alpha_chart(const std::vector<std::pair<std::string, fs::path>>& runs, double trim, const std::string& trim_label,
                 const std::string& png) {
  viz::Chart c;
  c.title = "Angle of attack, free oscillation";
  c.x_label = "t [D / U_ref]";
  c.y_label = "alpha [deg]";
  double t_max = 0;
  size_t i = 0;
  for (const auto& [label, csv] : runs) {
    auto cols = read_csv(csv);
    if (cols["time"].empty()) continue;
    viz::Series s{label, cols["time"], cols["alpha_deg"], viz::palette(i++)};
    t_max = std::max(t_max, s.x.back());
    c.series.push_back(s);
  }
  if (c.series.empty()) throw std::runtime_error("no motion history (history_motion.csv)");
  if (std::isfinite(trim)) c.series.push_back(viz::reference_line(trim_label + " " + value_text(trim) + " deg", trim, 0, t_max, {0, 0, 0}));
  c.series.push_back(viz::reference_line("note: computed 20.40 deg", kNoteComputed, 0, t_max, {120, 120, 120}));
  c.series.push_back(viz::reference_line("note: force measurement 21.70 deg", kNoteForce, 0, t_max, {200, 80, 80}));
  c.series.push_back(viz::reference_line("note: free oscillation 18.75 deg", kNoteFree, 0, t_max, {80, 80, 200}));
  viz::render_chart(c, png);
}

std::vector<std::vector<std::string>> provenance(const fs::path& dir, const json& summary) {
  utsname u{};
  uname(&u);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  std::string commit = command_output("git -C \"" + std::string(FREETRIM_SOURCE_DIR) + "\" rev-parse --short HEAD 2>/dev/null");
  if (!commit.empty() && !command_output("git -C \"" + std::string(FREETRIM_SOURCE_DIR) + "\" status --porcelain --untracked-files=no 2>/dev/null").empty())
    commit += " (with local changes)";
  std::vector<std::vector<std::string>> p{
      {"folder", fs::absolute(dir).string()},
      {"commit", commit.empty() ? "unknown" : commit},
      {"machine", std::string(u.nodename) + ", " + u.sysname + " " + u.release + " " + u.machine},
      {"report date", date}};
  if (fs::exists(dir / "case.json")) p.push_back({"case.json FNV-1a 64", file_hash(dir / "case.json")});
  if (summary.is_object() && summary.contains("wall_seconds")) p.push_back({"wall seconds", value_text(summary["wall_seconds"])});
  return p;
}

json report_run(const fs::path& dir, const json& s) {
  Report r(dir);
  const std::string status = s.value("status", "unknown");
  r.heading("Summary");
  std::vector<std::vector<std::string>> rows{{"status", status}};
  if (s.contains("reason")) rows.push_back({"reason", value_text(s["reason"])});
  for (const char* k : {"alpha_trim_deg", "criterion_met", "steps", "physical_time", "wall_seconds", "cells", "reference_velocity"})
    if (s.contains(k)) rows.push_back({k, value_text(s[k])});
  if (s.contains("motion"))
    for (const char* k : {"trim_criterion", "alpha_band_mean_deg", "alpha_band_deg", "band_time", "final_alpha_deg"})
      if (s["motion"].contains(k)) rows.push_back({std::string("motion ") + k, value_text(s["motion"][k])});
  if (s.contains("steady"))
    for (const char* k : {"alpha_deg", "iterations", "stopped_by", "cm", "ca", "cn", "seconds", "start_from"})
      if (s["steady"].contains(k)) rows.push_back({std::string("steady ") + k, value_text(s["steady"][k])});
  r.table({"quantity", "value"}, rows, {});
  if (status != "complete")
    r.paragraph("This run is " + status + (s.contains("reason") ? ": " + value_text(s["reason"]) : "") +
                ". The pictures below show what it wrote.");
  r.heading("Pictures");
  const std::string motion = s.contains("motion") ? value_text(s["motion"]["mode"]) : "fixed";
  if (fs::exists(dir / "mesh.vtu"))
    r.picture("surface_grid.png", "Body surface grid (cf. the note's Fig. 2)",
              [&](const std::string& png) { viz::render_surface_grid((dir / "mesh.vtu").string(), "Surface grid", png); });
  const double alpha0 = s.contains("steady") ? s["steady"].value("alpha_deg", NAN) : NAN;
  const fs::path initial = fs::exists(dir / "fields_0.vtu") ? dir / "fields_0.vtu" : dir / "fields.vtu";
  if (fs::exists(initial))
    r.picture("cp_initial.png", "Pressure coefficient on the body and the symmetry plane at the initial angle (cf. Fig. 3)",
              [&](const std::string& png) {
                viz::render_pressure(initial.string(), "Cp, alpha = " + value_text(alpha0) + " deg (initial)", png, -0.2, 1.9);
              });
  if (motion != "fixed" && fs::exists(dir / "fields.vtu"))
    r.picture("cp_final.png", "Pressure coefficient at the end of the run (at trim if the criterion was met)",
              [&](const std::string& png) {
                viz::render_pressure((dir / "fields.vtu").string(),
                                     "Cp, alpha = " + value_text(s.contains("motion") ? s["motion"]["final_alpha_deg"] : json()) +
                                         " deg (end)", png, -0.2, 1.9);
              });
  if (fs::exists(dir / "history_motion.csv")) {
    const double trim = s.contains("alpha_trim_deg") && s["alpha_trim_deg"].is_number() ? s["alpha_trim_deg"].get<double>() : NAN;
    r.picture("alpha_history.png", "Angle of attack against time, with the note's figures (cf. Fig. 4)",
              [&](const std::string& png) {
                alpha_chart({{fs::path(s.value("case", "run")).stem().string(), dir / "history_motion.csv"}}, trim, "computed trim", png);
              });
    r.picture("cm_history.png", "Pitching-moment coefficient against time", [&](const std::string& png) {
      auto cols = read_csv(dir / "history_motion.csv");
      viz::Chart c{"Pitching moment about the centre of gravity", "t [D / U_ref]", "Cm", {{"Cm", cols["time"], cols["cm"]}}};
      viz::render_chart(c, png);
    });
  }
  if (fs::exists(dir / "history.csv"))
    r.picture("steady_residual.png", "Steady start: density residual against iteration", [&](const std::string& png) {
      auto cols = read_csv(dir / "history.csv");
      viz::Chart c{"Steady start: convergence", "iteration", "density residual (L2)", {{"residual", cols["iteration"], cols["residual_rho"]}}};
      c.log_y = true;
      viz::render_chart(c, png);
    });
  return r.write("freetrim run: " + s.value("case", dir.filename().string()), provenance(dir, s));
}

json report_study(const fs::path& dir, const json& st) {
  Report r(dir);
  const std::string kind = st.value("kind", "");
  r.heading("Runs");
  std::vector<std::vector<std::string>> rows;
  std::vector<std::pair<std::string, fs::path>> histories;
  for (const auto& run : st["runs"]) {
    rows.push_back({value_text(run["run"]), run.contains("initial_alpha_deg") ? value_text(run["initial_alpha_deg"]) : "-",
                    run.contains("level") ? value_text(run["level"]) : "-", run.contains("cells") ? value_text(run["cells"]) : "-",
                    value_text(run.value("status", json("-"))), run.contains("alpha_trim_deg") ? value_text(run["alpha_trim_deg"]) : "-",
                    run.contains("steps") ? value_text(run["steps"]) : "-", run.contains("physical_time") ? value_text(run["physical_time"]) : "-",
                    run.contains("wall_seconds") ? value_text(run["wall_seconds"]) : "-"});
    const fs::path h = dir / value_text(run["run"]) / "history_motion.csv";
    if (fs::exists(h)) histories.push_back({value_text(run["run"]), h});
  }
  r.table({"run", "initial alpha [deg]", "level", "cells", "status", "alpha_trim [deg]", "steps", "t [D/U]", "wall [s]"}, rows, {4});
  std::vector<std::vector<std::string>> sum{{"status", value_text(st["status"])}};
  for (const char* k : {"trim_mean_deg", "trim_spread_deg"})
    if (st.contains(k)) sum.push_back({k, value_text(st[k])});
  if (st.contains("richardson"))
    for (const auto& [k, v] : st["richardson"].items()) sum.push_back({"Richardson " + k, value_text(v)});
  r.table({"quantity", "value"}, sum, {});
  r.heading("Pictures");
  const double mean = st.contains("trim_mean_deg") ? st["trim_mean_deg"].get<double>() : NAN;
  if (!histories.empty())
    r.picture("alpha_histories.png", "Angle-of-attack histories of the study's runs, with the note's figures (cf. Fig. 4)",
              [&](const std::string& png) { alpha_chart(histories, mean, "mean of the runs' trims", png); });
  if (kind == "initial_angle")
    r.picture("trim_vs_initial_angle.png", "Trim angle against the initial angle", [&](const std::string& png) {
      viz::Series s{"trim angle", {}, {}, viz::palette(0), false, true};
      for (const auto& run : st["runs"])
        if (run.contains("alpha_trim_deg") && run["alpha_trim_deg"].is_number())
          s.x.push_back(run["initial_alpha_deg"]), s.y.push_back(run["alpha_trim_deg"]);
      if (s.x.empty()) throw std::runtime_error("no run met the trim criterion");
      viz::Chart c{"Trim angle against initial angle", "initial alpha [deg]", "alpha_trim [deg]", {s}};
      viz::render_chart(c, png);
    });
  if (kind == "mesh")
    r.picture("trim_vs_mesh.png", "Trim angle against mesh size h = N^(-1/3), with the Richardson extrapolation at h = 0",
              [&](const std::string& png) {
                viz::Series s{"trim angle", {}, {}, viz::palette(0), false, true};
                for (const auto& run : st["runs"])
                  if (run.contains("alpha_trim_deg") && run["alpha_trim_deg"].is_number())
                    s.x.push_back(std::cbrt(1.0 / run["cells"].get<double>())), s.y.push_back(run["alpha_trim_deg"]);
                if (s.x.empty()) throw std::runtime_error("no run met the trim criterion");
                viz::Chart c{"Trim angle against mesh size", "h = N^(-1/3)", "alpha_trim [deg]", {s}};
                if (st.contains("richardson") && st["richardson"]["alpha_trim_extrapolated_deg"].is_number())
                  c.series.push_back({"Richardson extrapolation", {0.0}, {st["richardson"]["alpha_trim_extrapolated_deg"].get<double>()}, viz::palette(3), false, true});
                viz::render_chart(c, png);
              });
  return r.write("freetrim study: " + value_text(st["study"]), provenance(dir, st));
}

json report_sweep(const fs::path& dir, const json& sw) {
  Report r(dir);
  r.heading("Summary");
  std::vector<std::vector<std::string>> rows;
  for (const char* k : {"case", "cells", "flux", "order", "start", "alpha_trim_deg", "all_converged"})
    if (sw.contains(k)) rows.push_back({k, value_text(sw[k])});
  r.table({"quantity", "value"}, rows, {});
  r.heading("Pictures");
  r.picture("cm_vs_alpha.png", "Static Cm against alpha (force-measuring method), trim marked", [&](const std::string& png) {
    auto cols = read_csv(dir / "sweep.csv");
    viz::Chart c{"Static pitching moment", "alpha [deg]", "Cm", {{"Cm (steady)", cols["alpha_deg"], cols["cm"], viz::palette(0)}}};
    if (!cols["alpha_deg"].empty()) {
      c.series.push_back(viz::reference_line("Cm = 0", 0.0, cols["alpha_deg"].front(), cols["alpha_deg"].back(), {0, 0, 0}));
      if (sw.contains("alpha_trim_deg") && sw["alpha_trim_deg"].is_number())
        c.series.push_back({"trim " + value_text(sw["alpha_trim_deg"]) + " deg", {sw["alpha_trim_deg"].get<double>()}, {0.0}, viz::palette(3), false, true});
    }
    viz::render_chart(c, png);
  });
  return r.write("freetrim sweep: " + value_text(sw.value("case", json("sweep"))), provenance(dir, sw));
}

// j[k] if j has it, else null (a const json's operator[] on a missing key is undefined).
json at(const json& j, const char* k) { return j.is_object() && j.contains(k) ? j[k] : json(); }

std::vector<double> numbers(const json& a) {
  std::vector<double> v;
  if (a.is_array())
    for (const auto& e : a) v.push_back(e.is_number() ? e.get<double>() : NAN);
  return v;
}

// One row of the checks table: what a verification program's JSON result claims and measured.
json check_of(const std::string& log, const json& j) {
  const std::string n = at(j, "name").is_string() ? j["name"].get<std::string>() : log;
  const bool passed = at(j, "passed") == true;
  json c{{"name", n}, {"passed", passed}};
  auto set = [&](const std::string& threshold, const json& measured) {
    c["threshold"] = threshold;
    c["measured"] = measured;
  };
  if (n == "mms") set("L2 density order >= 1.8 (second order)", at(j, "observed_order_l2_density"));
  else if (n == "cone15" || n == "cone20")
    set("station error <= " + value_text(json(100 * j.value("threshold", 0.02))) + " %" +
            (j.value("levels", json::array()).size() > 1 ? " on the finest mesh, decreasing" : " (one level)"),
        at(j, "rel_error"));
  else if (n == "sphere") set("stand-off within 5 % of Billig", at(j, "rel_error"));
  else if (n == "freestream-fixed") set("max relative deviation < 1e-13", at(j, "max_rel_deviation"));
  else if (n == "freestream-moving") set("<= 1e-12; GCL off >= 1e-6", {at(j, "max_rel_deviation"), at(j, "max_rel_deviation_gcl_off")});
  else if (n == "gcl") set("GCL residual <= 1e-13", at(j, "max_gcl_residual"));
  else if (n == "deformation-limit") {
    json first = json::object();
    const json models = j.value("models", json::object());  // (items() of a temporary would dangle)
    for (const auto& [model, v] : models.items()) first[model] = at(v, "first_invalid_angle_deg");
    set("the note's model valid to >= 25 deg (first invalid angle per model)", first);
  } else if (n == "temporal-order") set("observed order >= 1.9", at(j, "observed_order"));
  else if (n == "consistency") set("free - static <= 0.1 deg, free - rigid <= 0.05 deg", {at(j, "free_minus_static_deg"), at(j, "free_minus_rigid_deg")});
  else if (j.contains("study")) {
    const bool quick = j.contains("max_steps");  // short runs: they end at the step limit, not at trim
    const bool failed_none = j.value("runs_failed", 1) == 0 && at(j, "status") != "interrupted";
    if (quick) {
      c["passed"] = failed_none;
      json finals = json::array();  // where the short runs ended: a rerun must give the same angles
      for (const auto& run : j.value("runs", json::array())) finals.push_back(at(run, "final_alpha_deg"));
      set("short runs (" + value_text(j["max_steps"]) + " steps): none failed (measured: failed runs, final alphas)",
          {at(j, "runs_failed"), finals});
    } else if (at(j, "kind") == "cases") {
      c["passed"] = at(j, "status") == "complete" && j.value("trim_spread_deg", 1e9) <= 0.05;
      set("every run met the criterion; trim spread <= 0.05 deg", at(j, "trim_spread_deg"));
    } else {
      c["passed"] = at(j, "status") == "complete";
      set("every run met the criterion", j.contains("richardson") ? at(j["richardson"], "alpha_trim_extrapolated_deg") : at(j, "trim_spread_deg"));
    }
  } else if (j.contains("table")) {  // a sweep
    c["passed"] = j.value("all_converged", false);
    if (at(j, "alpha_trim_deg").is_number() || !j["table"].is_array()) {
      set("every angle converged", at(j, "alpha_trim_deg"));
    } else {  // no sign change (e.g. one angle): the angles' Cm
      json cms = json::array();
      for (const auto& row : j["table"]) cms.push_back(at(row, "cm"));
      set("every angle converged (measured: Cm)", cms);
    }
  } else set("-", json());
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
      t.push_back({"free oscillation (" + log + ", mean, " + (runs.empty() ? "-" : value_text(at(runs[0], "cells"))) + " cells)",
                   j["trim_mean_deg"].get<double>()});
    }
  return t;
}

// The sub-folders that hold a report of their own (studies, sweeps), by name.
std::vector<std::string> sub_reports(const fs::path& dir) {
  std::vector<std::string> subs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / "index.html")) subs.push_back(e.path().filename().string());
  std::sort(subs.begin(), subs.end());
  return subs;
}

void verify_pictures(Report& r, const std::vector<std::string>& subs, const std::map<std::string, json>& results) {
  auto has = [&](const char* k) { return results.count(k) > 0; };
  if (has("mms"))
    r.picture("mms_order.png", "Manufactured solution: L2 density error against mesh size (log-log), observed orders in the legend",
              [&](const std::string& png) {
                viz::Chart c{"Manufactured solution: error against mesh size", "h", "L2 error of density", {}};
                c.log_x = c.log_y = true;
                size_t i = 0;
                for (const auto& [k, v] : results.at("mms").items()) {
                  if (!v.is_object() || !v.contains("levels")) continue;
                  viz::Series s{k + " (order " + value_text(v["observed_order_l2_density"]) + ")", {}, {}, viz::palette(i++)};
                  for (const auto& l : v["levels"]) s.x.push_back(l["h"]), s.y.push_back(l["l2_rho"]);
                  c.series.push_back(s);
                }
                viz::render_chart(c, png);
              });
  for (const char* cone : {"cone15", "cone20"}) {
    if (!has(cone)) continue;
    const json& j = results.at(cone);
    r.picture(std::string(cone) + "_profile.png",
              std::string("Sharp cone ") + (std::string(cone) == "cone15" ? "15" : "20") +
                  " deg, Mach 4: surface Cp against x (azimuthal averages over bands of 0.05 L) on each mesh, and Taylor-Maccoll",
              [&](const std::string& png) {
                viz::Chart c{std::string("Cone ") + cone + ": surface pressure against Taylor-Maccoll", "x / L", "Cp", {}};
                size_t i = 0;
                for (const auto& l : j.value("levels", json::array())) {
                  viz::Series s{value_text(l["level"]) + " (" + value_text(l["cells"]) + " cells, error " +
                                    value_text(json(100 * l["rel_error"].get<double>())) + " %)", {}, {}, viz::palette(i++)};
                  for (const auto& p : l["cp_profile"]) s.x.push_back(p["x"]), s.y.push_back(p["cp"]);
                  c.series.push_back(s);
                }
                c.series.push_back(viz::reference_line("Taylor-Maccoll " + value_text(j["cp_exact"]), j["cp_exact"].get<double>(), 0.3, 0.8, {0, 0, 0}));
                viz::render_chart(c, png);
              });
  }
  if (has("freestream_moving"))
    for (const std::string scheme : {"explicit", "dual time (BDF2)"}) {
      r.picture(std::string("freestream_moving_") + (scheme == "explicit" ? "explicit" : "dual") + ".png",
                "Free stream on moving meshes, " + scheme + ": largest relative deviation against step (explicit-step lengths), "
                "GCL on (solid) and off (dashed); exact zeros drawn at 1e-17",
                [&](const std::string& png) {
                  viz::Chart c{"Free-stream preservation, " + scheme, "step", "max relative deviation", {}};
                  c.log_y = true;
                  size_t i = 0;
                  for (const auto& row : results.at("freestream_moving").value("motions", json::array())) {
                    if (row.value("scheme", "") != scheme) continue;
                    auto floor = [](std::vector<double> v) {
                      for (double& d : v) d = std::max(d, 1e-17);
                      return v;
                    };
                    const auto steps = numbers(at(row, "history_step"));
                    const auto color = viz::palette(i++);
                    c.series.push_back({value_text(row["motion"]) + ", GCL", steps, floor(numbers(at(row, "history_deviation"))), color});
                    if (row.contains("history_deviation_gcl_off"))
                      c.series.push_back({value_text(row["motion"]) + ", GCL off", steps,
                                          floor(numbers(row["history_deviation_gcl_off"])), color, true});
                  }
                  c.series.push_back(viz::reference_line("threshold 1e-12", 1e-12, 0, results.at("freestream_moving").value("steps", 1.0), {0, 0, 0}));
                  viz::render_chart(c, png);
                });
    }
  if (has("deformation_limit"))
    r.picture("mesh_quality.png", "Smallest dihedral angle against body rotation for each spring model", [&](const std::string& png) {
      viz::Chart c{"Mesh quality under deformation", "body rotation [deg]", "min dihedral angle [deg]", {}};
      size_t i = 0;
      for (const auto& [model, v] : results.at("deformation_limit")["models"].items()) {
        viz::Series s{model, {}, {}, viz::palette(i++)};
        for (const auto& row : v["table"]) s.x.push_back(row["angle_deg"]), s.y.push_back(row["min_dihedral_deg"]);
        c.series.push_back(s);
      }
      viz::render_chart(c, png);
    });
  // Cm against alpha from every sweep here, with the free-oscillation trims marked on Cm = 0.
  std::vector<viz::Series> sweeps;
  for (const auto& [log, j] : results)
    if (j.contains("table") && j["table"].is_array()) {
      viz::Series s{"static sweep (" + log + ", " + value_text(at(j, "cells")) + " cells)", {}, {}, viz::palette(sweeps.size())};
      for (const auto& row : j["table"])
        if (at(row, "cm").is_number()) s.x.push_back(row["alpha_deg"]), s.y.push_back(row["cm"]);
      sweeps.push_back(s);
    }
  if (has("consistency") && at(results.at("consistency"), "sweep").is_object()) {
    const json& sw = results.at("consistency")["sweep"];
    sweeps.push_back({"static, consistency (" + value_text(results.at("consistency")["cells"]) + " cells)",
                      numbers(sw["alpha_deg"]), numbers(sw["cm"]), viz::palette(sweeps.size()), false, true});
  }
  if (!sweeps.empty())
    r.picture("cm_vs_alpha.png", "Static Cm against alpha (force-measuring method) with the free-oscillation trims marked on Cm = 0",
              [&](const std::string& png) {
                viz::Chart c{"Pitching moment against angle of attack", "alpha [deg]", "Cm", sweeps};
                double lo = 1e300, hi = -1e300;
                for (const auto& s : sweeps)
                  for (double a : s.x) lo = std::min(lo, a), hi = std::max(hi, a);
                c.series.push_back(viz::reference_line("Cm = 0", 0.0, lo, hi, {0, 0, 0}));
                size_t i = 5;
                for (const auto& [label, a] : free_trims(results))
                  c.series.push_back({label + " " + value_text(json(a)) + " deg", {a}, {0.0}, viz::palette(i++), false, true});
                viz::render_chart(c, png);
              });
  // The studies' own reports hold their pictures; the main ones are shown here too (a sweep's Cm
  // against alpha is in the chart above).
  for (const auto& sub : subs)
    for (const char* png : {"alpha_histories.png", "trim_vs_initial_angle.png", "trim_vs_mesh.png"})
      if (fs::exists(r.dir() / sub / png)) r.figure(sub + "/" + png, sub + ": " + png);
}

// A verification folder: the last line of each *.log is a program's JSON result.
json report_verify(const fs::path& dir) {
  Report r(dir);
  json checks = json::array(), benchmarks = json::array();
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
      checks.push_back({{"name", name}, {"passed", false}, {"threshold", "a result"}, {"measured", "no result (see " + name + ".log)"}});
      continue;
    }
    results[name] = j;
    if (at(j, "name") == "bench")  // a timing: measured, not checked, and not the same on a rerun
      benchmarks.push_back({{"name", "bench"}, {"targets", "<= 400 ns/cell/stage on 1 thread, speed-up >= 1.7, <= 2 KB/cell"},
                            {"ns_per_cell_stage_1t", at(j, "ns_per_cell_stage_1t")},
                            {"ns_per_cell_stage_2t", at(j, "ns_per_cell_stage_2t")}, {"bytes_per_cell", at(j, "bytes_per_cell")}});
    else
      checks.push_back(check_of(name, j));
  }
  size_t failed = 0;
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : checks) {
    failed += !c["passed"].get<bool>();
    rows.push_back({value_text(c["name"]), c["passed"].get<bool>() ? "passed" : "FAILED", value_text(c.value("threshold", json("-"))),
                    value_text(c["measured"])});
  }
  const json profile = read_json_file(dir / "profile.json");  // written by verify/run_all.sh
  r.heading("Checks");
  if (profile.is_object())
    r.paragraph("Profile: " + value_text(at(profile, "profile")) + ". " + value_text(at(profile, "description")));
  r.paragraph(std::to_string(checks.size() - failed) + " of " + std::to_string(checks.size()) + " checks passed.");
  r.table({"check", "result", "threshold", "measured"}, rows, {1});
  if (!benchmarks.empty()) {
    r.heading("Benchmarks (timings: measured, not checked)");
    std::vector<std::vector<std::string>> b;
    for (const auto& x : benchmarks)
      b.push_back({value_text(x["ns_per_cell_stage_1t"]), value_text(x["ns_per_cell_stage_2t"]), value_text(x["bytes_per_cell"]), value_text(x["targets"])});
    r.table({"ns/cell/stage, 1 thread", "ns/cell/stage, 2 threads", "bytes/cell", "targets"}, b, {});
  }
  if (profile.is_object() && profile.contains("steps")) {
    r.heading("Wall time of each step");
    std::vector<std::vector<std::string>> t;
    for (const auto& s : profile["steps"]) t.push_back({value_text(at(s, "name")), value_text(at(s, "seconds")), value_text(at(s, "exit"))});
    r.table({"step", "seconds", "exit status"}, t, {});
  }
  const std::vector<std::string> subs = sub_reports(dir);
  if (!subs.empty()) {
    r.heading("Reports of the studies and sweeps");
    for (const auto& s : subs) r.link(s + "/index.html", s);
  }
  r.heading("Pictures");
  verify_pictures(r, subs, results);
  std::ofstream(dir / "summary.json") << json{{"checks", checks}, {"checks_failed", failed}, {"benchmarks", benchmarks}}.dump(2) << "\n";
  json out = r.write("freetrim verification", provenance(dir, json()));
  out["checks"] = checks.size();
  out["checks_failed"] = failed;
  return out;
}
}  // namespace

json write_report(const std::string& dir_name) {
  const fs::path dir(dir_name);
  if (!fs::is_directory(dir)) throw std::runtime_error("report: " + dir_name + " is not a folder");
  std::cout << "report of " << dir_name << ":\n";
  const auto t0 = std::chrono::steady_clock::now();
  json out;
  if (const json st = read_json_file(dir / "study.json"); st.is_object())
    out = report_study(dir, st);
  else if (const json sw = read_json_file(dir / "sweep_summary.json"); sw.is_object())
    out = report_sweep(dir, sw);
  else if (const json s = read_json_file(dir / "summary.json"); s.is_object() && s.contains("status") && !s.contains("checks"))
    out = report_run(dir, s);
  else {
    bool logs = false;
    for (const auto& e : fs::directory_iterator(dir)) logs = logs || e.path().extension() == ".log";
    if (!logs) throw std::runtime_error("report: " + dir_name + " holds no run, sweep, study or verification output");
    out = report_verify(dir);
  }
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "  wrote " << out["index"].get<std::string>() << " (" << out["seconds"].get<double>() << " s)\n";
  return out;
}

}  // namespace ft::app
