#pragma once
// What a study must show to pass, stated by the study itself (study.json's "criterion",
// "threshold", "measured", "passed"), so that a report only displays it. A study passes on its
// physics, not because its runs finished:
//   cases (the note's damping/inertia pairs): every run met its trim criterion and the trims
//     spread by at most kCasesSpreadDeg (the note: "the results ... are well repeated");
//   initial_angle: every run met its criterion and the trims spread by at most
//     kInitialAngleSpreadDeg (the trim is a property of the body, not of the release);
//   mesh: every run met its criterion, the finest three levels converge monotonically (not
//     oscillatory), GCI(fine) is at most kMeshGciDeg, the refinement ratio between each two
//     neighbouring levels is at least kMeshRatioMin (Celik et al. 2008: "desirable that r be
//     greater than 1.3"; the levels beyond the finest three too, or they add no information)
//     and no level's minimum dihedral angle is below kMeshMinDihedralDeg (the mesher's quality bound);
//   variants (one mesh, several discretisation choices: a table that measures the trim's
//     sensitivity and bounds none): every run converged (static) or met its trim criterion
//     (free: the ablation from the note's method) and every variant has a trim;
//   short runs (max_steps: a smoke test of the chain, no trims): none failed.
// A run stopped at a limit cycle has not met its criterion: its cycle's mean is no trim.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ft::app {

inline constexpr double kCasesSpreadDeg = 0.02;
inline constexpr double kInitialAngleSpreadDeg = 0.05;
inline constexpr double kMeshGciDeg = 0.3;
inline constexpr double kMeshRatioMin = 1.3;
inline constexpr double kMeshMinDihedralDeg = 12.0;

// The smallest refinement ratio (N_finer / N_coarser)^(1/3) between neighbouring levels by cell
// count, over the level rows that report their cells; NaN with fewer than two.
inline double smallest_neighbour_ratio(const nlohmann::ordered_json& levels) {
  std::vector<double> cells;
  for (const auto& l : levels)
    if (l.is_object() && l.contains("cells") && l["cells"].is_number()) cells.push_back(l["cells"].get<double>());
  std::sort(cells.begin(), cells.end());
  double smallest = NAN;
  for (size_t i = 1; i < cells.size(); ++i) {
    const double r = std::cbrt(cells[i] / cells[i - 1]);
    smallest = std::isnan(smallest) ? r : std::min(smallest, r);
  }
  return smallest;
}

struct StudyVerdict {
  std::string threshold;
  nlohmann::ordered_json measured;
  bool passed = false;
};

// study: the study.json fields kind, status, max_steps, runs, runs_failed, trim_spread_deg and
// richardson (app/study.cpp writes them before it asks for the verdict).
inline StudyVerdict study_verdict(const nlohmann::ordered_json& study) {
  using json = nlohmann::ordered_json;
  auto get = [&](const json& j, const char* k) { return j.is_object() && j.contains(k) ? j[k] : json(); };
  const std::string kind = study.value("kind", "");
  const bool complete = study.value("status", "") == "complete";
  StudyVerdict v;
  if (study.contains("max_steps")) {
    json finals = json::array();  // where the short runs ended: a rerun must give the same angles
    for (const auto& run : study.value("runs", json::array())) finals.push_back(get(run, "final_alpha_deg"));
    v.threshold =
        "short runs (" + get(study, "max_steps").dump() + " steps): none failed (measured: failed runs, final alphas)";
    v.measured = {get(study, "runs_failed"), finals};
    v.passed = study.value("runs_failed", 1) == 0 && study.value("status", "") != "interrupted";
    return v;
  }
  const json spread = get(study, "trim_spread_deg");
  if (kind == "cases" || kind == "initial_angle") {
    const double limit = kind == "cases" ? kCasesSpreadDeg : kInitialAngleSpreadDeg;
    v.threshold =
        "every run met its trim criterion (a limit cycle does not); trim spread <= " + json(limit).dump() + " deg";
    v.measured = spread;
    v.passed = complete && spread.is_number() && spread.get<double>() <= limit;
    return v;
  }
  if (kind == "mesh") {
    const json r = get(study, "richardson");
    double worst_dihedral = INFINITY;  // over the levels that report it
    for (const auto& l : study.value("levels", json::array()))
      if (get(l, "min_dihedral_deg").is_number())
        worst_dihedral = std::min(worst_dihedral, l["min_dihedral_deg"].get<double>());
    const double smallest_ratio = smallest_neighbour_ratio(study.value("levels", json::array()));
    v.threshold = "every run met its trim criterion; the finest three levels converge monotonically; GCI(fine) <= " +
                  json(kMeshGciDeg).dump() +
                  " deg; refinement ratios between neighbouring levels >= " + json(kMeshRatioMin).dump() +
                  "; minimum dihedral angle >= " + json(kMeshMinDihedralDeg).dump() +
                  " deg (measured: extrapolated trim, GCI(fine) [deg], oscillatory, r21, r32, minimum dihedral [deg], "
                  "smallest ratio between neighbouring levels)";
    v.measured = {get(r, "alpha_trim_extrapolated_deg"),
                  get(r, "gci_fine_deg"),
                  get(r, "oscillatory"),
                  get(r, "r21"),
                  get(r, "r32"),
                  std::isfinite(worst_dihedral) ? json(worst_dihedral) : json(),
                  std::isfinite(smallest_ratio) ? json(smallest_ratio) : json()};
    auto at_least = [&](const char* k, double lo) { return get(r, k).is_number() && get(r, k).get<double>() >= lo; };
    const json gci = get(r, "gci_fine_deg");
    v.passed = complete && r.is_object() && get(r, "oscillatory") == false && gci.is_number() &&
               gci.get<double>() <= kMeshGciDeg && at_least("r21", kMeshRatioMin) && at_least("r32", kMeshRatioMin) &&
               smallest_ratio >= kMeshRatioMin && !(worst_dihedral < kMeshMinDihedralDeg);
    return v;
  }
  if (kind == "variants") {
    json minus = json::array();
    bool every = true;
    for (const auto& row : study.value("variants", json::array())) {
      minus.push_back(get(row, "trim_minus_first_deg"));
      every = every && get(row, "alpha_trim_deg").is_number();
    }
    const bool free = study.value("trim_from", "") == "free";
    v.threshold = std::string(free ? "every variant's free run met its trim criterion"
                                   : "every run converged and every variant has a static trim") +
                  " (measured: each variant's trim minus the first's [deg]; the table bounds no difference)";
    v.measured = minus;
    v.passed = complete && every && !minus.empty();
    return v;
  }
  v.threshold = "every run met its trim criterion";
  v.measured = spread;
  v.passed = complete;
  return v;
}

}  // namespace ft::app
