// Domain decomposition (solver/parallel/): METIS's partition, the pieces with their ghost
// cells, and the claim the distributed run rests on: the serial residual on a piece gives every
// owned cell the whole mesh's residual to rounding (without the cells round the face ghosts'
// nodes it does not: the negative control).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "flow/residual.hpp"
#include "io/case_file.hpp"
#include "mesh/box_mesh.hpp"
#include "parallel/partition.hpp"
#include "parallel/partition_stats.hpp"
#include "parallel/sub_mesh.hpp"
#include "residual_fixtures.hpp"
#include "run/steady.hpp"

using namespace ft;

namespace {
// A perturbed box, body on its x = 0 face, of 10,368 cells: large enough that four parts'
// pieces leave most of the mesh out.
const mesh::TetMesh& box() {
  static const mesh::TetMesh m = [] {
    mesh::BoxMeshSpec s;
    s.nx = s.ny = s.nz = 12;
    s.perturbation = 0.2;
    s.tag = [](const mesh::Vec3& c) { return c.x() < 1e-12 ? int32_t(mesh::kBody) : int32_t(mesh::kFarField); };
    return mesh::TetMesh::build(mesh::box_mesh(s), "box");
  }();
  return m;
}

// The largest difference, relative to the largest residual, between the owned cells of each of
// `parts` pieces and the whole mesh.
double piece_residual_difference(const flow::FlowConfig& cfg, int parts, bool complete) {
  const mesh::TetMesh& m = box();
  const std::vector<flow::State> q = rough_state(m, cfg);
  std::vector<flow::State> r(q.size());
  flow::Residual whole(m, cfg);
  whole.evaluate(q, {}, r);
  double scale = 0;
  for (const flow::State& x : r)
    for (double v : x) scale = std::max(scale, std::abs(v));
  const std::vector<int> part = parallel::partition_cells(m, parts);
  double diff = 0;
  for (int p = 0; p < parts; ++p) {
    const parallel::SubMesh s = parallel::extract_sub_mesh(m, part, p, complete);
    std::vector<flow::State> qs(size_t(s.mesh.n_cells())), rs(qs.size());
    for (mesh::Index c = 0; c < s.mesh.n_cells(); ++c) qs[size_t(c)] = q[size_t(s.global_cell[size_t(c)])];
    flow::Residual local(s.mesh, cfg);
    local.set_computed_cells(s.n_owned, s.n_computed, s.n_computed_nodes);  // as a distributed run computes
    local.evaluate(qs, {}, rs);
    for (mesh::Index c = 0; c < s.mesh.n_cells(); ++c)
      if (s.owned(c))
        for (int k = 0; k < 5; ++k)
          diff = std::max(diff, std::abs(rs[size_t(c)][k] - r[size_t(s.global_cell[size_t(c)])][k]));
  }
  return diff / scale;
}

flow::FlowConfig note_case3_flow() {
  const io::Case c = io::load_case(FREETRIM_SOURCE_DIR "/cases/note_case3.json");
  flow::FlowConfig cfg = run::flow_config_from_case(c);
  cfg.order = 2;
  return cfg;
}
}  // namespace

TEST(Partition, BalancedContiguousAndTheSameEachTime) {
  const mesh::TetMesh& m = box();
  for (const int parts : {1, 2, 4, 7}) {
    const std::vector<int> part = parallel::partition_cells(m, parts);
    ASSERT_EQ(part.size(), size_t(m.n_cells()));
    EXPECT_EQ(part, parallel::partition_cells(m, parts));
    const parallel::PartitionStats s = parallel::partition_stats(m, part, parts);
    long owned = 0, sent = 0, received = 0;
    for (const parallel::PartStats& p : s.per_part) {
      EXPECT_GT(p.owned, 0);
      owned += p.owned, sent += p.sent, received += p.ghosts;
    }
    EXPECT_EQ(owned, m.n_cells());
    EXPECT_EQ(sent, received);  // every ghost is some part's owned cell
    // METIS's default tolerance is 3 % over the mean.
    EXPECT_LE(double(s.max_owned()), 1.031 * s.mean_owned()) << parts << " parts";
    std::cout << parts << " parts: largest " << s.max_owned() << " cells (mean " << s.mean_owned() << "), ghosts "
              << s.mean_ghost_ratio() << " of the owned, " << s.mean_neighbours() << " neighbours\n";
  }
  EXPECT_THROW(parallel::partition_cells(m, 0), std::invalid_argument);
  EXPECT_THROW(parallel::partition_cells(m, m.n_cells() + 1), std::invalid_argument);
}

// The note case's flow keys (Venkatakrishnan's limiter cell by cell, the fades) and the note's
// own scheme (minmod face by face): the owned cells' residuals are the whole mesh's.
TEST(Partition, APieceGivesItsOwnedCellsTheWholeMeshsResidual) {
  flow::FlowConfig note = note_case3_flow();
  note.limiter = flow::Limiter::Minmod;
  note.cell_limiter = note.vector_limiter = note.local_limiter_epsilon = false;
  note.density_fade = 0;
  flow::FlowConfig first = note_case3_flow();
  first.order = 1;
  for (const flow::FlowConfig& cfg : {first, note_case3_flow(), note}) {
    const double d = piece_residual_difference(cfg, 4, true);
    std::cout << "largest difference of an owned cell's residual: " << d << " of the largest residual\n";
    EXPECT_LE(d, 1e-13);
  }
}

// Negative control: without the cells round the face ghosts' nodes, a face ghost's nodal
// averages miss cells, and the owned residuals next to the piece's edge change.
TEST(Partition, TheFaceGhostsNeedTheCellsRoundTheirNodes) {
  const double d = piece_residual_difference(note_case3_flow(), 4, false);
  std::cout << "without them: " << d << " of the largest residual\n";
  EXPECT_GT(d, 1e-6);
}
