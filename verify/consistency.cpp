// Consistency of the trim angle between the ways of getting it, on one mesh (medium by default):
//   free oscillation with the spring-deformed mesh (the method: the note's case 3),
//   free oscillation with the whole mesh turning rigidly (no deformation: the reference),
//   the force-measuring method: steady Cm at the free run's trim rounded to the degree and one
//     degree either side of it, the zero of Cm by linear interpolation between the bracketing pair.
// Required: free (springs) within 0.01 deg of the static trim and of the rigid mode, and the free
// run's end state, reconverged as a steady problem on its final mesh at rest, with |Cm| <= 1e-6
// (the run rests in a steady flow, at its trim), and the same flow at that angle from the end state
// and from the free stream (Cm within 1e-8: one discrete answer, not a second stationary flow the
// run's path led to). The free runs are the note case 3's, read from cases/note_case3.json (Venkatakrishnan's
// limiter cell by cell, the density fade, LU-SGS pseudo-time iterations, dt 0.2, the springs with
// a rigid core of 1 D about the centre of gravity, the settling band: alpha within 0.1 deg over 20
// time units, the trim angle its mean there; eq. 13 stops runs mid-swing), with the level, the
// mesh motion and max_steps 1000 set here. Without the core the springs shear the cells near the
// body, and that alone moves the steady Cm (`freetrim sweep --turn springs` measures it; see
// docs/findings). (The five note cases'
// agreement is the five-case study's spread.)
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "motion/rigid_motion.hpp"
#include "run/static_trim.hpp"
#include "run/steady.hpp"
#include "run/unsteady.hpp"
#include "verification.hpp"

namespace ft::verify {

namespace {
// Steady iterations for reconverging a free run's end state, and the band of Cm that ends them
// (tighter than the Cm differences the check compares).
constexpr long kReconvergeIterations = 3000;
constexpr double kReconvergeCmBand = 1e-10;

// Is the flow a free run rests in the steady flow at its final angle, and the one a static
// solution from the free stream finds there? Three steady solves at the final angle alpha_end,
// the limiter live in each (as in the run's pseudo-time iterations):
//   on the run's final mesh at rest (the stream at alpha_0), from the end state;
//   on the unturned mesh with the stream turned to alpha_end, from the end state turned into its
//     frame (what a sweep would find from that start);
//   the same from the free stream (what a sweep finds).
nlohmann::ordered_json end_state(const io::Case& run_case, const mesh::TetMesh& m0, const mesh::TetMesh& m_end,
                                 const std::vector<flow::State>& q_end, double alpha_end) {
  io::Case c = run_case;
  c.dynamics.mode = BodyMotion::Fixed;
  c.steady.freeze_limiter_after = 0;
  c.steady.max_iterations = kReconvergeIterations;
  c.steady.residual_orders = 12;
  c.steady.cm_tolerance = kReconvergeCmBand;
  const double theta = (alpha_end - run_case.flow.alpha_deg) * M_PI / 180.0;
  nlohmann::ordered_json out{{"alpha_deg", alpha_end}};
  std::vector<flow::State> q_solved;  // the last solve's state
  auto solve = [&](const std::string& key, const std::string& what, const mesh::TetMesh& m, const io::Case& cs,
                   std::vector<flow::State> q, double turn) {
    flow::Residual residual(m, run::flow_config_from_case(cs));
    residual.set_body_rotation(motion::pitch_rotation(turn));
    const run::SteadyResult r = run::solve_steady(residual, q, cs);
    const double r_start = r.history.empty() ? NAN : r.history.front().residual_rho;
    const double r_end = r.history.empty() ? NAN : r.history.back().residual_rho;
    out[key] = {{"cm", r.loads.cm},
                {"iterations", r.iterations},
                {"residual_start", r_start},
                {"residual_end", r_end},
                {"stopped_by", r.stopped_by}};
    std::cout << "  " << what << ": Cm " << std::setprecision(10) << r.loads.cm << std::setprecision(4) << " after "
              << r.iterations << " iterations (" << r.stopped_by << "), density residual " << r_start << " -> " << r_end
              << std::setprecision(6) << "\n"
              << std::flush;
    q_solved = std::move(q);
    return r.loads.cm;
  };
  io::Case reconverge = c;
  reconverge.steady.first_order_iterations = 0;
  out["cm"] = solve("final_mesh", "the end state reconverged on the run's final mesh", m_end, reconverge, q_end, theta);
  io::Case turned = reconverge;
  turned.flow.alpha_deg = alpha_end;
  std::vector<flow::State> q_turned = q_end;
  motion::turn_momentum(q_turned, motion::pitch_rotation(theta).transpose());
  const double cm_unturned =
      solve("unturned_mesh", "the end state on the unturned mesh, the stream turned", m0, turned, q_turned, 0.0);
  const std::vector<flow::State> q_from_end = q_solved;
  io::Case impulsive = c;
  impulsive.flow.alpha_deg = alpha_end;
  const flow::State q_inf = flow::Residual(m0, run::flow_config_from_case(impulsive)).config().free_stream.state();
  const double cm_static = solve("from_free_stream", "the same angle from the free stream", m0, impulsive,
                                 std::vector<flow::State>(size_t(m0.n_cells()), q_inf), 0.0);
  out["cm_from_end_state_minus_from_free_stream"] = cm_unturned - cm_static;
  // Where the two flows on the unturned mesh differ most: the pressure, relative to its largest.
  const PressureDifference d = largest_pressure_difference(flow::Gas{c.flow.gamma}, q_solved, q_from_end);
  const mesh::Index worst = d.cell;
  const auto& x = m0.cell_centroid[worst];
  out["pressure_difference"] = d.relative;
  out["pressure_difference_cell"] = {{"cell", worst}, {"x", {x.x(), x.y(), x.z()}}};
  std::cout << "  the two flows at " << alpha_end << " deg differ most in cell " << worst << " at (" << x.x() << ", "
            << x.y() << ", " << x.z() << "): pressure by " << d.relative << " of its largest value\n";
  return out;
}
}  // namespace

nlohmann::ordered_json consistency(const Options& opt) {
  const std::string level = opt.level.empty() ? "medium" : opt.level;
  const double tol_static = 0.01, tol_rigid = 0.01, tol_end_cm = 1e-6, tol_unique_cm = 1e-8;
  // The note's case 3 as the case file has it (one place for its settings), on this level, with
  // the motion named and no output.
  const std::string case_path = validation_case("note_case3.json");
  const nlohmann::json note_case3 = note_case3_json(opt);
  auto make_case = [&](const std::string& motion) {
    nlohmann::json j = note_case3;
    j.merge_patch(
        {{"name", "consistency_" + motion},
         {"mesh", {{"level", level}}},
         {"dynamics", {{"mesh_motion", motion}, {"checkpoint_every", 0}, {"fields_every", 0}, {"max_steps", 1000}}}});
    return io::parse_case(j.dump(), case_path + " (consistency, " + level + " capsule, " + motion + ")");
  };
  const io::Case c = make_case("springs");
  const mesh::TetMesh m0 = mesh::TetMesh::build(meshgen::generate_mesh(c), "capsule " + level);
  std::cout << "consistency: " << level << " capsule mesh (" << m0.n_cells()
            << " cells), note case 3 from 15 deg (flux " << c.flow.flux << "), "
            << "settling band 0.1 deg over 20 D/U\n";
  std::vector<flow::State> q_start;
  nlohmann::ordered_json out{
      {"name", "consistency"}, {"level", level}, {"cells", m0.n_cells()}, {"flux", std::string(word(c.flow.flux))}};
  double trim[2] = {NAN, NAN}, springs_final_alpha = NAN;
  nlohmann::ordered_json reconverged;
  bool met_all = true;
  int k = 0;
  for (const std::string motion : {"springs", "rigid"}) {
    const io::Case cm = make_case(motion);
    mesh::TetMesh m = m0;
    flow::Residual residual(m, run::flow_config_from_case(cm));
    std::vector<flow::State> q;
    if (q_start.empty()) {
      q.assign(size_t(m.n_cells()), residual.config().free_stream.state());
      const run::SteadyResult r = run::solve_steady(residual, q, cm);
      std::cout << "  steady start: " << r.iterations << " iterations, Cm " << r.loads.cm << "\n" << std::flush;
      q_start = q;
    } else {
      q = q_start;
    }
    const run::UnsteadyResult u = run::run_unsteady(residual, m, q, cm, nullptr);
    if (motion == "springs") reconverged = end_state(cm, m0, m, q, u.alpha_deg);
    // Settled in the band, or at a stationary limit cycle (its mean; dynamics/limit_cycle.hpp).
    const bool cycling = u.stopped_by == "limit_cycle", met = u.stopped_by == "criterion" || cycling;
    met_all = met_all && met;
    if (k == 0) springs_final_alpha = u.alpha_deg;
    trim[k++] = cycling ? u.cycle_mean_deg : u.band_mean_deg;  // (NaN if neither held)
    std::cout << "  free, " << motion << ": alpha " << std::setprecision(8) << trim[k - 1] << std::setprecision(6)
              << (cycling ? " deg on average over the limit cycle's last periods (amplitude " +
                                std::to_string(u.cycle_amplitude_deg) + " deg)"
                          : " deg on average over the last 20 D/U (band " + std::to_string(u.band_width_deg) + " deg)")
              << " at t = " << u.t << " (" << u.steps << " steps, " << u.stopped_by << ", " << u.wall_seconds
              << " s; alpha there " << u.alpha_deg << ")\n"
              << std::flush;
    auto number = [](double v) { return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v); };
    out["free_" + motion] = {{"alpha_trim_deg", number(trim[k - 1])},
                             {"alpha_band_deg", number(u.band_width_deg)},
                             {"stopped_by", u.stopped_by},
                             {"limit_cycle_amplitude_deg", number(u.cycle_amplitude_deg)},
                             {"final_alpha_deg", u.alpha_deg},
                             {"criterion_met", u.stopped_by == "criterion"},
                             {"settled", met},
                             {"steps", u.steps},
                             {"physical_time", u.t},
                             {"wall_seconds", u.wall_seconds}};
  }
  // The force-measuring method around the free run's trim.
  const double a_mid = std::round(std::isnan(trim[0]) ? springs_final_alpha : trim[0]);
  std::vector<double> alphas{a_mid - 1, a_mid, a_mid + 1}, cms;
  std::vector<flow::State> q = q_start;
  for (double a : alphas) {
    io::Case cs = make_case("springs");
    cs.flow.alpha_deg = a;
    cs.dynamics.mode = BodyMotion::Fixed;
    mesh::TetMesh m = m0;
    flow::Residual residual(m, run::flow_config_from_case(cs));
    const run::SteadyResult r = run::solve_steady(residual, q, cs);  // from the previous angle
    cms.push_back(r.loads.cm);
    std::cout << "  steady at " << a << " deg: Cm " << r.loads.cm << " (" << r.iterations << " iterations, "
              << r.stopped_by << ")\n"
              << std::flush;
  }
  double trim_static = NAN;
  for (size_t i = 0; i + 1 < alphas.size(); ++i)
    if (const auto t = run::stable_trim_between(alphas[i], cms[i], alphas[i + 1], cms[i + 1])) trim_static = *t;
  const double d_static = std::abs(trim[0] - trim_static), d_rigid = std::abs(trim[0] - trim[1]);
  out["sweep"] = {{"alpha_deg", alphas}, {"cm", cms}, {"alpha_trim_deg", trim_static}};
  out["end_state_reconverged"] = reconverged;
  out["free_minus_static_deg"] = trim[0] - trim_static;
  out["free_minus_rigid_deg"] = trim[0] - trim[1];
  out["tolerance_static_deg"] = tol_static;
  out["tolerance_rigid_deg"] = tol_rigid;
  out["tolerance_end_state_cm"] = tol_end_cm;
  const double end_cm = reconverged.is_object() ? reconverged.value("cm", NAN) : NAN;
  const double end_unique =
      reconverged.is_object() ? reconverged.value("cm_from_end_state_minus_from_free_stream", NAN) : NAN;
  out["tolerance_end_state_unique_cm"] = tol_unique_cm;
  out["criterion"] = "every run met its trim criterion; |free - static| <= " + criterion_number(tol_static) +
                     " deg, |free - rigid| <= " + criterion_number(tol_rigid) +
                     " deg; the end state reconverged |Cm| <= " + criterion_number(tol_end_cm) + " and within " +
                     criterion_number(tol_unique_cm) + " of the static flow from the free stream";
  out["measured"] = {out["free_minus_static_deg"], out["free_minus_rigid_deg"], end_cm, end_unique};
  const bool passed = met_all && d_static <= tol_static && d_rigid <= tol_rigid && std::abs(end_cm) <= tol_end_cm &&
                      std::abs(end_unique) <= tol_unique_cm;
  out["passed"] = passed;
  std::cout << "  static trim " << trim_static << " deg; free - static " << trim[0] - trim_static
            << " deg (<= " << tol_static << "), free - rigid " << trim[0] - trim[1] << " deg (<= " << tol_rigid
            << "), the end state's Cm " << end_cm << " reconverged (|Cm| <= " << tol_end_cm
            << "), from the end state - from the free stream " << end_unique << " (<= " << tol_unique_cm << ")\n  "
            << (passed ? "PASSED" : "FAILED") << "\n";
  return out;
}

}  // namespace ft::verify
