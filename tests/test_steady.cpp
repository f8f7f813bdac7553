// Steady solutions (run/steady.hpp): the four-stage scheme and LU-SGS reach the same converged
// state, LU-SGS in far fewer iterations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "io/case_file.hpp"
#include "mesh/box_mesh.hpp"
#include "run/steady.hpp"

using namespace ft;

namespace {
// A Mach 2 stream at 5 deg through a unit box with walls at z = 0 and z = 1: compression at one
// wall, expansion at the other.
mesh::TetMesh channel() {
  mesh::BoxMeshSpec s;
  s.nx = s.ny = s.nz = 6;
  s.perturbation = 0.3;
  s.tag = [](const mesh::Vec3& c) {
    return c.z() < 1e-12 || c.z() > 1 - 1e-12 ? int32_t(mesh::kBody) : int32_t(mesh::kFarField);
  };
  return mesh::TetMesh::build(mesh::box_mesh(s), "channel");
}

run::SteadyResult solve(const std::string& solver, std::vector<flow::State>& q) {
  const io::Case c = io::parse_case(R"({"name": "channel", "geometry": {"body": "capsule"},
      "mesh": {"level": "coarse"}, "flow": {"mach": 2.0, "alpha_deg": 5.0, "reference_velocity": "freestream", "order": 1},
      "steady": {"solver": ")" + solver +
                                        R"(", "max_iterations": 20000, "residual_orders": 11,
                 "first_order_iterations": 0, "cm_window": 1000000}})",
                                    "test_steady");
  static const mesh::TetMesh m = channel();
  flow::Residual residual(m, run::flow_config_from_case(c));
  q.assign(size_t(m.n_cells()), residual.config().free_stream.state());
  return run::solve_steady(residual, q, c);
}
}  // namespace

TEST(Steady, LuSgsReachesTheFourStageSchemesStateInFewerIterations) {
  std::vector<flow::State> q_rk, q_lu;
  const run::SteadyResult rk = solve("rk4", q_rk), lu = solve("lu_sgs", q_lu);
  EXPECT_EQ(rk.stopped_by, "residual");
  EXPECT_EQ(lu.stopped_by, "residual");
  double diff = 0, scale = 0;
  for (size_t c = 0; c < q_rk.size(); ++c)
    for (int k = 0; k < 5; ++k) {
      diff = std::max(diff, std::abs(q_rk[c][k] - q_lu[c][k]));
      scale = std::max(scale, std::abs(q_rk[c][k]));
    }
  std::cout << "RK4 " << rk.iterations << " iterations, LU-SGS " << lu.iterations
            << ", largest difference of the states " << diff / scale << " (relative), CN " << rk.loads.cn << "\n";
  EXPECT_LT(diff, 1e-8 * scale);
  EXPECT_LT(3 * lu.iterations, rk.iterations) << "LU-SGS " << lu.iterations << ", RK4 " << rk.iterations;
  EXPECT_NEAR(lu.loads.cn, rk.loads.cn, 1e-8);
  EXPECT_GT(std::abs(rk.loads.cn), 1e-3);  // the walls carry a load: the state is not the free stream
}

namespace {
run::SteadyResult solve_case(const std::string& steady_keys, const std::string& flow_keys,
                             std::vector<flow::State>& q) {
  const io::Case c = io::parse_case(R"({"name": "channel", "geometry": {"body": "capsule"},
      "mesh": {"level": "coarse"}, "flow": {"mach": 2.0, "alpha_deg": 5.0, "reference_velocity": "freestream", )" +
                                        flow_keys + R"(}, "steady": {"max_iterations": 20000, "cm_window": 1000000, )" +
                                        steady_keys + "}}",
                                    "test_steady");
  static const mesh::TetMesh m = channel();
  flow::Residual residual(m, run::flow_config_from_case(c));
  q.assign(size_t(m.n_cells()), residual.config().free_stream.state());
  return run::solve_steady(residual, q, c);
}

double largest_relative_difference(const std::vector<flow::State>& a, const std::vector<flow::State>& b) {
  double diff = 0, scale = 0;
  for (size_t c = 0; c < a.size(); ++c)
    for (int k = 0; k < 5; ++k)
      diff = std::max(diff, std::abs(a[c][k] - b[c][k])), scale = std::max(scale, std::abs(a[c][k]));
  return diff / scale;
}
}  // namespace

// Newton-Krylov steps reach LU-SGS's converged state, in a fraction of its iterations, and at
// second order with Venkatakrishnan's limiter live (never frozen) the residual still falls to
// machine level: the scheme is differentiable enough for Newton's method.
TEST(Steady, NewtonKrylovConvergesToMachineLevel) {
  std::vector<flow::State> q_lu, q_nk;
  const std::string first = R"("order": 1)";
  const run::SteadyResult lu =
      solve_case(R"("solver": "lu_sgs", "residual_orders": 11, "first_order_iterations": 0)", first, q_lu);
  const run::SteadyResult nk =
      solve_case(R"("solver": "newton", "residual_orders": 11, "first_order_iterations": 0)", first, q_nk);
  std::cout << "first order: LU-SGS " << lu.iterations << " iterations, Newton-Krylov " << nk.iterations << " ("
            << nk.seconds << " s), largest difference " << largest_relative_difference(q_lu, q_nk) << "\n";
  EXPECT_EQ(nk.stopped_by, "residual");
  EXPECT_LT(largest_relative_difference(q_lu, q_nk), 1e-9);
  EXPECT_LT(4 * nk.iterations, lu.iterations);

  const std::string second =
      R"("order": 2, "limiter": "venkatakrishnan", "limiter_scope": "cell", "velocity_limiting": "vector")";
  std::vector<flow::State> q2;
  const run::SteadyResult nk2 = solve_case(
      R"("solver": "newton", "residual_orders": 10, "first_order_iterations": 50, "freeze_limiter_after": 0)", second,
      q2);
  std::cout << "second order, Venkatakrishnan live: Newton-Krylov " << nk2.iterations << " iterations, "
            << nk2.residual_drop_orders << " orders, " << nk2.seconds << " s\n";
  for (const auto& h : nk2.history)
    if (h.linear_iterations > 0)
      std::cout << "  it " << h.iteration << " res " << h.residual_rho << " CN " << h.cn << " GMRES "
                << h.linear_iterations << " CFL " << h.cfl << "\n";
  EXPECT_EQ(nk2.stopped_by, "residual");
  EXPECT_GE(nk2.residual_drop_orders, 10.0);
}

// Where the limiter is to be frozen, Newton's steps wait for the freeze however far the residual
// has fallen before it (a limiter that switches under the steps stalls them), and then converge.
TEST(Steady, NewtonStepsWaitForTheLimitersFreeze) {
  const std::string second =
      R"("order": 2, "limiter": "venkatakrishnan", "limiter_scope": "cell", "velocity_limiting": "vector")";
  std::vector<flow::State> q;
  const run::SteadyResult nk = solve_case(R"("solver": "newton", "residual_orders": 10, "first_order_iterations": 50,
      "newton_after_orders": 1, "freeze_limiter_after": 120)",
                                          second, q);
  long first_newton = 0;
  for (const auto& h : nk.history)
    if (h.linear_iterations > 0 && first_newton == 0) first_newton = h.iteration;
  std::cout << "first Newton step at iteration " << first_newton << " of " << nk.iterations << ", "
            << nk.residual_drop_orders << " orders\n";
  EXPECT_GT(first_newton, 120);  // (the residual had fallen 1 order long before)
  EXPECT_EQ(nk.stopped_by, "residual");
  EXPECT_GE(nk.residual_drop_orders, 10.0);
}
