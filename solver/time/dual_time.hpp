#pragma once
// Dual time stepping (Jameson, AIAA 91-1596, 1991): BDF2 in physical time,
//   (3 V^(n+1) Q^(n+1) - 4 V^n Q^n + V^(n-1) Q^(n-1)) / (2 dt) + R(Q^(n+1)) = 0,
// each step's implicit system solved by pseudo-time iterations: the four-stage scheme with local
// pseudo-time steps (RungeKutta4 with a PhysicalTimeTerm), or matrix-free LU-SGS (time/lu_sgs.hpp)
// with pseudo-time steps several times larger. On the coarse capsule (note case 3, dt 0.2) 40
// four-stage iterations leave the flow lagging the motion (Cm off by up to 6e-4, and an
// oscillation about trim that grows), 30 LU-SGS iterations at CFL 3 follow the note's explicit
// scheme to about 0.1 deg. The mesh moves once per step,
// to x^(n+1); AleGeometry::to_level gives the face speeds and volumes that keep the discrete GCL
// of BDF2 exact, so a uniform flow is an exact solution of every step's system. The first step
// (no level n-1) is backward Euler.
//
// The step is not limited by the smallest cell: dt resolves the motion (the note's explicit
// scheme takes ~21,000 steps per pitch period on the medium capsule mesh; here ~180 at the
// default dt 0.05), and the iterations stop when the unsteady residual has fallen
// `inner_orders` orders or after `inner_max` iterations.
#include <vector>

#include "flow/residual.hpp"
#include "motion/ale_geometry.hpp"
#include "time/lu_sgs.hpp"
#include "time/runge_kutta.hpp"

namespace ft::timestep {

enum class InnerSolver { LuSgs, RungeKutta };

struct DualTimeOptions {
  double dt = 0.05;    // physical step
  double cfl = 0.8;    // pseudo-time CFL number (local steps)
  int inner_max = 40;  // iterations per step at most
  double inner_orders = 2;
  // Freeze the limiter for each step's iterations at its values of the step's first residual
  // (Residual::freeze_limiter): the minmod switches otherwise chatter and stall the iterations.
  bool freeze_limiter = true;
  InnerSolver solver = InnerSolver::RungeKutta;
  int lu_sgs_blocks = 1;  // LuSgs's blocks
};

class DualTime {
 public:
  DualTime(flow::Residual& residual, motion::AleGeometry& ale, DualTimeOptions options);
  // One step: the mesh to x_next (level n+1), then the iterations; q holds level n on entry and
  // n+1 on return. Returns the iterations taken. Throws NonPhysicalState as RungeKutta4 does.
  int step(std::vector<flow::State>& q, const std::vector<mesh::Vec3>& x_next, long step_index);
  // Unsteady residual (RungeKutta4::unsteady_residual) of the step's first and last iteration.
  double first_residual() const { return first_; }
  double last_residual() const { return last_; }
  // Whether the last step's iterations reached the drop of inner_orders.
  bool converged() const { return converged_; }
  // Seconds spent moving the mesh's geometry (AleGeometry::to_level: geometry, swept volumes,
  // GCL volumes, wall velocities) in all steps so far: the GCL's share of the cost.
  double geometry_seconds() const { return geometry_seconds_; }
  // Checkpoint: level n-1 (and the stepper's counters).
  void save(base::ArchiveWriter& w) const;
  void load(base::ArchiveReader& r);

 private:
  flow::Residual& residual_;
  motion::AleGeometry& ale_;
  DualTimeOptions options_;
  RungeKutta4 rk_;
  PhysicalTimeTerm term_;
  std::vector<flow::State> q_prev_;  // Q^(n-1)
  std::vector<double> lambda_, dtau_;
  LuSgs lu_sgs_;
  std::vector<flow::State> r_, dq_;    // LU-SGS: R*, the update
  std::vector<mesh::Index> troubled_;  // the cells LU-SGS cut back (a distributed run's: owned ones)
  LuSgs::VacuumFix vacuum_fix_;
  double unsteady_residual(const std::vector<flow::State>& q);  // LU-SGS: R* into r_, its norm
  double first_ = 0, last_ = 0, geometry_seconds_ = 0;
  bool converged_ = false;
};

}  // namespace ft::timestep
