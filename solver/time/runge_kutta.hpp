#pragma once
// Explicit four-stage Runge-Kutta of Jameson, Schmidt & Turkel (AIAA 81-1259), on a fixed mesh:
//   Q^(0) = Q^n,  Q^(k) = Q^n - alpha_k dt_i / V_i R(Q^(k-1)),  alpha = 1/4, 1/3, 1/2, 1,
//   Q^(n+1) = Q^(4).
// Second order in time for nonlinear problems (fourth for linear ones). dt_i is one global step
// (time-accurate runs) or each cell's own (local time stepping for steady runs).
//
// A-posteriori positivity fallback: if a stage leaves a cell with non-positive density or
// pressure, the stage is redone with the faces of those cells evaluated at first order from the
// step's start level Q^n, up to kFallbackPasses times (a neighbour the changed fluxes push out
// of the set joins it). Such a cell's stage update is then a forward-Euler first-order step from
// an admissible state, which split fluxes keep positive under the CFL condition (the plain JST
// stage Q^n - a dt R(Q^(k-1)) is no convex combination of such steps, so it is not), and each
// fallback face carries one flux for both its cells (conservative). From the next step on such a
// cell is held at first order (flow::Residual::end_fallback_step says why). The reconstruction's
// fade (flow::kFadeFull) keeps these cells few. With local time steps (steady runs, where each cell's step is free) the
// step of a cell that is still bad is then halved, up to kHalvings times.
//
// Vacuum: where Euler flow turns further than Prandtl-Meyer allows (behind a flat base, behind a
// capsule's shoulder at some angles) a vacuum forms. The density there decays without bound and,
// on the isentropic expansion (p ~ rho^gamma), the internal energy becomes a vanishing part of
// E = e + |u|^2/2, so truncation errors of any size drive the pressure negative. A cell still
// non-physical after the fallbacks whose density or pressure was below kVacuumDensity times the
// free stream's at the step's start is a vacuum cell (an expansion can leave a fast, cold gas
// whose pressure, not its density, has all but vanished) (a cell that jumps there from a dense state is
// an instability and stops the run): its density and pressure are raised to kVacuumFloor times the free stream's
// where they are below, and its speed is capped at sqrt(2 H_inf), the largest speed an adiabatic
// flow from the free stream can reach. Each such fix is counted (vacuum_cells()); any other
// non-physical state stops the step, naming the cell.
//
// The fallback, the holding and the vacuum fix are additions to the note's scheme;
// flow::FlowConfig's positivity_fallback, hold_first_order and vacuum_fix switch them off, and a
// non-physical state then stops the step.
#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "flow/residual.hpp"
#include "motion/ale_geometry.hpp"

namespace ft::timestep {

inline constexpr std::array<double, 4> kStageCoefficients{0.25, 1.0 / 3.0, 0.5, 1.0};
inline constexpr double kVacuumDensity = 1e-4;  // relative to the free stream
inline constexpr double kVacuumFloor = 1e-8;    // relative to the free stream

// A state left the admissible set (rho, p > 0, finite): names the cell, its position and when.
class NonPhysicalState : public std::runtime_error {
 public:
  NonPhysicalState(const std::string& what, mesh::Index where) : std::runtime_error(what), cell(where) {}
  mesh::Index cell;
};

// The physical time derivative of a dual-time step (run/unsteady.hpp), for the pseudo-time
// iterations: d(VQ)/dt ~ (a0 V Q + rest) / dt with V = V^(n+1), a0 = 3/2 and
// rest = -2 V^n Q^n + 1/2 V^(n-1) Q^(n-1) for BDF2 (a0 = 1, rest = -V^n Q^n for backward Euler).
// The mesh stays at x^(n+1) through the iterations, with the face speeds a_t of that step.
struct PhysicalTimeTerm {
  double dt = 0, a0 = 1;
  const std::vector<double>* volume = nullptr;      // V^(n+1)
  const std::vector<double>* face_speed = nullptr;  // a_t of the step
  std::vector<flow::State> rest;                    // per cell, as above
};

class RungeKutta4 {
 public:
  explicit RungeKutta4(flow::Residual& residual);
  // One step with time step dt[i] for cell i (all equal for a global step). Leaves q at the
  // new level; throws NonPhysicalState (q then holds the last good level).
  void step(std::vector<flow::State>& q, const std::vector<double>& dt, long iteration, bool local_steps = false);
  // Moving mesh (ALE, time-accurate): before stage k the mesh is moved to the positions
  // `positions(k, c_k, q_in, x)` gives for t^n + c_k dt (q_in: the stage's input state Q^(k-1),
  // on the mesh as it is, for a coupled body motion); the stage then uses the face speeds and volumes
  // of `ale` (the GCL-exact geometry): V^k Q^k = V^n Q^n - c_k dt R(Q^(k-1)). A failed step
  // moves the mesh back to x^n.
  using StagePositions =
      std::function<void(int stage, double c, const std::vector<flow::State>& q_in, std::vector<mesh::Vec3>& x)>;
  void set_moving_mesh(motion::AleGeometry* ale, StagePositions positions);
  // Dual time stepping: step() is then a pseudo-time step of dQ/dtau = -(R(Q) + d(VQ)/dt) / V with
  // the physical term implicit in each stage (Melson, Sanetrik & Atkins, NASA TM-109113, 1993):
  //   V (Q^(k) - Q^(0)) = -alpha_k dtau (R(Q^(k-1)) + (a0 V Q^(k) + rest) / dt),
  // stable for any dtau / dt. Null: plain time stepping.
  void set_physical_time(const PhysicalTimeTerm* term) { physical_ = term; }
  // With a physical time term: the L2 norm over cells of the density part of
  // (R(Q^(0)) + d(VQ)/dt) / V at the last step's start, the unsteady residual.
  double unsteady_residual() const { return unsteady_residual_; }
  // The residual of the last stage's start, R(Q^n), for convergence monitoring.
  const std::vector<flow::State>& first_stage_residual() const { return r0_; }
  // Cells the a-posteriori fallback fired in during the last step (each counted once).
  long fallback_cells() const { return fallback_cells_; }
  // Per cell, the steps in which the fallback fired there.
  const std::vector<int32_t>& fallback_steps() const { return fallback_steps_; }
  // Checkpoint: the per-cell fallback counts, and the residual's cells held at first order.
  void save(base::ArchiveWriter& w) const;
  void load(base::ArchiveReader& r);
  // Cells the last step set to the vacuum state.
  long vacuum_cells() const { return vacuum_cells_; }
  // The vacuum fix (see above; flow::FlowConfig::vacuum_fix switches it): true if `after`, a
  // non-physical update of the state `before`, was a vacuum cell and is now fixed.
  bool fix_if_vacuum(const flow::State& before, flow::State& after) const;

 private:
  // Cells of q outside the admissible set.
  std::vector<mesh::Index> bad_cells(const std::vector<flow::State>& q) const;
  // What went wrong in `cell` of q (the message of NonPhysicalState).
  std::string failure(const std::vector<flow::State>& q, mesh::Index cell, long iteration, int stage,
                      bool local_steps) const;
  void update(std::vector<flow::State>& q, const std::vector<double>& dt, double alpha);
  double unsteady_norm() const;  // see unsteady_residual(), from r0_ and q0_
  // Cell c's stage update with stage step s = alpha dt_c, from q0_ and r_.
  void update_cell(std::vector<flow::State>& q, mesh::Index c, double s) const;
  bool fix_vacuum(flow::State& q) const;         // the floors and the speed cap
  bool near_vacuum(const flow::State& q) const;  // density or pressure below kVacuumDensity times the free stream's

  flow::Residual& residual_;
  motion::AleGeometry* ale_ = nullptr;
  const PhysicalTimeTerm* physical_ = nullptr;
  double unsteady_residual_ = 0;
  StagePositions positions_;
  std::vector<mesh::Vec3> x_stage_;
  std::vector<flow::State> q0_, q_in_, r_, r0_;
  std::vector<double> dt_;
  double vacuum_rho_, vacuum_p_, rho_floor_, p_floor_, speed_max_;
  std::vector<int32_t> fallback_steps_;
  std::vector<char> fell_back_;  // in this step
  long fallback_cells_ = 0;
  long vacuum_cells_ = 0;
};

// dt_i = cfl V_i / lambda_i (local), or the minimum over cells of it (global); lambda_i with
// the face speeds a_t of a moving mesh if given (Residual::spectral_radius).
void time_steps(const flow::Residual& residual, const std::vector<flow::State>& q, double cfl, bool local,
                std::vector<double>& lambda, std::vector<double>& dt, const std::vector<double>* face_speed = nullptr);

}  // namespace ft::timestep
