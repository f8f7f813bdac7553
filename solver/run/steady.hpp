#pragma once
// A steady solution at a fixed angle of attack (free stream rotated, mesh fixed): four-stage
// Runge-Kutta with local time steps from a free-stream start, until the density residual has
// fallen steady.residual_orders orders, or Cm has stayed within steady.cm_tolerance for
// steady.cm_window iterations, or steady.max_iterations is reached.
#include <functional>
#include <string>
#include <vector>

#include "flow/loads.hpp"
#include "flow/residual.hpp"
#include "io/case_file.hpp"

namespace ft::run {

struct HistoryRow {
  long iteration;
  double residual_rho;  // RMS of R_rho / V
  double ca, cn, cm;
  long first_order_cells;  // cells held at first order by the positivity fallback
  long fallback_cells;     // cells newly fallen back in this step
};

struct SteadyResult {
  std::string stopped_by;  // "residual", "cm_band", "max_iterations"
  long iterations = 0;
  double residual_drop_orders = 0;
  flow::Loads loads;
  std::vector<HistoryRow> history;
  long total_fallback_cells = 0;
  double seconds = 0;
};

flow::FlowConfig flow_config_from_case(const io::Case& c);

// Solves in place: q holds the start (e.g. the previous angle's solution) and the result.
SteadyResult solve_steady(flow::Residual& residual, std::vector<flow::State>& q, const io::Case& c,
                          const std::function<void(const HistoryRow&)>& progress = {});

}  // namespace ft::run
