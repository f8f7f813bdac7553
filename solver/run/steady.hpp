#pragma once
// A steady solution at a fixed angle of attack (free stream rotated, mesh fixed): four-stage
// Runge-Kutta with local time steps (steady.solver "rk4", the note's), or matrix-free LU-SGS
// (time/lu_sgs.hpp with no physical term; "lu_sgs": the same converged state in fewer, cheaper
// iterations), or LU-SGS until the residual has fallen steady.newton_after_orders and then
// Newton-Krylov steps ("newton": run/newton_krylov.hpp; a step that raises the residual tenfold
// hands back to LU-SGS, with a message naming the angle and the residual),
// from the given start (e.g. the free stream), until the density residual has
// fallen steady.residual_orders orders, or Cm has stayed within steady.cm_tolerance for
// steady.cm_window iterations (the criterion for when the limiter stalls the residual; a
// symmetric body at zero incidence, whose Cm is zero from the start, switches it off with a
// window longer than the run), or steady.max_iterations is reached.
#include <functional>
#include <string>
#include <vector>

#include "flow/loads.hpp"
#include "flow/residual.hpp"
#include "base/case_options.hpp"
#include "trim_driver.hpp"

namespace ft::run {

struct HistoryRow {
  long iteration;
  double residual_rho;  // RMS of R_rho / V
  double ca, cn, cm;
  long first_order_cells;     // cells held at first order by the positivity fallback
  long fallback_cells;        // cells the fallback fired in during this step
  long vacuum_cells;          // cells set to the vacuum state in this step
  int linear_iterations = 0;  // a Newton step (steady.solver "newton"): its GMRES iterations
  double cfl = 0;             // ... and its pseudo-time CFL number
  double seconds = 0;         // wall time since the solve began
  double alpha_deg = 0;       // the free stream's angle (it moves in a trim run)
};

struct SteadyResult {
  std::string stopped_by;  // "residual", "cm_band", "max_iterations"
  long iterations = 0;
  double residual_drop_orders = 0;
  flow::Loads loads;
  std::vector<HistoryRow> history;
  long total_fallback_cells = 0;
  long total_vacuum_cells = 0;
  long last_fallback_iteration = 0;     // the last iteration in which the fallback fired (0: never)
  int held_releases = 0;                // times steady.release_held_after let held cells back
  std::vector<int32_t> fallback_steps;  // per cell: steps in which the fallback fired there
  double seconds = 0;
};

flow::FlowConfig flow_config_from_case(const CaseOptions& c);

// Solves in place: q holds the start (e.g. the previous angle's solution) and the result.
// With a trim driver (dynamics.mode "trim") the free stream's angle follows its updates, the Cm
// band does not stop the run, and the residual target stops it only once the driver's search
// has converged; the residual's orders are still counted from the first iteration's.
SteadyResult solve_steady(flow::Residual& residual, std::vector<flow::State>& q, const CaseOptions& c,
                          const std::function<void(const HistoryRow&)>& progress = {}, TrimDriver* trim = nullptr);

}  // namespace ft::run
