// The trim solver (dynamics.mode "trim") against the force-measuring method on one mesh: note
// case 3's flow keys converged to 10 orders with the limiter live; the trim solver's angle, then
// three steady angles from the free stream (the trim solver's, and 0.25 deg either side, as a
// sweep with impulsive starts computes them) and their quadratic zero of Cm (run/static_trim.hpp).
// Passes when every solve converged (the steady angles: 10 orders, or Cm steady to 1e-9 over 500
// iterations), the two trims agree within 0.01 deg and the trim solver took at most twice the
// iterations of the steady angle at its own trim.
#include <cmath>
#include <iomanip>
#include <iostream>

#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "newtonian.hpp"
#include "run/static_trim.hpp"
#include "run/steady.hpp"
#include "run/trim_driver.hpp"
#include "run/unsteady.hpp"
#include "verification.hpp"

namespace ft::verify {

TrimSolution solve_trim(flow::Residual& residual, std::vector<flow::State>& q, const io::Case& c) {
  const meshgen::NewtonianEstimate e = meshgen::newtonian_estimate(c);
  run::TrimDriver driver(run::trim_settings(c, e.slope_per_rad));
  residual.set_free_stream_alpha(run::trim_start_deg(c, e.trim_deg));
  q.assign(size_t(residual.mesh().n_cells()), residual.config().free_stream.state());
  TrimSolution t;
  t.steady = run::solve_steady(residual, q, c, {}, &driver);
  t.alpha_deg = driver.trim_deg(residual.config().free_stream.alpha_deg, t.steady.loads.cm);
  t.slope_per_rad = driver.slope_per_rad();
  t.moves = driver.moves();
  t.converged = driver.converged() && t.steady.stopped_by == "residual";
  return t;
}

nlohmann::ordered_json trim_solver(const Options& opt) {
  const std::string level = opt.level.empty() ? "coarse" : opt.level;
  const double tol_deg = 0.01, most_cost = 2.0, offset = 0.25;
  const std::string case_path = validation_case("note_case3.json");
  auto make_case = [&](const std::string& mode, double alpha) {
    nlohmann::json j = validation_case_json("note_case3.json");
    j.merge_patch({{"name", "trim_solver"},
                   {"mesh", {{"level", level}}},
                   {"flow", {{"alpha_deg", alpha}}},
                   {"dynamics", {{"mode", mode}}},
                   // converged: 10 orders, or Cm within 1e-9 (4e-7 deg) over 500 iterations (an angle
                   // whose residual stalls short of 10 orders)
                   {"steady",
                    {{"freeze_limiter_after", 0},
                     {"residual_orders", 10},
                     {"cm_window", 500},
                     {"cm_tolerance", 1e-9},
                     {"max_iterations", opt.steps > 0 ? opt.steps : 8000}}}});
    return io::parse_case(j.dump(), case_path + " (trim solver, " + level + " capsule)");
  };
  const io::Case ct = make_case("trim", 15.0);
  const mesh::TetMesh m = mesh::TetMesh::build(meshgen::generate_mesh(ct), "capsule " + level);
  const meshgen::NewtonianEstimate e = meshgen::newtonian_estimate(ct);
  std::cout << "trim-solver: " << level << " capsule mesh (" << m.n_cells() << " cells), note case 3's flow to "
            << ct.steady.residual_orders << " orders; the modified-Newtonian estimate " << e.trim_deg.value_or(NAN)
            << " deg, slope " << e.slope_per_rad << " per rad\n"
            << std::flush;
  nlohmann::ordered_json out{{"name", "trim-solver"},
                             {"level", level},
                             {"cells", m.n_cells()},
                             {"tolerance_deg", tol_deg},
                             {"most_cost_ratio", most_cost}};

  flow::Residual residual(m, run::flow_config_from_case(ct));
  std::vector<flow::State> q;
  const TrimSolution ts = solve_trim(residual, q, ct);
  const run::SteadyResult& rt = ts.steady;
  const double trim = ts.alpha_deg;
  const bool trim_converged = ts.converged;
  std::cout << std::setprecision(10) << "  trim solver: " << trim << " deg (" << ts.moves << " angle updates, "
            << rt.iterations << " iterations, " << std::setprecision(4) << rt.seconds << " s, "
            << (trim_converged ? "converged" : "NOT converged") << ")\n"
            << std::flush;
  out["trim_solver"] = {{"alpha_trim_deg", trim},
                        {"angle_updates", ts.moves},
                        {"iterations", rt.iterations},
                        {"seconds", rt.seconds},
                        {"converged", trim_converged}};

  std::vector<double> alphas{trim - offset, trim, trim + offset}, cms;
  long iterations_at_trim = 0;
  bool sweep_converged = true;
  nlohmann::ordered_json sweep = nlohmann::ordered_json::array();
  for (const double a : alphas) {
    io::Case cf = make_case("fixed", a);
    if (a == trim)
      cf.steady.cm_window = cf.steady.max_iterations + 1;  // to 10 orders, as the trim solver: the cost's unit
    flow::Residual rf(m, run::flow_config_from_case(cf));
    std::vector<flow::State> qf(size_t(m.n_cells()), rf.config().free_stream.state());
    const run::SteadyResult r = run::solve_steady(rf, qf, cf);
    sweep_converged = sweep_converged && r.stopped_by != "max_iterations";
    if (a == trim) iterations_at_trim = r.iterations;
    cms.push_back(r.loads.cm);
    std::cout << std::setprecision(10) << "  steady at " << a << " deg: Cm " << r.loads.cm << std::setprecision(4)
              << " (" << r.iterations << " iterations, " << r.stopped_by << ", " << r.seconds << " s)\n"
              << std::flush;
    sweep.push_back({{"alpha_deg", a},
                     {"cm", r.loads.cm},
                     {"iterations", r.iterations},
                     {"stopped_by", r.stopped_by},
                     {"seconds", r.seconds}});
  }
  // Beyond the coarse mesh, the free oscillations on the same mesh for the time-to-trim table: note
  // case 3 (the note's damping, the settling band), the same stopped by the fitted oscillator
  // (cases/note_case3_fit.json), and with critical damping and that criterion
  // (cases/note_case3_critical.json). Measured, not checked.
  nlohmann::ordered_json free_runs = nlohmann::ordered_json::array();
  if (level != "coarse") {
    for (const char* name : {"note_case3.json", "note_case3_fit.json", "note_case3_critical.json"}) {
      nlohmann::json j = validation_case_json(name);
      j.merge_patch({{"mesh", {{"level", level}}}, {"dynamics", {{"checkpoint_every", 0}, {"fields_every", 0}}}});
      nlohmann::ordered_json damping;
      io::Case cf = io::parse_case(j.dump(), validation_case(name) + " (trim solver's table, " + level + " capsule)");
      cf.dynamics.damping = meshgen::damping_from_rule(cf, damping);
      mesh::TetMesh moving = m;
      flow::Residual rf(moving, run::flow_config_from_case(cf));
      std::vector<flow::State> qf(size_t(m.n_cells()), rf.config().free_stream.state());
      const run::SteadyResult rs = run::solve_steady(rf, qf, cf);
      const run::UnsteadyResult u = run::run_unsteady(rf, moving, qf, cf, nullptr);
      const bool met = u.stopped_by == "criterion";
      const double alpha = cf.dynamics.trim_criterion == TrimCriterionKind::Fit ? u.fit_trim_deg : u.band_mean_deg;
      std::cout << std::setprecision(8) << "  free run " << name << " (damping " << cf.dynamics.damping << ", "
                << word(cf.dynamics.trim_criterion) << "): " << alpha << " deg, " << std::setprecision(4)
                << rs.iterations << " steady iterations + " << u.steps << " steps (" << u.inner_iterations
                << " inner iterations), " << rs.seconds + u.wall_seconds << " s, " << u.stopped_by << "\n"
                << std::flush;
      free_runs.push_back({{"case", name},
                           {"damping", cf.dynamics.damping},
                           {"trim_criterion", word(cf.dynamics.trim_criterion)},
                           {"alpha_trim_deg", met ? nlohmann::ordered_json(alpha) : nlohmann::ordered_json()},
                           {"stopped_by", u.stopped_by},
                           {"steady_iterations", rs.iterations},
                           {"steps", u.steps},
                           {"iterations", rs.iterations + u.inner_iterations},
                           {"seconds", rs.seconds + u.wall_seconds}});
    }
  }
  out["free_runs"] = free_runs;
  const auto static_trim = run::stable_trim_of(alphas, cms);
  const double difference = static_trim ? trim - *static_trim : NAN;
  const double cost = double(rt.iterations) / double(std::max<long>(1, iterations_at_trim));
  out["sweep"] = sweep;
  out["static_trim_deg"] = static_trim ? nlohmann::ordered_json(*static_trim) : nlohmann::ordered_json();
  out["difference_deg"] = std::isnan(difference) ? nlohmann::ordered_json() : nlohmann::ordered_json(difference);
  out["cost_ratio"] = cost;
  out["criterion"] = "|trim solver - static trim of three steady angles| <= " + criterion_number(tol_deg) +
                     " deg, in at most " + criterion_number(most_cost) +
                     " steady angles' iterations (measured: difference [deg], cost)";
  out["measured"] = {out["difference_deg"], cost};
  const bool passed =
      trim_converged && sweep_converged && static_trim && std::abs(difference) <= tol_deg && cost <= most_cost;
  out["passed"] = passed;
  std::cout << std::setprecision(4) << "  static trim " << std::setprecision(10) << static_trim.value_or(NAN)
            << " deg; trim solver - static " << std::setprecision(3) << difference << " deg (|.| <= " << tol_deg
            << "); cost " << cost << " steady angles (<= " << most_cost << ")\n  " << (passed ? "PASSED" : "FAILED")
            << "\n";
  return out;
}

}  // namespace ft::verify
