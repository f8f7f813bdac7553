#pragma once
// The two time schemes of a motion run (dynamics.time_integration), each one step at a time on
// the run's shared state (run/unsteady_run.hpp), each with its own part of the checkpoint:
// - DualTimeSteps: BDF2 with pseudo-time iterations (time/dual_time.hpp); the mesh moves once per
//   step, to the body's angle at t^(n+1) predicted with the moments of levels n and n-1
//   (dynamics::pitch_step);
// - ExplicitSteps: the note's four-stage Runge-Kutta with the global dt of flow.cfl; before stage
//   k the pitch is advanced to the stage with the moment of stage k-1 (dynamics::pitch_stage),
//   and the mesh follows it stage by stage.
#include <vector>

#include "time/dual_time.hpp"
#include "time/runge_kutta.hpp"
#include "unsteady_run.hpp"

namespace ft::run {

// What a step's flow solve did: its pseudo-time iterations and the orders the unsteady residual
// fell in them (explicit: 1 and 0).
struct StepSolve {
  int inner_iterations;
  double inner_drop_orders;
};

class StepScheme : public SchemeState {
 public:
  // Advances run.q, the mesh, run.s and run.t from step n to n + 1.
  virtual StepSolve step(long n) = 0;
};

class DualTimeSteps : public StepScheme {
 public:
  explicit DualTimeSteps(UnsteadyRun& run);
  StepSolve step(long n) override;
  void save(base::ArchiveWriter& w) const override;
  void load(base::ArchiveReader& r) override;

 private:
  UnsteadyRun& run_;
  timestep::DualTime dual_;
  std::vector<mesh::Vec3> x_next_;
  double cm_prev_;  // the moment of the level before (the body was at rest before the release)
};

class ExplicitSteps : public StepScheme {
 public:
  explicit ExplicitSteps(UnsteadyRun& run);
  StepSolve step(long n) override;
  void save(base::ArchiveWriter& w) const override { rk_.save(w); }
  void load(base::ArchiveReader& r) override { rk_.load(r); }

 private:
  UnsteadyRun& run_;
  timestep::RungeKutta4 rk_;
  dynamics::PitchState s0_, stage_;  // the step's start, and the stage the mesh is at
  double omega_prev_ = 0, cm_prev_ = 0;
  std::vector<double> lambda_, dt_;
};

}  // namespace ft::run
