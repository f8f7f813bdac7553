#include "run_case.hpp"

#include <fstream>
#include <iomanip>
#include <iostream>

#include "io/vtu_fields.hpp"
#include "run/steady.hpp"
#include "time/runge_kutta.hpp"

namespace ft::app {

namespace {
void write_history(const std::string& path, const std::vector<run::HistoryRow>& rows, double alpha) {
  std::ofstream out(path);
  out << "iteration,time,residual_rho,ca,cn,cm,alpha_deg,first_order_cells,fallback_cells\n"
      << std::setprecision(12);
  for (const auto& r : rows)
    out << r.iteration << ",0," << r.residual_rho << "," << r.ca << "," << r.cn << "," << r.cm << ","
        << alpha << "," << r.first_order_cells << "," << r.fallback_cells << "\n";
}
}  // namespace

nlohmann::ordered_json run_case(const io::Case& c, const mesh::TetMesh& m, const std::string& dir,
                                const nlohmann::ordered_json& mesh_summary) {
  nlohmann::ordered_json s;
  s["case"] = c.source;
  s["reference_velocity"] = c.flow.reference_velocity;
  s["cells"] = m.n_cells();
  if (c.dynamics.mode != "fixed") {
    s["status"] = "incomplete";
    s["reason"] = "stopped after meshing: the " + c.dynamics.mode +
                  " motion (moving mesh, pitch dynamics) is not implemented yet";
  } else {
    flow::Residual residual(m, run::flow_config_from_case(c));
    std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
    std::cout << "steady solution at alpha " << c.flow.alpha_deg << " deg ...\n";
    try {
      const run::SteadyResult r = run::solve_steady(residual, q, c, [](const run::HistoryRow& h) {
        if (h.iteration % 500 == 1)
          std::cout << "  it " << std::setw(6) << h.iteration << "  res " << std::scientific
                    << std::setprecision(3) << h.residual_rho << std::defaultfloat
                    << std::setprecision(6) << "  CA " << h.ca << "  CN " << h.cn << "  Cm " << h.cm
                    << "  first-order cells " << h.first_order_cells << " (new " << h.fallback_cells << ")"
                    << "\n" << std::flush;
      });
      write_history(dir + "/history.csv", r.history, c.flow.alpha_deg);
      std::vector<double> p_wall;
      residual.boundary_pressure(q, p_wall);
      io::write_volume_fields(dir + "/fields.vtu", m, q, residual.config().free_stream);
      io::write_body_surface(dir + "/surface.vtu", m, p_wall, residual.config().free_stream);
      s["steady"] = {{"alpha_deg", c.flow.alpha_deg}, {"iterations", r.iterations},
                     {"stopped_by", r.stopped_by}, {"residual_drop_orders", r.residual_drop_orders},
                     {"ca", r.loads.ca}, {"cn", r.loads.cn}, {"cm", r.loads.cm},
                     {"cl", r.loads.cl}, {"cd", r.loads.cd}, {"fallback_cells_total", r.total_fallback_cells},
                     {"seconds", r.seconds}};
      std::cout << "  " << r.iterations << " iterations (" << r.stopped_by << ", residual down "
                << r.residual_drop_orders << " orders), " << r.seconds << " s: CA " << r.loads.ca
                << ", CN " << r.loads.cn << ", Cm " << r.loads.cm << "\n";
      s["status"] = r.stopped_by == "max_iterations" ? "incomplete" : "complete";
      if (r.stopped_by == "max_iterations") s["reason"] = "not converged in steady.max_iterations";
    } catch (const timestep::NonPhysicalState& e) {
      s["status"] = "failed";
      s["reason"] = e.what();
      // q holds the last good level: keep it for a look at what went wrong.
      io::write_volume_fields(dir + "/last_good_fields.vtu", m, q, residual.config().free_stream);
      s["last_good_state"] = dir + "/last_good_fields.vtu";
    }
  }
  s["mesh"] = mesh_summary;
  std::ofstream(dir + "/summary.json") << s.dump(2) << "\n";
  std::cout << "freetrim run: " << s["status"].get<std::string>()
            << (s.contains("reason") ? ": " + s["reason"].get<std::string>() : "") << "\n  wrote "
            << dir << "/summary.json\n";
  return s;
}

}  // namespace ft::app
