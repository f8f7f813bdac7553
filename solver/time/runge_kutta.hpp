#pragma once
// Explicit four-stage Runge-Kutta of Jameson, Schmidt & Turkel (AIAA 81-1259), on a fixed mesh:
//   Q^(0) = Q^n,  Q^(k) = Q^n - alpha_k dt_i / V_i R(Q^(k-1)),  alpha = 1/4, 1/3, 1/2, 1,
//   Q^(n+1) = Q^(4).
// Second order in time for nonlinear problems (fourth for linear ones). dt_i is one global step
// (time-accurate runs) or each cell's own (local time stepping for steady runs).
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
  void step(std::vector<flow::State>& q, const std::vector<double>& dt, long iteration);
  // The residual of the last stage's start, R(Q^n), for convergence monitoring.
  const std::vector<flow::State>& first_stage_residual() const { return r0_; }

 private:
  void check(const std::vector<flow::State>& q, long iteration, int stage) const;

  flow::Residual& residual_;
  std::vector<flow::State> q0_, r_, r0_;
};

// dt_i = cfl V_i / lambda_i (local), or the minimum over cells of it (global).
void time_steps(const flow::Residual& residual, const std::vector<flow::State>& q, double cfl,
                bool local, std::vector<double>& lambda, std::vector<double>& dt);

}  // namespace ft::timestep
