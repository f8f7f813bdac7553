#pragma once
// The state of a time-accurate run that every time scheme shares (run/unsteady.hpp): the body's
// pitch, the mesh motion, the loads, the trim criteria, the counters and timings, and the run's
// section of the checkpoint. A step scheme (run/step_schemes.hpp) advances q, the mesh and the
// pitch by one step; UnsteadyRun then checks the cells, takes the loads, feeds the criteria and
// writes the row (finish_step) and the checkpoint (after_step).
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "base/archive.hpp"
#include "dynamics/limit_cycle.hpp"
#include "dynamics/oscillator_fit.hpp"
#include "dynamics/pitch.hpp"
#include "flow/loads.hpp"
#include "motion/ale_geometry.hpp"
#include "unsteady.hpp"

namespace ft::run {

// A time scheme's own part of the checkpoint, after the run's.
class SchemeState {
 public:
  virtual ~SchemeState() = default;
  virtual void save(base::ArchiveWriter& w) const = 0;
  virtual void load(base::ArchiveReader& r) = 0;
};

class UnsteadyRun {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t_start_;  // first: the wall time counts the set-up

 public:
  UnsteadyRun(flow::Residual& residual, mesh::TetMesh& m, std::vector<flow::State>& q, const CaseOptions& c,
              const std::function<void(const UnsteadyRow&)>& row, const Checkpointing& checkpoints);

  // Loads of state s on the mesh as it is: Cm (about the centre of gravity, invariant under the
  // pitch), CA and CN in the turned body axes.
  flow::Loads loads(const std::vector<flow::State>& s, double theta);
  // The mesh's nodes for the body turned by theta (and the limiter's body axes with them).
  void place(double theta, std::vector<mesh::Vec3>& x);
  // The prescribed pitching's state at time tk.
  dynamics::PitchState prescribed(double tk) const;

  // The start of the motion: from the checkpoint (returns its step) or from the steady start
  // (writes step 0's checkpoint, returns 0).
  long start(SchemeState& scheme);
  // After step n (the mesh and q at the new level): the cell check, the loads, eq. 13 (or the
  // band, or the fit) and the limit cycle, the row; true when a criterion stops the run.
  bool finish_step(long n, int inner_iterations, double inner_drop_orders);
  // After a finished step: a checkpoint when due; true when a stop request ends the run.
  bool after_step(long steps_done, const SchemeState& scheme);
  // The result, with the final checkpoint written unless the run was interrupted.
  UnsteadyResult finish(const SchemeState& scheme);

  // What the schemes advance and read.
  flow::Residual& residual;
  mesh::TetMesh& m;
  std::vector<flow::State>& q;
  const CaseOptions& c;
  const bool free;  // the body pitches under its moment (else the prescribed motion)
  const dynamics::PitchParameters pitch;
  motion::AleGeometry ale;
  dynamics::PitchState s;  // the pitch at time t
  double t = 0;
  flow::Loads l;  // of q at t
  UnsteadyResult out;
  double motion_seconds = 0;

 private:
  void write_checkpoint(long steps_done, const SchemeState& scheme);
  // This process's checkpoint, written and closed but not yet in place (CheckpointWriter::publish).
  io::CheckpointWriter write_checkpoint_file(long steps_done, const SchemeState& scheme);
  long read_checkpoint(SchemeState& scheme);

  const std::function<void(const UnsteadyRow&)>& row_;
  const Checkpointing& checkpoints_;
  const bool rigid_;
  const std::vector<mesh::Vec3> x0_;
  motion::SpringAnalogy springs_;
  std::vector<double> p_wall_;
  dynamics::TrimCriterion criterion_;
  dynamics::FittedTrim fitted_;
  dynamics::LimitCycle cycle_;
  std::string kind_;           // what a checkpoint's run must be to resume this one
  double seconds_before_ = 0;  // wall seconds of the runs before a resume
};

}  // namespace ft::run
