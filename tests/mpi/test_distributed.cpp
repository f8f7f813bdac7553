// The distributed run on two (or more) MPI ranks against the same run in one process, which every
// rank also computes: the explicit residual of each owned cell, four-stage steps, and a steady
// solution's loads. `mpiexec -n 2 mpi_tests` (ctest's mpi_2_ranks); on one rank the pieces are
// the whole mesh.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "flow/residual.hpp"
#include "io/case_file.hpp"
#include "mesh/box_mesh.hpp"
#include "parallel/halo.hpp"
#include "parallel/partition.hpp"
#include "parallel/sub_mesh.hpp"
#include "residual_fixtures.hpp"
#include "run/steady.hpp"
#include "run/unsteady.hpp"
#include "time/runge_kutta.hpp"

using namespace ft;

namespace {
int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int ranks() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// A channel of n^3 perturbed cubes, walls at z = 0 and 1 (tagged body), far field elsewhere.
mesh::TetMesh channel(int n) {
  mesh::BoxMeshSpec s;
  s.nx = s.ny = s.nz = n;
  s.perturbation = 0.2;
  s.tag = [](const mesh::Vec3& c) {
    return c.z() < 1e-12 || c.z() > 1 - 1e-12 ? int32_t(mesh::kBody) : int32_t(mesh::kFarField);
  };
  return mesh::TetMesh::build(mesh::box_mesh(s), "channel");
}

// Note case 3's flow keys at Mach 2 and 5 deg in the channel, second order.
io::Case channel_case(const std::string& steady) {
  nlohmann::ordered_json j = io::load_case(FREETRIM_SOURCE_DIR "/cases/note_case3.json").resolved;
  j["flow"]["mach"] = 2.0;
  j["flow"]["alpha_deg"] = 5.0;
  j["flow"]["reference_velocity"] = "freestream";
  j["steady"] = nlohmann::ordered_json::parse(steady);
  return io::parse_case(j.dump(), "channel");
}

// This rank's piece of the whole mesh, and its halo.
struct Distributed {
  parallel::SubMesh piece;
  parallel::Halo halo;
  explicit Distributed(const mesh::TetMesh& whole)
      : piece(parallel::extract_sub_mesh(whole, parallel::partition_cells(whole, ranks()), rank())),
        halo(MPI_COMM_WORLD, piece) {}
  // The piece's states from the whole mesh's, the ghosts left NaN (the exchange must fill them).
  std::vector<flow::State> owned_part(const std::vector<flow::State>& q) const {
    std::vector<flow::State> qs(size_t(piece.mesh.n_cells()));
    for (mesh::Index c = 0; c < piece.mesh.n_cells(); ++c) {
      qs[size_t(c)] = q[size_t(piece.global_cell[size_t(c)])];
      if (!piece.owned(c)) qs[size_t(c)].fill(NAN);
    }
    return qs;
  }
  // The largest difference over all ranks' owned cells, relative to the largest whole-mesh value.
  double difference(const std::vector<flow::State>& local, const std::vector<flow::State>& whole) const {
    double d = 0, scale = 0;
    for (const flow::State& x : whole)
      for (double v : x) scale = std::max(scale, std::abs(v));
    for (mesh::Index c = 0; c < piece.mesh.n_cells(); ++c)
      if (piece.owned(c))
        for (int k = 0; k < 5; ++k)
          d = std::max(d, std::abs(local[size_t(c)][k] - whole[size_t(piece.global_cell[size_t(c)])][k]));
    return halo.max(d / scale);
  }
};

}  // namespace

TEST(Distributed, EachOwnedCellsResidualIsTheSerialOne) {
  const mesh::TetMesh whole = channel(12);
  const io::Case c = channel_case(R"({})");
  flow::FlowConfig cfg = run::flow_config_from_case(c);
  cfg.order = 2;
  const std::vector<flow::State> q = rough_state(whole, cfg);
  std::vector<flow::State> r(q.size());
  flow::Residual serial(whole, cfg);
  serial.evaluate(q, {}, r);
  Distributed d(whole);
  std::vector<flow::State> qs = d.owned_part(q), rs(qs.size());
  d.halo.exchange(qs);
  flow::Residual local(d.piece.mesh, cfg);
  local.set_distribution(&d.halo);
  local.evaluate(qs, {}, rs);
  const double diff = d.difference(rs, r);
  if (rank() == 0)
    std::cout << ranks() << " ranks, " << whole.n_cells() << " cells; rank 0 owns " << d.piece.n_owned << " and has "
              << d.piece.n_ghosts() << " ghosts from " << d.halo.neighbours()
              << " neighbour(s); largest difference of an owned residual " << diff << " of the largest\n";
  EXPECT_LE(diff, ranks() == 1 ? 0.0 : 1e-13);
}

// Thirty four-stage steps with local time steps from the free stream: the ghosts are exchanged
// before each stage, and every owned state follows the serial run's.
TEST(Distributed, FourStageStepsFollowTheSerialRun) {
  const mesh::TetMesh whole = channel(10);
  const io::Case c = channel_case(R"({})");
  flow::FlowConfig cfg = run::flow_config_from_case(c);
  cfg.order = 2;
  Distributed d(whole);
  auto run = [&](const mesh::TetMesh& m, parallel::Distribution* dist) {
    flow::Residual residual(m, cfg);
    residual.set_distribution(dist);
    timestep::RungeKutta4 rk(residual);
    std::vector<flow::State> q(size_t(m.n_cells()), cfg.free_stream.state());
    std::vector<double> lambda(q.size()), dt(q.size());
    for (long it = 0; it < 30; ++it) {
      if (dist) dist->exchange(q);  // (time_steps reads the ghosts' states too)
      timestep::time_steps(residual, q, 0.8, true, lambda, dt);
      rk.step(q, dt, it + 1, true);
    }
    return q;
  };
  const std::vector<flow::State> serial = run(whole, nullptr), local = run(d.piece.mesh, &d.halo);
  const double diff = d.difference(local, serial);
  if (rank() == 0) std::cout << "after 30 steps, largest difference of an owned state " << diff << " of the largest\n";
  EXPECT_LE(diff, ranks() == 1 ? 0.0 : 1e-13);
}

// A steady solution converged ten orders by LU-SGS: the distributed run sweeps each piece
// separately (another path), and reaches the same loads.
TEST(Distributed, SteadyLuSgsReachesTheSerialLoads) {
  const mesh::TetMesh whole = channel(8);
  const io::Case c = channel_case(
      R"({"solver": "lu_sgs", "max_iterations": 4000, "residual_orders": 10, "first_order_iterations": 50,
          "cm_window": 1000000, "history_every": 1000000})");
  auto solve = [&](const mesh::TetMesh& m, parallel::Distribution* dist) {
    flow::Residual residual(m, run::flow_config_from_case(c));
    residual.set_distribution(dist);
    std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
    return run::solve_steady(residual, q, c);
  };
  const run::SteadyResult serial = solve(whole, nullptr);
  Distributed d(whole);
  const run::SteadyResult local = solve(d.piece.mesh, &d.halo);
  if (rank() == 0)
    std::cout << "serial: " << serial.iterations << " iterations, " << serial.residual_drop_orders << " orders, CN "
              << serial.loads.cn << "; " << ranks() << " ranks: " << local.iterations << " iterations, "
              << local.residual_drop_orders << " orders, CN " << local.loads.cn << ", difference "
              << local.loads.cn - serial.loads.cn << "\n";
  EXPECT_EQ(serial.stopped_by, "residual");
  EXPECT_EQ(local.stopped_by, "residual");
  EXPECT_NEAR(local.loads.cn, serial.loads.cn, ranks() == 1 ? 0.0 : 1e-10);
  EXPECT_NEAR(local.loads.cm, serial.loads.cm, ranks() == 1 ? 0.0 : 1e-10);
  EXPECT_GT(std::abs(serial.loads.cn), 1e-3);  // the walls carry a load
}

// A free pitch of the channel's walls (the body) about its centre, the mesh moved by the note's
// springs, from the impulsive start: the distributed run's springs, ALE geometry, loads and pitch
// follow the serial run's. With four-stage inner iterations the path is the serial one (the
// states to rounding); with LU-SGS's, each rank sweeps its own cells, another path to the same
// inner solution, which nine orders of inner convergence reach.
TEST(Distributed, AFreePitchFollowsTheSerialRun) {
  const mesh::TetMesh whole = channel(8);
  for (const char* inner : {"rk4", "lu_sgs"}) {
    nlohmann::ordered_json j = channel_case(R"({})").resolved;
    j["geometry"]["center_of_gravity"] = {0.5, 0.5, 0.5};
    j["dynamics"]["mode"] = "free";
    j["dynamics"]["inner_solver"] = inner;
    const bool lu = std::string(inner) == "lu_sgs";
    j["dynamics"]["inner_iterations"] = lu ? 400 : 20;
    if (lu) j["dynamics"]["inner_orders"] = 9;  // (the inner solution, whatever the path)
    j["dynamics"]["max_steps"] = 6;
    j["dynamics"]["fields_every"] = 0;
    j["dynamics"]["rigid_core_radius"] = 0;
    const io::Case c = io::parse_case(j.dump(), "channel");
    auto solve = [&](const mesh::TetMesh& m0, parallel::Distribution* dist) {
      mesh::TetMesh m = m0;
      flow::Residual residual(m, run::flow_config_from_case(c));
      residual.set_distribution(dist);
      std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
      const run::UnsteadyResult r = run::run_unsteady(residual, m, q, c, {});
      return std::make_pair(r, q);
    };
    const auto [serial, q_serial] = solve(whole, nullptr);
    Distributed d(whole);
    const auto [local, q_local] = solve(d.piece.mesh, &d.halo);
    const double diff = d.difference(q_local, q_serial);
    if (rank() == 0)
      std::cout << inner << " inner iterations, " << serial.steps << " steps: alpha " << std::setprecision(12)
                << serial.alpha_deg << " deg serial, " << local.alpha_deg << " on " << ranks()
                << " ranks; largest difference of an owned state " << std::setprecision(3) << diff << "\n";
    EXPECT_EQ(local.steps, serial.steps);
    EXPECT_GT(std::abs(serial.alpha_deg - c.flow.alpha_deg), 1e-3);  // the walls pitched
    EXPECT_NEAR(local.alpha_deg, serial.alpha_deg, ranks() == 1 ? 0.0 : lu ? 1e-9 : 1e-12);
    EXPECT_LE(diff, ranks() == 1 ? 0.0 : lu ? 1e-7 : 1e-12);
  }
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (rank() != 0) {  // one rank reports; every rank's failures set its exit status
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  int any = failed;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
