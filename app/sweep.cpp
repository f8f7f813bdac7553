#include "sweep.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "io/output_file.hpp"
#include "io/vtu_fields.hpp"
#include "motion/rigid_motion.hpp"
#include "motion/spring_analogy.hpp"
#include "placement.hpp"
#include "run/static_trim.hpp"
#include "run/steady.hpp"
#include "run/unsteady.hpp"
#include "time/runge_kutta.hpp"

namespace ft::app {

namespace {
constexpr double kDeg = M_PI / 180.0;

// The mesh with the body turned by theta about the centre of gravity (see `turn` in sweep.hpp).
mesh::TetMesh turned_mesh(const io::Case& c, const mesh::TetMesh& m0, const std::string& turn, double theta) {
  mesh::TetMesh m = m0;
  const mesh::Vec3 cg = c.geometry.center_of_gravity;
  if (turn == "rigid") {
    motion::pitch_all(m0.x, cg, theta, m.x);
  } else {
    motion::SpringAnalogy springs = run::spring_analogy(m0, c);
    for (int k = 1; k <= kTurnRampSolves + kTurnHoldSolves; ++k) {
      const double th = theta * std::min(1.0, double(k) / kTurnRampSolves);
      springs.deform([&](const mesh::Vec3& p) -> mesh::Vec3 { return motion::pitched(p, cg, th) - p; }, m.x);
    }
  }
  m.update_geometry();
  for (mesh::Index k = 0; k < m.n_cells(); ++k)
    if (!(m.volume[k] > 0))
      throw std::runtime_error("sweep --turn " + turn + ": turning the body by " + std::to_string(theta / kDeg) +
                               " deg inverts cell " + std::to_string(k));
  return m;
}
}  // namespace

nlohmann::ordered_json run_sweep(const io::Case& c, const mesh::TetMesh& m0, const std::vector<double>& alphas,
                                 const std::string& dir, bool impulsive, const std::string& turn) {
  if (turn != "stream" && turn != "springs" && turn != "rigid")
    throw std::invalid_argument("sweep --turn " + turn + ": expected stream, springs or rigid");
  nlohmann::ordered_json out{{"case", c.source},
                             {"cells", m0.n_cells()},
                             {"flux", word(c.flow.flux)},
                             {"order", c.flow.order},
                             {"start", impulsive ? "impulsive" : "previous angle"},
                             {"turn", turn}};
  if (turn != "stream") out["free_stream_alpha_deg"] = c.flow.alpha_deg;
  nlohmann::ordered_json table = nlohmann::ordered_json::array();
  std::vector<flow::State> q;
  std::vector<double> cm, ok_alphas;
  std::vector<size_t> ok_index;  // position in alphas (a trim is only looked for between neighbours)
  double seconds = 0;
  long iterations = 0;
  bool all_converged = true;
  std::ofstream csv;  // rank 0's (distributed, every rank has the same loads)
  if (ranks().root()) csv.open(dir + "/sweep.csv");
  csv << "alpha_deg,ca,cn,cm,cl,cd,iterations,stopped_by,residual_drop_orders,seconds,"
         "first_order_cells,fallback_cell_steps,vacuum_fixes\n"
      << std::setprecision(12);
  for (double alpha : alphas) {
    io::Case ca = c;
    const double theta = turn == "stream" ? 0.0 : (alpha - c.flow.alpha_deg) * kDeg;
    if (turn == "stream") ca.flow.alpha_deg = alpha;
    const mesh::TetMesh turned = turn == "stream" ? mesh::TetMesh{} : turned_mesh(c, m0, turn, theta);
    const mesh::TetMesh& m = turn == "stream" ? m0 : turned;
    const Placement place(m);  // (distributed: this rank's piece, the same cells at every angle)
    flow::Residual residual(place.mesh(), run::flow_config_from_case(ca));
    residual.set_distribution(place.distribution());
    residual.set_body_rotation(motion::pitch_rotation(theta));  // (the body's axes, for the limiter)
    if (q.empty() || impulsive) q.assign(size_t(place.mesh().n_cells()), residual.config().free_stream.state());
    run::SteadyResult r;
    try {
      r = run::solve_steady(residual, q, ca);
    } catch (const timestep::NonPhysicalState& e) {
      all_converged = false;
      std::cout << "  alpha " << std::setw(6) << alpha << "  FAILED: " << e.what() << "\n" << std::flush;
      table.push_back({{"alpha_deg", alpha}, {"stopped_by", "failed"}, {"reason", e.what()}});
      csv << alpha << ",,,,,,,failed,,,,,\n" << std::flush;
      q.clear();  // the next angle starts from the free stream
      continue;
    }
    {  // each angle's flow and body surface, on the mesh as it was (turned or not)
      std::ostringstream tag;
      tag << std::setprecision(6) << alpha;
      std::vector<double> p_wall;
      residual.boundary_pressure(q, p_wall);
      place.write_surface(dir + "/surface_" + tag.str() + ".vtu", place.mesh(), p_wall, residual.config().free_stream);
      place.write_fields(dir + "/fields_" + tag.str() + ".vtu", place.mesh(), q, residual.config().free_stream);
    }
    if (theta != 0.0) motion::to_turned_body_axes(r.loads, theta, residual.config().free_stream);  // as a free run
    all_converged = all_converged && r.stopped_by != "max_iterations";
    ok_alphas.push_back(alpha);
    ok_index.push_back(table.size());
    seconds += r.seconds;
    iterations += r.iterations;
    cm.push_back(r.loads.cm);
    std::cout << "  alpha " << std::setw(6) << alpha << "  Cm " << std::setw(12) << r.loads.cm << "  CA " << r.loads.ca
              << "  CN " << r.loads.cn << "  (" << r.iterations << " it, " << r.stopped_by << ", residual down "
              << std::setprecision(3) << r.residual_drop_orders << std::setprecision(6) << " orders, " << r.seconds
              << " s; " << residual.first_order_cells() << " cells held first order, " << r.total_vacuum_cells
              << " vacuum fixes)\n"
              << std::flush;
    table.push_back({{"alpha_deg", alpha},
                     {"cm", r.loads.cm},
                     {"ca", r.loads.ca},
                     {"cn", r.loads.cn},
                     {"cl", r.loads.cl},
                     {"cd", r.loads.cd},
                     {"iterations", r.iterations},
                     {"stopped_by", r.stopped_by},
                     {"residual_drop_orders", r.residual_drop_orders},
                     {"seconds", r.seconds},
                     {"first_order_cells", residual.first_order_cells()},
                     {"fallback_cell_steps", r.total_fallback_cells},
                     {"vacuum_fixes", r.total_vacuum_cells}});
    csv << alpha << "," << r.loads.ca << "," << r.loads.cn << "," << r.loads.cm << "," << r.loads.cl << ","
        << r.loads.cd << "," << r.iterations << "," << r.stopped_by << "," << r.residual_drop_orders << "," << r.seconds
        << "," << residual.first_order_cells() << "," << r.total_fallback_cells << "," << r.total_vacuum_cells << "\n"
        << std::flush;
  }
  out["table"] = table;
  // Stable trims: Cm goes from positive to negative as alpha grows (a sweep up or down).
  nlohmann::ordered_json trims = nlohmann::ordered_json::array();
  for (size_t i = 1; i < ok_alphas.size(); ++i)
    if (ok_index[i] == ok_index[i - 1] + 1)
      if (const auto trim = run::stable_trim_between(ok_alphas[i - 1], cm[i - 1], ok_alphas[i], cm[i]))
        trims.push_back(*trim);
  out["interpolation"] = "linear between the two angles that bracket a + to - change of Cm";
  out["stable_trims_deg"] = trims;
  out["alpha_trim_deg"] = trims.empty() ? nlohmann::ordered_json(nullptr) : trims[0];
  out["all_converged"] = all_converged;
  out["iterations"] = iterations;
  out["seconds"] = seconds;
  if (ranks().root()) {
    io::close_checked(csv, dir + "/sweep.csv");
    io::write_file_atomic(dir + "/sweep_summary.json", out.dump(2) + "\n");
  }
  if (trims.empty())
    std::cout << "  no stable trim (Cm from + to -) in the range\n";
  else
    std::cout << "  trim angle " << trims[0].get<double>() << " deg (linear interpolation of Cm)\n";
  std::cout << "  wrote " << dir << "/sweep.csv, " << dir << "/sweep_summary.json\n";
  return out;
}

}  // namespace ft::app
