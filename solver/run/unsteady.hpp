#pragma once
// The time-accurate coupled run: the free oscillation of the note (the body pitches under its
// aerodynamic moment and the artificial damping until eq. 13, or the settling band, says it has
// trimmed) or a prescribed
// sinusoidal pitching theta(t) = A sin(omega t) (verification). The free stream stays at the
// initial angle alpha_0; the body turns about the centre of gravity, alpha = alpha_0 + theta.
//
// Two schemes (dynamics.time_integration):
// - explicit, the note's: one step is the JST four-stage Runge-Kutta with the global dt of
//   flow.cfl; before stage k the pitch state is advanced to the stage with the moment of stage
//   k-1 (dynamics/pitch.hpp), the body nodes are turned to theta_k and the interior follows by
//   the spring analogy (or the whole mesh turns), the ALE geometry gives the GCL-exact face speeds
//   and volumes (motion/ale_geometry.hpp), and the flow stage is taken on that geometry;
// - dual_time: BDF2 with steps of dynamics.time_step, far larger than the explicit scheme's
//   (whose step the smallest cell sets), each solved by pseudo-time iterations on the mesh moved
//   once to the step's end.
// Each is a step scheme (run/step_schemes.hpp) on the run's shared state (run/unsteady_run.hpp);
// after each step every cell is checked: an inverted one stops the run naming the cell, its
// position and the angle.
#include <cmath>
#include <csignal>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/pitch_derivatives.hpp"
#include "flow/residual.hpp"
#include "base/case_options.hpp"
#include "io/checkpoint.hpp"
#include "motion/spring_analogy.hpp"
#include "time/dual_time.hpp"

namespace ft::run {

// The spring analogy and the dual-time stepper's options of case c's dynamics keys (the run and
// the bench build theirs here).
motion::SpringAnalogy spring_analogy(const mesh::TetMesh& m, const CaseOptions& c);
timestep::DualTimeOptions dual_time_options(const CaseOptions& c);
// What the pitch derivatives of a run of case c need of it (dynamics/pitch_derivatives.hpp).
dynamics::PitchRun pitch_run_from_case(const CaseOptions& c);

struct UnsteadyRow {
  long step;
  double t, alpha_deg, omega, cm, ca, cn;
  double dcm_dt;                       // eq. 13's windowed rate (NaN until the window is full)
  double band_deg, band_mean_deg;      // alpha's max - min and mean over dynamics.trim_band_time (NaN before)
  double fit_trim_deg, fit_swing_deg;  // the fitted oscillator's trim and the swing it predicts (NaN before)
  bool criterion;
  double gcl_residual;
  int inner_iterations;      // dual time: pseudo-time iterations of the step (explicit: 1)
  double inner_drop_orders;  // dual time: orders the unsteady residual fell in them (explicit: 0)
};

struct UnsteadyResult {
  std::string stopped_by;  // "criterion", "limit_cycle", "max_steps", "interrupted"
  long resumed_from = -1;  // the checkpoint's step, if resumed
  long steps = 0;
  double t = 0, alpha_deg = 0, cm = 0;
  double band_width_deg = NAN, band_mean_deg = NAN;  // the last step's settling band (pitch.hpp)
  double fit_trim_deg = NAN, fit_swing_deg = NAN;    // the last step's fitted oscillator (oscillator_fit.hpp)
  // Over the last dynamics.limit_cycle_periods periods (dynamics/limit_cycle.hpp; NaN before):
  // alpha's time mean, the mean half swing, the mean period.
  double cycle_mean_deg = NAN, cycle_amplitude_deg = NAN, cycle_period = NAN;
  // The split of the wall time: the flow (residuals, updates), the mesh motion (springs, ALE
  // geometry and GCL), the dynamics (the moment of each level or stage, and the pitch update),
  // the output (history rows, fields, checkpoints). flow = wall - the others.
  double wall_seconds = 0, flow_seconds = 0, motion_seconds = 0, dynamics_seconds = 0, output_seconds = 0;
  double max_gcl_residual = 0;
  long inner_iterations = 0;     // dual time: pseudo-time iterations in all
  int inner_max = 0;             // most in one step
  long inner_not_converged = 0;  // steps that used dynamics.inner_iterations without the drop
};

// Checkpoints of the run (io/checkpoint.hpp): written after the step that completes each `every`
// steps, at the end, and when *stop becomes non-zero (a SIGINT or SIGTERM handler's flag; the run
// then returns, stopped_by "interrupted"). With resume the run continues from `path` as if it had
// never stopped: the same history, bit for bit.
struct Checkpointing {
  std::string path;       // empty: none
  std::string case_echo;  // the resolved case (io::Case::resolved, as JSON text): the first section
  long every = 0;         // 0: only at the end and on a stop
  bool resume = false;
  const volatile std::sig_atomic_t* stop = nullptr;
  std::function<void(io::CheckpointWriter&)> save_extra;  // the caller's own state
  std::function<void(io::CheckpointReader&)> load_extra;
};

class MeshInverted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The resolved case (io::Case::resolved) of the run that wrote the checkpoint at path, its first
// section: what a resume compares with the case it is given. Throws io::CheckpointError.
nlohmann::ordered_json checkpoint_case(const std::string& path);

// q holds the start (the steady solution at alpha_0) and the result; m is the mesh residual was
// built on (it moves).
UnsteadyResult run_unsteady(flow::Residual& residual, mesh::TetMesh& m, std::vector<flow::State>& q,
                            const CaseOptions& c, const std::function<void(const UnsteadyRow&)>& row,
                            const Checkpointing& checkpoints = {});

}  // namespace ft::run
