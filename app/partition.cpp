#include "partition.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "io/output_file.hpp"
#include "parallel/partition.hpp"
#include "parallel/partition_stats.hpp"
#include "run/steady.hpp"

namespace ft::app {

namespace {
// The model's network: an InfiniBand HDR cluster, 64 ranks a node sharing the node's 25 GB/s,
// every rank exchanging at once (no credit for the faster exchanges within a node).
constexpr double kLatency = 2e-6;             // s per message
constexpr double kRankBandwidth = 25e9 / 64;  // bytes/s per rank
constexpr double kStateBytes = 5 * 8;         // one cell's conserved state
constexpr int kReductionsPerIteration = 4;    // residual norm, loads, troubled cells, held cells
constexpr int kExchangesPerIteration = 1;     // the new states after each LU-SGS update

struct Model {
  double compute, communicate, efficiency;
};
// One iteration on the slowest rank: w per computed cell (owned and ghost), one message each way
// per neighbour and exchange, the states both ways, and the reductions' log2(P) latencies.
Model model(double w, double n_per_part, double owned_plus_ghosts, double neighbours, double states, int parts) {
  Model m;
  m.compute = w * owned_plus_ghosts;
  m.communicate = kExchangesPerIteration * (2 * neighbours * kLatency + states * kStateBytes / kRankBandwidth) +
                  kReductionsPerIteration * 2 * std::log2(double(parts)) * kLatency;
  m.efficiency = w * n_per_part / (m.compute + m.communicate);
  return m;
}
}  // namespace

nlohmann::ordered_json run_partition(const std::string& level, const std::vector<int>& parts,
                                     const std::string& case_path, const std::string& markdown) {
  const mesh::TetMesh m =
      mesh::TetMesh::build(meshgen::generate_mesh(io::reference_capsule_case(level)), "capsule " + level);
  const double nc = m.n_cells();
  // The partitions first: a part count the mesh cannot hold stops here, before the timing.
  std::vector<std::vector<int>> partitions;
  for (int p : parts) partitions.push_back(parallel::partition_cells(m, p));
  // w: this machine's seconds per cell of one steady LU-SGS iteration on one thread.
  nlohmann::ordered_json j = io::load_case(case_path).resolved;
  j["steady"]["solver"] = "lu_sgs";
  j["steady"]["max_iterations"] = 10;
  j["steady"]["history_every"] = 1000000;
  j["steady"]["first_order_iterations"] = 0;  // the second-order operator's cost
  const io::Case c = io::parse_case(j.dump(), case_path);
  double w = 0;
  {
    omp_set_num_threads(1);
    flow::Residual residual(m, run::flow_config_from_case(c));
    std::vector<flow::State> q(size_t(m.n_cells()), residual.config().free_stream.state());
    std::streambuf* out = std::cout.rdbuf(nullptr);  // the solver's own lines
    const run::SteadyResult r = run::solve_steady(residual, q, c);
    std::cout.rdbuf(out);
    w = r.seconds / double(r.iterations) / nc;
  }
  nlohmann::ordered_json res{
      {"name", "partition"},   {"level", level},        {"cells", m.n_cells()},

      {"seconds_per_cell", w}, {"latency_s", kLatency}, {"rank_bandwidth_bytes_per_s", kRankBandwidth}};
  std::string part_list;
  for (int p : parts) {
    if (!part_list.empty()) part_list += ',';
    part_list += std::to_string(p);
  }
  std::ostringstream md;
  md << "| parts | cells per part (mean / largest) | ghosts per owned cell | computed cells, largest over mean | "
        "neighbours (mean / largest) | states sent per exchange (mean) | modelled efficiency |\n"
     << "|---|---|---|---|---|---|---|\n";
  std::printf("%s capsule mesh, %d cells; one LU-SGS iteration of %s: %.3g s per cell on one thread\n", level.c_str(),
              m.n_cells(), case_path.c_str(), w);
  std::printf(
      "  parts  cells/part (mean, max)  ghosts/owned  work max/mean  neighbours (mean, max)  sent  efficiency\n");
  // The ghosts' growth with the part's size, fitted as ghosts = C n^(2/3) (a part's surface).
  double c_fit = 0, c_face = 0;  // all ghosts, face ghosts
  int max_neighbours = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const int p = parts[i];
    const parallel::PartitionStats s = parallel::partition_stats(m, partitions[i], p);
    const double n = s.mean_owned();
    long worst = 0, worst_states = 0;
    for (const parallel::PartStats& ps : s.per_part)
      worst = std::max(worst, ps.owned + ps.face_ghosts), worst_states = std::max(worst_states, ps.sent + ps.ghosts);
    const Model e = model(w, n, double(worst), s.max_neighbours(), double(worst_states), p);
    double face_ratio = 0;
    for (const parallel::PartStats& ps : s.per_part) face_ratio += double(ps.face_ghosts) / double(ps.owned) / p;
    c_fit += s.mean_ghost_ratio() * n / std::pow(n, 2.0 / 3.0) / double(parts.size());
    c_face += face_ratio * n / std::pow(n, 2.0 / 3.0) / double(parts.size());
    max_neighbours = std::max(max_neighbours, s.max_neighbours());
    std::printf("  %5d  %10.0f %8ld  %12.3f  %13.3f  %10.1f %6d  %9.0f  %9.3f\n", p, n, s.max_owned(),
                s.mean_ghost_ratio(), s.work_imbalance(), s.mean_neighbours(), s.max_neighbours(), s.mean_sent(),
                e.efficiency);
    res["partitions"].push_back({{"parts", p},
                                 {"mean_owned", n},
                                 {"max_owned", s.max_owned()},
                                 {"ghosts_per_owned", s.mean_ghost_ratio()},
                                 {"work_imbalance", s.work_imbalance()},
                                 {"mean_neighbours", s.mean_neighbours()},
                                 {"max_neighbours", s.max_neighbours()},
                                 {"mean_sent", s.mean_sent()},
                                 {"efficiency", e.efficiency}});
    char row[256];
    std::snprintf(row, sizeof row, "| %d | %.0f / %ld | %.3f | %.3f | %.1f / %d | %.0f | %.3f |\n", p, n, s.max_owned(),
                  s.mean_ghost_ratio(), s.work_imbalance(), s.mean_neighbours(), s.max_neighbours(), s.mean_sent(),
                  e.efficiency);
    md << row;
  }
  // Extrapolated: n cells per part, C n^(2/3) ghosts, the most neighbours measured, METIS's 3 %.
  std::printf(
      "  ghosts ~ %.2f n^(2/3), face ghosts ~ %.2f n^(2/3) (fitted); extrapolated efficiency (this "
      "machine's w, and w / 2):\n",
      c_fit, c_face);
  std::ostringstream md2;
  md2 << "| cells | ranks | cells per rank | ghosts per owned cell | ghosts' share | network's share | efficiency | "
         "efficiency, twice as fast a core |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  res["ghost_fit_c"] = c_fit;
  res["face_ghost_fit_c"] = c_face;
  for (const double cells : {1e7, 1e8})
    for (const int p : {64, 512, 4096}) {
      const double n = cells / p, g = c_fit * std::pow(n, 2.0 / 3.0), fg = c_face * std::pow(n, 2.0 / 3.0);
      const Model e1 = model(w, n, 1.03 * (n + fg), max_neighbours, 2 * g, p);
      const Model e2 = model(w / 2, n, 1.03 * (n + fg), max_neighbours, 2 * g, p);
      std::printf("    %.0e cells on %4d ranks: %9.0f cells each, ghosts %.3f, efficiency %.3f (%.3f)\n", cells, p, n,
                  g / n, e1.efficiency, e2.efficiency);
      res["extrapolated"].push_back({{"cells", cells},
                                     {"ranks", p},
                                     {"ghosts_per_owned", g / n},
                                     {"efficiency", e1.efficiency},
                                     {"efficiency_half_w", e2.efficiency}});
      const double total = e1.compute + e1.communicate;
      const double ghost_share = w * 1.03 * fg / total, network_share = e1.communicate / total;
      res["extrapolated"].back()["ghost_share"] = ghost_share;
      res["extrapolated"].back()["network_share"] = network_share;
      char row[220];
      std::snprintf(row, sizeof row, "| %.0e | %d | %.0f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", cells, p, n, g / n,
                    ghost_share, network_share, e1.efficiency, e2.efficiency);
      md2 << row;
    }
  if (!markdown.empty()) {
    std::ostringstream doc;
    doc << "# Distributed runs: partitions and a scaling model\n\n"
        << "Generated by `freetrim partition --level " << level << " --parts " << part_list << " --markdown "
        << markdown << "`\n(`make scaling-doc`): this mesh's partitions, this machine's speed and an assumed network. "
        << "The\nmeasured speed-up of the distributed steady iteration on the ranks of one machine is\n"
        << "`mpiexec -n 2 build/bin/freetrim bench --level fine`'s (docs/findings/); runs use\n"
        << "`mpiexec -n N build/bin/freetrim run CASE` (README).\n\n"
        << "## What a rank computes\n\n"
        << "METIS (multilevel k-way, on the cells' face graph) gives each rank its cells. A rank's piece adds\n"
        << "ghost cells: the face neighbours of its owned cells (face ghosts) and every cell that shares a node\n"
        << "with an owned cell or a face ghost. Every value an owned cell's residual reads (its neighbours'\n"
        << "states, the nodal averages of eqs. 8-9 at its faces' nodes, the limiter's bounds of its face\n"
        << "neighbours) is then computed from cells the piece holds, and the owned residuals are the serial\n"
        << "ones to rounding (`Partition.*`, `mpi_tests`). The piece computes the limiter of its owned cells\n"
        << "and face ghosts, and the fluxes of its owned cells' faces; the ghosts take their owners' states\n"
        << "before each evaluation: one message each way per neighbour. LU-SGS sweeps each piece's owned\n"
        << "cells: a block-Jacobi coupling between pieces that changes the iteration's path, not its fixed\n"
        << "point.\n\n"
        << "## The partitions of the " << level << " mesh (" << m.n_cells() << " cells)\n\n"
        << "Ghosts per owned cell and neighbours are means over the parts; computed cells, the largest piece's\n"
        << "owned cells and face ghosts over the mean owned (the limiter computed twice and METIS's imbalance\n"
        << "together); states sent, one rank's per exchange.\n\n"
        << md.str() << "\n## The model\n\n"
        << "One LU-SGS iteration on the slowest rank takes w (owned cells + face ghosts) to compute, with w = "
        << std::setprecision(3) << w << " s\nper cell measured here (one thread, the flow keys of " << case_path
        << ", second order), and " << kExchangesPerIteration << " exchange of "
        << "states (one message each way per\nneighbour at " << kLatency * 1e6 << " us latency, " << kStateBytes
        << " bytes per state at " << kRankBandwidth / 1e9 << " GB/s per rank: an InfiniBand HDR node's\n25 GB/s shared "
        << "by 64 ranks, all exchanging at once) and " << kReductionsPerIteration
        << " reductions of 2 log2(P) latencies\neach. The efficiency is w N / P over that time. Beyond the measured "
        << "partitions the ghosts per part\ngrow as C n^(2/3) (n cells per part; C = " << c_fit << " for all ghosts, "
        << c_face << " for the face ghosts, fitted to the\npartitions above), with the most "
        << "neighbours measured (" << max_neighbours << ") and 3 % imbalance. The ghosts' share\nis the face ghosts' "
        << "computation.\n\n"
        << md2.str() << "\n"
        << "Of an iteration's time, the network's share is the exchange and the reductions: the two shares\n"
        << "say which limits the efficiency at each size.\n";
    io::write_file_atomic(markdown, doc.str());
  }
  return res;
}

}  // namespace ft::app
