#include "flow/total_enthalpy.hpp"

#include <cmath>

namespace ft::flow {

TotalEnthalpyDeviation total_enthalpy_deviation(const mesh::TetMesh& m, const std::vector<State>& q,
                                                const FreeStream& fs) {
  const State inf = fs.state();
  const double h_inf = (inf[4] + fs.pressure()) / inf[0];
  TotalEnthalpyDeviation d;
  double worst = -1.0;
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const double ratio = (q[c][4] + fs.gas.pressure(q[c])) / q[c][0] / h_inf;
    const double off = std::abs(ratio - 1.0);
    d.max_ratio = std::max(d.max_ratio, ratio);
    d.min_ratio = std::min(d.min_ratio, ratio);
    d.cells_off_10_percent += off > 0.1;
    d.cells_off_100_percent += off > 1.0;
    if (off > worst) {
      worst = off;
      d.worst_cell = c;
    }
  }
  return d;
}

}  // namespace ft::flow
