#pragma once
// What the distributed benchmark and verification share: one mesh for every rank, a realistic
// state to evaluate residuals on, and the comparison of the ranks' residual with the whole
// mesh's.
#include <cmath>
#include <string>
#include <vector>

#include "flow/gas.hpp"
#include "io/case_file.hpp"
#include "mesh/tet_mesh.hpp"
#include "parallel/distribution.hpp"
#include "parallel/sub_mesh.hpp"

namespace ft::app {

// The case's mesh, made (or read from the mesh cache) by rank 0 and sent to the others. Collective.
mesh::TetMesh shared_mesh(const io::Case& c, const std::string& name);

// 100 first-order four-stage iterations from the free stream with the case's flow keys (the bow
// shock forming), on the whole mesh in this process on one thread: the same bits on every rank.
std::vector<flow::State> forming_shock_state(const mesh::TetMesh& m, const io::Case& c);

// The whole mesh's values at the piece's cells (owned and ghosts).
template <class T>
std::vector<T> piece_values(const parallel::SubMesh& piece, const std::vector<T>& whole) {
  std::vector<T> v(piece.global_cell.size());
  for (size_t k = 0; k < v.size(); ++k) v[k] = whole[size_t(piece.global_cell[k])];
  return v;
}

// How far b is from a over every cell and component, relative to a: in the 2-norm (the
// criterion's measure) and in the largest component (max |b - a| / max |a|, the strictest).
struct Difference {
  double norm = 0, largest = 0;
};
Difference relative_difference(const std::vector<flow::State>& a, const std::vector<flow::State>& b);

// A case's steady solution and, with `motion`, its free oscillation from it, on a copy of m (the
// motion moves it), distributed by d or (null) in one process.
struct CaseSolution {
  double cm = NAN;             // the steady solution's
  double alpha_deg = NAN;      // the motion's last angle
  double band_mean_deg = NAN;  // the motion's settling band's mean: the trim
  double seconds = 0, steady_seconds = 0, flow_seconds = 0, motion_seconds = 0;
  long iterations = 0, steps = 0;
  std::string stopped_by;  // the steady solve's, or the motion's
};
CaseSolution solve_case(const mesh::TetMesh& m, parallel::Distribution* d, const io::Case& c, bool motion);

}  // namespace ft::app
