#include "sweep.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "run/steady.hpp"

namespace ft::app {

std::vector<double> parse_alpha_range(const std::string& spec) {
  std::istringstream in(spec);
  double a0, da, a1;
  char c1 = 0, c2 = 0;
  if (!(in >> a0 >> c1 >> da >> c2 >> a1) || c1 != ':' || c2 != ':' || !(in >> std::ws).eof())
    throw std::invalid_argument("--alpha " + spec + ": expected A0:dA:A1, e.g. 0:5:40");
  if (!(da > 0) || a1 < a0) throw std::invalid_argument("--alpha " + spec + ": need dA > 0 and A1 >= A0");
  std::vector<double> alphas;
  for (int i = 0; a0 + i * da <= a1 + 1e-9 * da; ++i) alphas.push_back(a0 + i * da);
  return alphas;
}

nlohmann::ordered_json run_sweep(const io::Case& c, const mesh::TetMesh& m,
                                 const std::vector<double>& alphas, const std::string& dir) {
  nlohmann::ordered_json out{{"case", c.source}, {"cells", m.n_cells()}, {"flux", c.flow.flux},
                             {"order", c.flow.order}};
  nlohmann::ordered_json table = nlohmann::ordered_json::array();
  std::vector<flow::State> q;
  std::vector<double> cm;
  double seconds = 0;
  long iterations = 0;
  std::ofstream csv(dir + "/sweep.csv");
  csv << "alpha_deg,ca,cn,cm,cl,cd,iterations,stopped_by,residual_drop_orders\n" << std::setprecision(12);
  for (double alpha : alphas) {
    io::Case ca = c;
    ca.flow.alpha_deg = alpha;
    flow::Residual residual(m, run::flow_config_from_case(ca));
    if (q.empty()) q.assign(size_t(m.n_cells()), residual.config().free_stream.state());
    const run::SteadyResult r = run::solve_steady(residual, q, ca);
    seconds += r.seconds;
    iterations += r.iterations;
    cm.push_back(r.loads.cm);
    std::cout << "  alpha " << std::setw(6) << alpha << "  Cm " << std::setw(12) << r.loads.cm << "  CA "
              << r.loads.ca << "  CN " << r.loads.cn << "  (" << r.iterations << " it, " << r.stopped_by
              << ", residual down " << std::setprecision(3) << r.residual_drop_orders << std::setprecision(6)
              << " orders)\n" << std::flush;
    table.push_back({{"alpha_deg", alpha}, {"cm", r.loads.cm}, {"ca", r.loads.ca}, {"cn", r.loads.cn},
                     {"cl", r.loads.cl}, {"cd", r.loads.cd}, {"iterations", r.iterations},
                     {"stopped_by", r.stopped_by}, {"residual_drop_orders", r.residual_drop_orders}});
    csv << alpha << "," << r.loads.ca << "," << r.loads.cn << "," << r.loads.cm << "," << r.loads.cl << ","
        << r.loads.cd << "," << r.iterations << "," << r.stopped_by << "," << r.residual_drop_orders << "\n";
  }
  out["table"] = table;
  // Stable trims: Cm goes from positive to negative as alpha grows.
  nlohmann::ordered_json trims = nlohmann::ordered_json::array();
  for (size_t i = 1; i < alphas.size(); ++i)
    if (cm[i - 1] > 0 && cm[i] <= 0)
      trims.push_back(alphas[i - 1] + (alphas[i] - alphas[i - 1]) * cm[i - 1] / (cm[i - 1] - cm[i]));
  out["interpolation"] = "linear between the two angles that bracket a + to - change of Cm";
  out["stable_trims_deg"] = trims;
  out["alpha_trim_deg"] = trims.empty() ? nlohmann::ordered_json(nullptr) : trims[0];
  out["iterations"] = iterations;
  out["seconds"] = seconds;
  std::ofstream(dir + "/sweep_summary.json") << out.dump(2) << "\n";
  if (trims.empty()) std::cout << "  no stable trim (Cm from + to -) in the range\n";
  else std::cout << "  trim angle " << trims[0].get<double>() << " deg (linear interpolation of Cm)\n";
  std::cout << "  wrote " << dir << "/sweep.csv, " << dir << "/sweep_summary.json\n";
  return out;
}

}  // namespace ft::app
