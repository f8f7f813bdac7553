#include "mesh_study.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "grid_convergence.hpp"
#include "io/case_file.hpp"
#include "io/input_file.hpp"
#include "io/json_input.hpp"
#include "run/static_trim.hpp"

namespace ft::app {

namespace {
using json = nlohmann::ordered_json;

[[noreturn]] void bad(const std::string& file, const std::string& key, const std::string& what) {
  throw io::CaseError(file + ": key \"" + key + "\": " + what);
}

double number_or_nan(const json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}
}  // namespace

std::vector<MeshStudyLevel> mesh_study_levels(const std::string& path, const json& st) {
  if (!st.contains("levels") || !st["levels"].is_array() || st["levels"].size() < 3)
    bad(path, "levels",
        "at least three mesh levels are required for kind \"mesh\" (Richardson extrapolation over the "
        "finest three), each a level name (\"coarse\") or {\"name\": ..., \"mesh\": {mesh keys}}");
  if (st["levels"].size() > 20) bad(path, "levels", "at most 20 levels");
  std::vector<MeshStudyLevel> out;
  std::set<std::string> names;
  for (const auto& l : st["levels"]) {
    MeshStudyLevel level;
    if (l.is_string()) {
      level.name = l;
      level.mesh = {{"level", level.name}};
    } else if (l.is_object()) {
      for (const auto& [k, v] : l.items())
        if (k != "name" && k != "mesh")
          bad(path, "levels", "a level object holds \"name\" and \"mesh\" only, not \"" + io::cut(k) + "\"");
      if (!l.contains("name") || !l["name"].is_string())
        bad(path, "levels", "a level object needs a \"name\" (a string)");
      if (!l.contains("mesh") || !l["mesh"].is_object())
        bad(path, "levels",
            "level \"" + io::cut(l["name"].get<std::string>()) + "\" needs \"mesh\": an object of mesh keys");
      level.name = l["name"];
      level.mesh = l["mesh"];
    } else {
      bad(path, "levels", "each entry must be a level name or an object {\"name\": ..., \"mesh\": {...}}");
    }
    if (const std::string why = io::not_a_plain_name(level.name); !why.empty())
      bad(path, "levels", "a level's name must be a plain file name; \"" + io::cut(level.name) + "\" " + why);
    if (!names.insert(level.name).second) bad(path, "levels", "level \"" + io::cut(level.name) + "\" appears twice");
    out.push_back(level);
  }
  return out;
}

std::string mesh_study_trim_from(const std::string& path, const json& st) {
  const std::string from =
      st.contains("trim_from") && st["trim_from"].is_string() ? st["trim_from"].get<std::string>() : "";
  if (st.contains("trim_from") && from != "free" && from != "static")
    bad(path, "trim_from",
        "one of \"free\" (a free oscillation to trim per level) or \"static\" (steady Cm at static_angles_deg)");
  const std::string out = from.empty() ? "free" : from;
  if (out == "free" && st.contains("static_angles_deg"))
    bad(path, "static_angles_deg", "only with \"trim_from\": \"static\"");
  return out;
}

std::vector<double> mesh_study_static_angles(const std::string& path, const json& st) {
  if (!st.contains("static_angles_deg") || !st["static_angles_deg"].is_array() || st["static_angles_deg"].size() < 2 ||
      st["static_angles_deg"].size() > 20)
    bad(path, "static_angles_deg",
        "2 to 20 angles (degrees) around the trim are required with \"trim_from\": \"static\"");
  std::vector<double> a;
  for (const auto& v : st["static_angles_deg"]) {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || std::abs(v.get<double>()) > 180)
      bad(path, "static_angles_deg", "each entry must be a number of degrees in -180 .. 180");
    a.push_back(v);
  }
  std::sort(a.begin(), a.end());
  if (std::adjacent_find(a.begin(), a.end()) != a.end()) bad(path, "static_angles_deg", "the angles must differ");
  return a;
}

json mesh_study_level_rows(const std::vector<MeshStudyLevel>& levels, const json& runs, const std::string& trim_from) {
  json out = json::array();
  for (const auto& level : levels) {
    json row{{"level", level.name}, {"mesh", level.mesh}};
    std::vector<double> alpha, cm;
    bool all_met = true;
    size_t n = 0;
    json cells, quality = json::object();
    double peak_mib = 0, solve_sum = 0;
    size_t solved = 0;
    for (const auto& r : runs) {
      if (!r.is_object() || r.value("level", "") != level.name) continue;
      ++n;
      if (r.contains("cells")) cells = r["cells"];
      for (const char* k : {"min_dihedral_deg", "shoulder_edges_along"})
        if (r.contains(k)) quality[k] = r[k];
      const bool met = trim_from == "static"
                           ? r.value("status", "") == "complete" && std::isfinite(number_or_nan(r, "cm"))
                           : r.value("criterion_met", false) && std::isfinite(number_or_nan(r, "alpha_trim_deg"));
      // The level's cost: its largest run's memory, and the mean solve time of the runs that met
      // their criterion (for a static study: of one converged angle).
      if (std::isfinite(number_or_nan(r, "peak_memory_mib")))
        peak_mib = std::max(peak_mib, r["peak_memory_mib"].get<double>());
      if (met && std::isfinite(number_or_nan(r, "solve_seconds")))
        solve_sum += r["solve_seconds"].get<double>(), ++solved;
      if (trim_from == "static") {
        all_met = all_met && met;
        if (std::isfinite(number_or_nan(r, "cm"))) alpha.push_back(r["alpha_deg"]), cm.push_back(r["cm"]);
      } else {
        all_met = all_met && met;
        if (met) row["alpha_trim_deg"] = r["alpha_trim_deg"];
      }
    }
    row["cells"] = cells;
    for (const auto& [k, v] : quality.items()) row[k] = v;
    row["runs"] = n;
    if (peak_mib > 0) row["peak_memory_mib"] = peak_mib;
    if (solved > 0) row["solve_seconds_per_run"] = solve_sum / double(solved);
    if (trim_from == "static") {
      // The angles in ascending order with their Cm (a run that ended without a Cm is left out).
      std::vector<size_t> order(alpha.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return alpha[a] < alpha[b]; });
      std::vector<double> a_sorted, cm_sorted;
      for (size_t i : order) a_sorted.push_back(alpha[i]), cm_sorted.push_back(cm[i]);
      row["alpha_deg"] = a_sorted;
      row["cm"] = cm_sorted;
      if (const auto trim = run::stable_trim_of(a_sorted, cm_sorted)) row["static_trim_deg"] = *trim;
      row["converged"] = all_met && n > 0;
      // A level's trim counts only when every angle converged (a Cm of an unconverged flow is shown, not used).
      if (row["converged"] == true && row.contains("static_trim_deg")) row["alpha_trim_deg"] = row["static_trim_deg"];
      // An angle that did not converge says so first: its missing Cm may be why there is no change of sign.
      if (row["converged"] != true)
        row["why_no_trim"] = "not every angle converged (status \"complete\")";
      else if (!row.contains("static_trim_deg"))
        row["why_no_trim"] = "Cm does not change from + to - over the angles";
    } else if (!row.contains("alpha_trim_deg")) {
      row["why_no_trim"] = n == 0 ? "no run" : "its free run did not meet its trim criterion";
    }
    out.push_back(row);
  }
  return out;
}

json mesh_study_richardson(const json& level_rows) {
  std::vector<json> byn;
  for (const auto& l : level_rows) {
    if (!std::isfinite(number_or_nan(l, "alpha_trim_deg")) || !(number_or_nan(l, "cells") > 0)) return nullptr;
    byn.push_back(l);
  }
  if (byn.size() < 3) return nullptr;
  // Finest first, by cell count; Richardson on the finest three.
  std::sort(byn.begin(), byn.end(),
            [](const json& a, const json& b) { return a["cells"].get<double>() > b["cells"].get<double>(); });
  const GridConvergence g =
      grid_convergence(byn[0]["alpha_trim_deg"], byn[1]["alpha_trim_deg"], byn[2]["alpha_trim_deg"], byn[0]["cells"],
                       byn[1]["cells"], byn[2]["cells"]);
  auto finite_or_null = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  return {{"levels", {byn[0]["level"], byn[1]["level"], byn[2]["level"]}},
          {"r21", g.r21},
          {"r32", g.r32},
          {"observed_order", finite_or_null(g.observed_order)},
          {"alpha_trim_extrapolated_deg", finite_or_null(g.extrapolated)},
          {"gci_fine", finite_or_null(g.gci_fine)},
          {"gci_fine_deg", finite_or_null(g.gci_fine * std::abs(byn[0]["alpha_trim_deg"].get<double>()))},
          {"oscillatory", g.oscillatory},
          {"order_iteration_converged", g.converged},
          {"method", "Celik et al., J. Fluids Eng. 130 (2008) 078001"}};
}

}  // namespace ft::app
