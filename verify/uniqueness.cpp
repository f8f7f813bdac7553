// One discrete answer per angle: the steady flow at an angle near trim, reached from four starts,
//   the free stream (as a sweep with impulsive starts computes it),
//   the converged flow 2 deg above and the one 2 deg below (as a sweep from the previous angle),
//   the flow of a free run (note case 3 from 15 deg) at the step where it first passes the angle
//     (the history a free oscillation brings with it; its velocities turned into the unturned
//     mesh's frame, motion/rigid_motion.hpp),
// must be one flow: the four Cm within 1e-8 of each other. The limiter is live in every solve (a
// limiter frozen at some iteration is part of that start's history, not of the discrete problem);
// each solve runs the same iterations, and its residual drop is reported. Where the discrete
// problem has several stationary solutions the check fails and prints where the states differ
// most, and, for each start, where its surface pressure peaks and its side force (the fine
// capsule's second flows peak near the cap's edge, off the pitch plane: docs/findings). With
// --out it writes each start's body surface and the two most different flows' fields there.
// With --order 1 the four starts (the same second-order flows) are solved at first order: the
// control that the check passes where the discrete problem has one solution.
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "io/vtu_fields.hpp"
#include "motion/rigid_motion.hpp"
#include "run/steady.hpp"
#include "run/unsteady.hpp"
#include "verification.hpp"

namespace ft::verify {

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr long kIterations = 3000;  // the steady iterations of each start (--steps)

// Where a flow's body surface pressure is highest: Cp, and the face's centroid as x, the distance
// r from the axis and the azimuth from the windward pitch plane (y = 0, z < 0), in degrees.
struct SurfacePeak {
  double cp = -INFINITY, x = 0, r = 0, azimuth_deg = 0;
};
SurfacePeak surface_peak(const mesh::TetMesh& m, const std::vector<double>& p_wall, const flow::FreeStream& fs) {
  SurfacePeak peak;
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
    const size_t b = size_t(f - m.n_interior_faces);
    if (m.boundary_tag[b] != mesh::kBody) continue;
    const double cp = (p_wall[b] - fs.pressure()) / fs.dynamic_pressure();
    if (cp <= peak.cp) continue;
    const auto& n = m.face_nodes[f];
    const mesh::Vec3 c = (m.x[n[0]] + m.x[n[1]] + m.x[n[2]]) / 3.0;
    peak = {cp, c.x(), std::hypot(c.y(), c.z()), std::atan2(c.y(), -c.z()) / kDeg};
  }
  return peak;
}
}  // namespace

nlohmann::ordered_json uniqueness(const Options& opt) {
  const std::string level = opt.level.empty() ? "coarse" : opt.level;
  const double alpha = 24.0, offset = 2.0, tol_cm = 1e-8;
  const std::string case_path = validation_case("note_case3.json");
  const nlohmann::json note_case3 = note_case3_json(opt);
  // The note case 3's keys at angle a; from_free_stream: with its first-order start.
  auto make_case = [&](double a, bool from_free_stream, int order = 2) {
    nlohmann::json j = note_case3;
    j.merge_patch({{"name", "uniqueness"},
                   {"mesh", {{"level", level}}},
                   {"flow", {{"alpha_deg", a}}},
                   {"dynamics", {{"mode", "fixed"}}},
                   // converged: 12 orders, or Cm within a tenth of the tolerance over steady.cm_window
                   {"steady",
                    {{"freeze_limiter_after", 0},
                     {"residual_orders", 12},
                     {"cm_tolerance", 0.1 * tol_cm},
                     {"max_iterations", opt.steps > 0 ? opt.steps : kIterations}}}});
    if (!from_free_stream || order == 1) j["steady"]["first_order_iterations"] = 0;
    if (order == 1) j["flow"]["order"] = 1;
    return io::parse_case(j.dump(), case_path + " (uniqueness, " + level + " capsule)");
  };
  const io::Case c = make_case(alpha, true);
  const mesh::TetMesh m = mesh::TetMesh::build(meshgen::generate_mesh(c), "capsule " + level);
  std::cout << "uniqueness: " << level << " capsule mesh (" << m.n_cells() << " cells), note case 3's flow (flux "
            << c.flow.flux << ") at " << alpha << " deg from four starts, the limiter live, " << c.steady.max_iterations
            << " iterations at most each"
            << (opt.order == 1 ? "; each start solved at first order (the starts are second-order flows)" : "") << "\n";
  struct Start {
    std::string name;
    std::vector<flow::State> q;
    bool from_free_stream;
  };
  std::vector<Start> starts;
  const flow::State q_inf = flow::Residual(m, run::flow_config_from_case(c)).config().free_stream.state();
  starts.push_back({"free stream", std::vector<flow::State>(size_t(m.n_cells()), q_inf), true});
  for (double a : {alpha + offset, alpha - offset}) {
    const io::Case ca = make_case(a, true);
    flow::Residual residual(m, run::flow_config_from_case(ca));
    std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
    const run::SteadyResult r = run::solve_steady(residual, q, ca);
    std::cout << "  the flow at " << a << " deg: Cm " << r.loads.cm << ", residual down " << r.residual_drop_orders
              << " orders in " << r.iterations << " iterations\n"
              << std::flush;
    std::ostringstream name;
    name << "the flow at " << a << " deg";
    starts.push_back({name.str(), q, false});
  }
  {  // the free run, stopped at the first step past alpha
    nlohmann::json j = note_case3;
    j.merge_patch({{"name", "uniqueness_free"},
                   {"mesh", {{"level", level}}},
                   {"dynamics", {{"checkpoint_every", 0}, {"fields_every", 0}, {"max_steps", 1000}}}});
    const io::Case cf = io::parse_case(j.dump(), case_path + " (uniqueness, free run, " + level + " capsule)");
    mesh::TetMesh moving = m;
    flow::Residual residual(moving, run::flow_config_from_case(cf));
    std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
    run::solve_steady(residual, q, cf);
    static volatile std::sig_atomic_t passed_alpha = 0;
    passed_alpha = 0;
    const bool upward = alpha > cf.flow.alpha_deg;
    double alpha_there = NAN;
    run::Checkpointing stop;
    stop.stop = &passed_alpha;
    const run::UnsteadyResult u = run::run_unsteady(
        residual, moving, q, cf,
        [&](const run::UnsteadyRow& row) {
          if (upward ? row.alpha_deg >= alpha : row.alpha_deg <= alpha) passed_alpha = 1, alpha_there = row.alpha_deg;
        },
        stop);
    if (!passed_alpha)
      throw std::runtime_error("uniqueness: the free run from " + std::to_string(cf.flow.alpha_deg) +
                               " deg never reached " + std::to_string(alpha) + " deg (" + u.stopped_by + " at " +
                               std::to_string(u.alpha_deg) + " deg)");
    // The run's frame is its mesh turned by theta = alpha_there - alpha_0; the unturned mesh's is
    // R(theta)^T of it.
    motion::turn_momentum(q, motion::pitch_rotation((alpha_there - cf.flow.alpha_deg) * kDeg).transpose());
    std::ostringstream name;
    name << "a free run from " << cf.flow.alpha_deg << " deg at t = " << u.t << " (alpha " << alpha_there << " deg)";
    std::cout << "  " << name.str() << ", step " << u.steps << "\n" << std::flush;
    starts.push_back({name.str(), q, false});
  }
  nlohmann::ordered_json out{
      {"name", "uniqueness"}, {"level", level},     {"cells", m.n_cells()},  {"flux", std::string(word(c.flow.flux))},
      {"order", opt.order},   {"alpha_deg", alpha}, {"tolerance_cm", tol_cm}};
  nlohmann::ordered_json table = nlohmann::ordered_json::array();
  std::vector<double> cms;
  std::vector<std::vector<flow::State>> finals;
  for (Start& s : starts) {
    const io::Case cs = make_case(alpha, s.from_free_stream, opt.order);
    flow::Residual residual(m, run::flow_config_from_case(cs));
    const run::SteadyResult r = run::solve_steady(residual, s.q, cs);
    const double r_end = r.history.empty() ? NAN : r.history.back().residual_rho;
    const flow::FreeStream& fs = residual.config().free_stream;
    std::vector<double> p_wall;
    residual.boundary_pressure(s.q, p_wall);
    const SurfacePeak peak = surface_peak(m, p_wall, fs);
    const double cy = r.loads.force.y() / (fs.dynamic_pressure() * flow::kReferenceArea);
    std::cout << std::setprecision(12) << "  from " << s.name << ": Cm " << r.loads.cm << std::setprecision(4)
              << " (residual " << r_end << ", down " << r.residual_drop_orders << " orders, " << r.iterations
              << " iterations, " << r.stopped_by << ", " << r.seconds << " s); surface Cp peaks at " << peak.cp
              << " at x " << peak.x << ", r " << peak.r << ", " << peak.azimuth_deg
              << " deg from the windward pitch plane; Cy " << cy << "\n"
              << std::flush;
    table.push_back(
        {{"start", s.name},
         {"cm", r.loads.cm},
         {"cy", cy},
         {"surface_cp_peak", {{"cp", peak.cp}, {"x", peak.x}, {"r", peak.r}, {"azimuth_deg", peak.azimuth_deg}}},
         {"residual", r_end},
         {"residual_drop_orders", r.residual_drop_orders},
         {"iterations", r.iterations},
         {"stopped_by", r.stopped_by},
         {"seconds", r.seconds}});
    if (!opt.out_dir.empty()) {
      std::filesystem::create_directories(opt.out_dir);
      const std::string path = opt.out_dir + "/surface_" + std::to_string(table.size()) + ".vtu";
      io::write_body_surface(path, m, p_wall, fs);
      table.back()["surface"] = path;
    }
    cms.push_back(r.loads.cm);
    finals.push_back(s.q);
  }
  const auto [lo, hi] = std::minmax_element(cms.begin(), cms.end());
  const double spread = *hi - *lo;
  // Where the two most different states differ most (the pressure, relative to its largest value).
  const size_t a = size_t(lo - cms.begin()), b = size_t(hi - cms.begin());
  const PressureDifference d = largest_pressure_difference(flow::Gas{c.flow.gamma}, finals[a], finals[b]);
  const mesh::Index worst = d.cell;
  const auto& x = m.cell_centroid[worst];
  out["starts"] = table;
  out["cm_spread"] = spread;
  out["pressure_difference"] = d.relative;
  out["pressure_difference_cell"] = {{"cell", worst}, {"x", {x.x(), x.y(), x.z()}}};
  if (!opt.out_dir.empty()) {  // the two most different flows, to be read side by side
    const flow::FreeStream fs = run::flow_config_from_case(c).free_stream;
    for (size_t i : {a, b}) {
      const std::string path = opt.out_dir + "/fields_" + std::to_string(i + 1) + ".vtu";
      io::write_volume_fields(path, m, finals[i], fs);
      out["starts"][i]["fields"] = path;
    }
  }
  // A start stopped by the iteration limit has not converged: its Cm is not yet a flow's.
  long unconverged = 0;
  for (const auto& row : table) unconverged += row["stopped_by"] == "max_iterations";
  out["unconverged_starts"] = unconverged;
  const bool passed = spread <= tol_cm;
  out["criterion"] = "Cm from " + std::to_string(starts.size()) + " starts within " + criterion_number(tol_cm) +
                     " (measured: the spread)";
  out["measured"] = spread;
  out["passed"] = passed;
  std::cout << std::setprecision(3) << "  Cm spread " << spread << " (<= " << tol_cm << "); the states of '"
            << starts[a].name << "' and '" << starts[b].name << "' differ most in cell " << worst << " at (" << x.x()
            << ", " << x.y() << ", " << x.z() << "): pressure by " << d.relative << " of its largest value\n";
  if (unconverged > 0)
    std::cout << "  " << unconverged << " of the " << starts.size() << " starts stopped at the iteration limit "
              << "before converging: the spread is partly theirs (--steps for more)\n";
  std::cout << "  " << (passed ? "PASSED" : "FAILED") << "\n";
  return out;
}

}  // namespace ft::verify
