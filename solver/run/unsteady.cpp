#include "unsteady.hpp"

#include <memory>

#include "io/checkpoint.hpp"
#include "run/steady.hpp"
#include "step_schemes.hpp"

namespace ft::run {

nlohmann::ordered_json checkpoint_case(const std::string& path) {
  io::CheckpointReader rd(path);
  std::string text;
  rd.get("run.case", text);
  const auto j = nlohmann::ordered_json::parse(text, nullptr, false);
  if (!j.is_object()) rd.bad("run.case", "not the JSON object of a case");
  return j;
}

motion::SpringAnalogy spring_analogy(const mesh::TetMesh& m, const CaseOptions& c) {
  const motion::SpringModel model = c.dynamics.spring_model == SpringModelKind::Note ? motion::SpringModel::Note
                                    : c.dynamics.spring_model == SpringModelKind::Torsional
                                        ? motion::SpringModel::Torsional
                                        : motion::SpringModel::Linear;
  return motion::SpringAnalogy(m, model, mesh::kBody, c.dynamics.spring_iterations, c.dynamics.stiffness_interval,
                               {c.geometry.center_of_gravity, c.dynamics.rigid_core_radius});
}

timestep::DualTimeOptions dual_time_options(const CaseOptions& c) {
  timestep::DualTimeOptions o;
  o.dt = c.dynamics.time_step;
  o.solver = c.dynamics.inner_solver == InnerSolverKind::LuSgs ? timestep::InnerSolver::LuSgs
                                                               : timestep::InnerSolver::RungeKutta;
  o.cfl = c.dynamics.inner_cfl > 0                   ? c.dynamics.inner_cfl
          : o.solver == timestep::InnerSolver::LuSgs ? 10.0
                                                     : c.flow.cfl;
  o.inner_max = c.dynamics.inner_iterations;
  o.inner_orders = c.dynamics.inner_orders;
  o.freeze_limiter = c.dynamics.inner_limiter == InnerLimiter::Frozen;
  o.lu_sgs_blocks = c.dynamics.lu_sgs_blocks;
  return o;
}

dynamics::PitchRun pitch_run_from_case(const CaseOptions& c) {
  const flow::FreeStream fs = flow_config_from_case(c).free_stream;
  return {fs.speed(),
          fs.dynamic_pressure(),
          c.dynamics.inertia,
          c.dynamics.damping,
          c.dynamics.mode == BodyMotion::Prescribed,
          c.dynamics.prescribed_omega};
}

UnsteadyResult run_unsteady(flow::Residual& residual, mesh::TetMesh& m, std::vector<flow::State>& q,
                            const CaseOptions& c, const std::function<void(const UnsteadyRow&)>& row,
                            const Checkpointing& checkpoints) {
  UnsteadyRun run(residual, m, q, c, row, checkpoints);
  std::unique_ptr<StepScheme> scheme;
  if (c.dynamics.time_integration == TimeIntegration::DualTime)
    scheme = std::make_unique<DualTimeSteps>(run);
  else
    scheme = std::make_unique<ExplicitSteps>(run);
  for (long n = run.start(*scheme); n < c.dynamics.max_steps; ++n) {
    const StepSolve solve = scheme->step(n);
    if (run.finish_step(n, solve.inner_iterations, solve.inner_drop_orders)) break;
    if (run.after_step(n + 1, *scheme)) break;
  }
  return run.finish(*scheme);
}

}  // namespace ft::run
