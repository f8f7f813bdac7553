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
      "steady": {"solver": ")" + solver + R"(", "max_iterations": 20000, "residual_orders": 11,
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
