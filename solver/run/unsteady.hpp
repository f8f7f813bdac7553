#pragma once
// The time-accurate coupled run: the free oscillation of the note (the body pitches under its
// aerodynamic moment and the artificial damping until eq. 13 says it has trimmed) or a prescribed
// sinusoidal pitching theta(t) = A sin(omega t) (verification). The free stream stays at the
// initial angle alpha_0; the body turns about the centre of gravity, alpha = alpha_0 + theta.
//
// One step (JST four-stage Runge-Kutta, global dt from flow.cfl): before stage k the pitch state
// is advanced to the stage with the moment of stage k-1 (dynamics/pitch.hpp), the body nodes are
// turned to theta_k and the interior follows by the spring analogy (or the whole mesh turns), the
// ALE geometry gives the GCL-exact face speeds and volumes (motion/ale_geometry.hpp), and the flow
// stage is taken on that geometry. After the step every cell is checked: an inverted one stops
// the run naming the cell, its position and the angle.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "flow/residual.hpp"
#include "io/case_file.hpp"

namespace ft::run {

struct UnsteadyRow {
  long step;
  double t, alpha_deg, omega, cm, ca, cn;
  double dcm_dt;  // eq. 13's windowed rate (NaN until the window is full)
  bool criterion;
  double gcl_residual;
};

struct UnsteadyResult {
  std::string stopped_by;  // "criterion", "max_steps"
  long steps = 0;
  double t = 0, alpha_deg = 0, cm = 0;
  double wall_seconds = 0, flow_seconds = 0, motion_seconds = 0;
  double max_gcl_residual = 0;
};

class MeshInverted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// q holds the start (the steady solution at alpha_0) and the result; m is the mesh residual was
// built on (it moves).
UnsteadyResult run_unsteady(flow::Residual& residual, mesh::TetMesh& m, std::vector<flow::State>& q,
                            const io::Case& c, const std::function<void(const UnsteadyRow&)>& row);

}  // namespace ft::run
