#pragma once
// Explicit four-stage Runge-Kutta of Jameson, Schmidt & Turkel (AIAA 81-1259), on a fixed mesh:
//   Q^(0) = Q^n,  Q^(k) = Q^n - alpha_k dt_i / V_i R(Q^(k-1)),  alpha = 1/4, 1/3, 1/2, 1,
//   Q^(n+1) = Q^(4).
// Second order in time for nonlinear problems (fourth for linear ones). dt_i is one global step
// (time-accurate runs) or each cell's own (local time stepping for steady runs).
//
// A-posteriori positivity fallback: if a stage leaves a cell with non-positive density or
// pressure, the stage is redone with first-order fluxes on the faces of those cells (first order
// with split fluxes keeps states positive under the CFL condition), up to kFallbackPasses times;
// the cells stay first order from then on (a cell flipping between the orders every step stalls
// a steady run). The JST stages are not convex
// combinations of forward-Euler steps, so that alone does not guarantee positivity; with local
// time steps (steady runs, where each cell's step is free) the step of a cell that is still bad
// is then halved, up to kHalvings times. Only if that fails does the step stop, naming the cell.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "flow/residual.hpp"

namespace ft::timestep {

inline constexpr std::array<double, 4> kStageCoefficients{0.25, 1.0 / 3.0, 0.5, 1.0};

// A state left the admissible set (rho, p > 0, finite): names the cell, its position and when.
class NonPhysicalState : public std::runtime_error {
 public:
  NonPhysicalState(const std::string& what, mesh::Index cell) : std::runtime_error(what), cell(cell) {}
  mesh::Index cell;
};

class RungeKutta4 {
 public:
  explicit RungeKutta4(flow::Residual& residual);
  // One step with time step dt[i] for cell i (all equal for a global step). Leaves q at the
  // new level; throws NonPhysicalState (q then holds the last good level).
  void step(std::vector<flow::State>& q, const std::vector<double>& dt, long iteration,
            bool local_steps = false);
  // The residual of the last stage's start, R(Q^n), for convergence monitoring.
  const std::vector<flow::State>& first_stage_residual() const { return r0_; }
  // Cells the last step newly had to compute at first order (a-posteriori fallback).
  long fallback_cells() const { return fallback_cells_; }

 private:
  // Cells of q outside the admissible set.
  std::vector<mesh::Index> bad_cells(const std::vector<flow::State>& q) const;
  [[noreturn]] void fail(const std::vector<flow::State>& q, mesh::Index cell, long iteration, int stage) const;
  void update(std::vector<flow::State>& q, const std::vector<double>& dt, double alpha);

  flow::Residual& residual_;
  std::vector<flow::State> q0_, q_in_, r_, r0_;
  std::vector<double> dt_;
  long fallback_cells_ = 0;
};

// dt_i = cfl V_i / lambda_i (local), or the minimum over cells of it (global).
void time_steps(const flow::Residual& residual, const std::vector<flow::State>& q, double cfl,
                bool local, std::vector<double>& lambda, std::vector<double>& dt);

}  // namespace ft::timestep
